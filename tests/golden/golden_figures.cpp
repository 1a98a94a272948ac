#include "tests/golden/golden_figures.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

namespace fsae::golden {
namespace {

[[noreturn]] void bad(const std::string& where, const std::string& what) {
  throw std::invalid_argument("golden file: " + where + ": " + what);
}

const Json& field(const Json& obj, const char* key, const std::string& where) {
  if (!obj.is_object() || !obj.contains(key)) bad(where, std::string("missing \"") + key + "\"");
  return obj.at(key);
}

std::string text(const Json& v) {
  return v.is_string() ? v.get<std::string>() : v.dump();
}

std::string show(const Json& v) {
  return v.is_null() ? "null (NaN)" : text(v);
}

std::string show_tolerance(double t) {
  if (t == 0) return "exact";
  std::ostringstream o;
  o << "+- " << t;
  return o.str();
}

bool within(const Figure& f, const Json& measured) {
  if (f.value.is_number() && measured.is_number()) {
    const double c = f.value.get<double>(), m = measured.get<double>();
    return f.tolerance == 0 ? c == m : std::fabs(m - c) <= f.tolerance;
  }
  // null (a NaN), bool and text: the same value or not; a number against null has moved.
  return f.value == measured;
}

void flatten_into(const Json& v, const std::string& prefix,
                  std::vector<std::pair<std::string, Json>>& out) {
  if (v.is_object()) {
    for (const auto& [k, child] : v.items()) {
      flatten_into(child, prefix.empty() ? k : prefix + "." + k, out);
    }
  } else {
    out.emplace_back(prefix, v);
  }
}

const Json* find(const std::vector<std::pair<std::string, Json>>& m, const std::string& key) {
  for (const auto& [k, v] : m) {
    if (k == key) return &v;
  }
  return nullptr;
}

bool committed(const Source& s, const std::string& name) {
  return std::any_of(s.figures.begin(), s.figures.end(),
                     [&](const Figure& f) { return f.name == name; });
}

bool excluded(const Source& s, const std::string& name) {
  return std::any_of(s.not_compared.begin(), s.not_compared.end(),
                     [&](const auto& n) { return n.first == name; });
}

}  // namespace

std::vector<Source> parse_sources(const Json& file) {
  std::vector<Source> out;
  const Json& sources = field(file, "sources", "top level");
  if (!sources.is_array()) bad("top level", "\"sources\" is not an array");
  std::set<std::string> source_names;
  for (const Json& js : sources) {
    Source s;
    s.name = field(js, "name", "a source").get<std::string>();
    const std::string where = "source " + s.name;
    if (!source_names.insert(s.name).second) bad(where, "named twice");
    for (const Json& word : field(js, "command", where))
      s.command.push_back(word.get<std::string>());
    if (s.command.empty()) bad(where, "empty \"command\"");
    s.exact_because = field(js, "exact_because", where).get<std::string>();
    if (js.contains("not_compared")) {
      for (const auto& [k, why] : js.at("not_compared").items()) {
        if (!why.is_string() || why.get<std::string>().empty()) {
          bad(where + ", not_compared " + k, "needs its reason (a string)");
        }
        s.not_compared.emplace_back(k, why.get<std::string>());
      }
    }
    for (const auto& [k, jf] : field(js, "figures", where).items()) {
      const std::string fw = where + ", figure " + k;
      Figure f;
      f.name = k;
      f.value = field(jf, "value", fw);
      if (f.value.is_object() || f.value.is_array()) bad(fw, "\"value\" is not a single value");
      f.tolerance = field(jf, "tolerance", fw).get<double>();
      if (!(f.tolerance >= 0)) bad(fw, "tolerance " + std::to_string(f.tolerance) + " < 0");
      f.reason = jf.value("reason", "");
      f.pinned = jf.value("pinned", "");
      if (f.tolerance > 0 && f.reason.empty()) bad(fw, "a tolerance needs its \"reason\"");
      if (f.tolerance > 0 && !f.value.is_number()) bad(fw, "a tolerance on a value not a number");
      for (const auto& [nk, why] : s.not_compared) {
        if (nk == k) bad(fw, "also listed as not compared (" + why + ")");
      }
      s.figures.push_back(std::move(f));
    }
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<std::pair<std::string, Json>> flatten(const Json& measured) {
  std::vector<std::pair<std::string, Json>> out;
  flatten_into(measured, "", out);
  return out;
}

std::vector<Row> compare(const Source& source,
                         const std::vector<std::pair<std::string, Json>>& measured) {
  std::vector<Row> rows;
  for (const Figure& f : source.figures) {
    Row r{f.name, show(f.value), "(absent)", show_tolerance(f.tolerance), Verdict::missing};
    if (const Json* m = find(measured, f.name)) {
      r.measured = show(*m);
      r.verdict = within(f, *m) ? Verdict::ok : Verdict::moved;
    }
    rows.push_back(std::move(r));
  }
  for (const auto& [k, v] : measured) {
    if (!committed(source, k) && !excluded(source, k)) {
      rows.push_back({k, "(absent)", show(v), "-", Verdict::unexpected});
    }
  }
  return rows;
}

bool all_ok(const std::vector<Row>& rows) {
  return std::all_of(rows.begin(), rows.end(),
                     [](const Row& r) { return r.verdict == Verdict::ok; });
}

std::string format_table(const std::vector<Row>& rows, bool only_failures) {
  static constexpr const char* kVerdict[] = {"ok", "MOVED", "MISSING", "NOT IN FILE"};
  std::size_t w[4] = {6, 9, 8, 9};  // the headers' widths
  for (const Row& r : rows) {
    w[0] = std::max(w[0], r.figure.size());
    w[1] = std::max(w[1], r.committed.size());
    w[2] = std::max(w[2], r.measured.size());
    w[3] = std::max(w[3], r.tolerance.size());
  }
  std::string out;
  // Figures left-aligned, values right-aligned; padded by hand so no row is ever cut short.
  auto pad = [](const std::string& t, std::size_t width, bool right) {
    const std::string fill(width > t.size() ? width - t.size() : 0, ' ');
    return right ? fill + t : t + fill;
  };
  auto line = [&](const std::string& a, const std::string& b, const std::string& c,
                  const std::string& d, const char* e) {
    out += "  " + pad(a, w[0], false) + "  " + pad(b, w[1], true) + "  " + pad(c, w[2], true) +
           "  " + pad(d, w[3], false) + "  " + e + "\n";
  };
  line("figure", "committed", "measured", "tolerance", "verdict");
  for (const Row& r : rows) {
    if (only_failures && r.verdict == Verdict::ok) continue;
    line(r.figure, r.committed, r.measured, r.tolerance, kVerdict[static_cast<int>(r.verdict)]);
  }
  return out;
}

UpdateResult update_source(Json& file, const std::string& source_name,
                           const std::vector<std::pair<std::string, Json>>& measured) {
  const std::vector<Source> sources = parse_sources(file);
  const auto s = std::find_if(sources.begin(), sources.end(),
                              [&](const Source& x) { return x.name == source_name; });
  if (s == sources.end()) bad("source " + source_name, "not in the file");
  Json* js = nullptr;
  for (Json& j : file.at("sources")) {
    if (j.at("name") == source_name) js = &j;
  }
  Json& figures = js->at("figures");
  UpdateResult u;
  Json next = Json::object();
  for (const Figure& f : s->figures) {
    const Json* m = find(measured, f.name);
    Json entry = figures.at(f.name);
    if (m != nullptr && *m == f.value) {
      next[f.name] = entry;
    } else if (!f.pinned.empty()) {
      u.refused.push_back(f.name + " is pinned at " + show(f.value) + " (measured " +
                          (m ? show(*m) : "absent") + "): " + f.pinned);
      next[f.name] = entry;
    } else if (m == nullptr) {
      u.changes.push_back(f.name + ": removed (no longer measured)");
    } else {
      u.changes.push_back(f.name + ": " + show(f.value) + " -> " + show(*m));
      entry["value"] = *m;
      next[f.name] = entry;
    }
  }
  for (const auto& [k, v] : measured) {
    // A committed figure is in `next` already, or was removed because it is not measured.
    if (next.contains(k) || excluded(*s, k)) continue;
    u.changes.push_back(k + ": added, exact, " + show(v));
    next[k] = Json{{"value", v}, {"tolerance", 0}};
  }
  figures = std::move(next);
  return u;
}

Json measured_json(const std::string& output) {
  Json whole = Json::parse(output, nullptr, false);
  if (whole.is_object()) return whole;
  std::istringstream in(output);
  std::string line;
  Json last;
  while (std::getline(in, line)) {
    Json j = Json::parse(line, nullptr, false);
    if (j.is_object()) last = std::move(j);
  }
  if (last.is_object()) return last;
  const std::string tail = output.size() > 400 ? output.substr(output.size() - 400) : output;
  throw std::invalid_argument("no JSON object in the command's output; its end:\n" + tail);
}

}  // namespace fsae::golden
