// Loading: parse, check every value into a staging area, and commit only if nothing failed.
#include <algorithm>
#include <cerrno>
#include <fstream>
#include <iterator>
#include <optional>
#include <system_error>

#include "config/detail/check.hpp"
#include "config/detail/lookup.hpp"
#include "config/detail/text.hpp"
#include "config/params.hpp"

namespace fsae::config {
namespace {

using detail::Bindings;

struct Issue {
  int line;
  int column;
  std::string key;
  std::string message;  // already prefixed with "source:line: "
};

struct Staged {
  Value value;
  int line;
};

// What a file would change, [binding][param]; nothing is written until the whole file passed.
using Staging = std::vector<std::vector<std::optional<Staged>>>;

std::string where(const std::string& source, int line) {
  return line > 0 ? source + ":" + std::to_string(line) : source;
}

class Walker {
 public:
  Walker(const Bindings& bindings, const std::string& source, Staging& staging,
         std::vector<Issue>& issues)
      : bindings_(bindings), source_(source), staging_(staging), issues_(issues) {}

  void walk(const toml::table& table, const std::string& path) {
    const auto owner = detail::find_binding(bindings_, path);
    for (auto&& [toml_key, node] : table) {
      const std::string name(toml_key.str());
      const std::string dotted = path.empty() ? name : detail::concat({path, ".", name});
      // The key's line is where the reader looks; a multi-line value starts later.
      int line = static_cast<int>(toml_key.source().begin.line);
      if (line == 0) {
        line = static_cast<int>(node.source().begin.line);
      }
      if (owner) {
        const auto& binding = *bindings_[*owner];
        if (const auto index = detail::find_param(binding, name)) {
          stage(*owner, *index, dotted, node, line);
          continue;
        }
      }
      if (detail::find_binding(bindings_, dotted) || detail::is_parent_table(bindings_, dotted)) {
        if (const auto* sub = node.as_table()) {
          walk(*sub, dotted);
        } else {
          add(line, dotted,
              "key '" + dotted + "': expected a table, got " + detail::node_type_name(node));
        }
        continue;
      }
      add(line, dotted, detail::unknown_key_message(bindings_, path, dotted, node.is_table()));
    }
  }

 private:
  void stage(size_t binding, size_t index, const std::string& dotted, const toml::node& node,
             int line) {
    auto checked = detail::check_node(bindings_[binding]->spec(index), node);
    if (checked.value) {
      staging_[binding][index] = Staged{std::move(*checked.value), line};
    } else {
      add(line, dotted, "key '" + dotted + "': " + checked.error);
    }
  }

  void add(int line, const std::string& dotted, const std::string& message) {
    issues_.push_back(Issue{line, 0, dotted, where(source_, line) + ": " + message});
  }

  const Bindings& bindings_;
  const std::string& source_;
  Staging& staging_;
  std::vector<Issue>& issues_;
};

[[noreturn]] void throw_issues(const std::string& source, std::vector<Issue> issues) {
  // toml++ iterates keys in sorted order; file order is what the reader fixes top to bottom.
  std::stable_sort(issues.begin(), issues.end(),
                   [](const Issue& a, const Issue& b) { return a.line < b.line; });
  std::vector<std::string> lines;
  lines.reserve(issues.size());
  for (const auto& issue : issues) {
    lines.push_back(issue.message);
  }
  const Issue& first = issues.front();
  throw ConfigError(detail::join(lines, "\n"), source, first.line, first.key, first.column);
}

}  // namespace

Loader::Loader() = default;
Loader::~Loader() = default;
Loader::Loader(Loader&&) noexcept = default;
Loader& Loader::operator=(Loader&&) noexcept = default;

void Loader::add_binding(std::unique_ptr<detail::Binding> binding) {
  const std::string& table = binding->table();
  if (detail::find_binding(bindings_, table)) {
    throw std::logic_error("config: table [" + table + "] is bound twice");
  }
  for (const auto& other : bindings_) {
    if (detail::key_names_table(*other, table) ||
        detail::key_names_table(*binding, other->table())) {
      throw std::logic_error("config: table [" + table + "] and table [" + other->table() +
                             "] claim the same name for a key and a table");
    }
  }
  for (size_t i = 0; i < binding->size(); ++i) {
    binding->put(i, binding->spec(i).default_value);
  }
  origins_.emplace_back(binding->size(), "default");
  bindings_.push_back(std::move(binding));
}

void Loader::load_file(const std::filesystem::path& path) {
  const std::string source = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw ConfigError(source + ": cannot read: is a directory", source, 0, "");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const std::error_code open_error(errno, std::generic_category());
    throw ConfigError(source + ": cannot open: " + open_error.message(), source, 0, "");
  }
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) {
    throw ConfigError(source + ": cannot read", source, 0, "");
  }
  load_string(text, source);
}

void Loader::load_string(std::string_view toml_text, std::string_view source_name) {
  const std::string source(source_name);
  toml::table root;
  try {
    root = toml::parse(toml_text, source_name);
  } catch (const toml::parse_error& e) {
    const int line = static_cast<int>(e.source().begin.line);
    const int column = static_cast<int>(e.source().begin.column);
    throw ConfigError(source + ":" + std::to_string(line) + ":" + std::to_string(column) +
                          ": TOML syntax error: " + std::string(e.description()),
                      source, line, "", column);
  }

  Staging staging;
  for (const auto& binding : bindings_) {
    staging.emplace_back(binding->size());
  }
  std::vector<Issue> issues;
  Walker(bindings_, source, staging, issues).walk(root, "");
  if (!issues.empty()) {
    throw_issues(source, std::move(issues));
  }

  for (size_t b = 0; b < bindings_.size(); ++b) {
    for (size_t i = 0; i < staging[b].size(); ++i) {
      if (staging[b][i]) {
        bindings_[b]->put(i, staging[b][i]->value);
        origins_[b][i] = where(source, staging[b][i]->line);
      }
    }
  }
  sources_.push_back(source);
}

void Loader::set(std::string_view dotted_key, std::string_view value_text,
                 std::string_view source_name) {
  const std::string source(source_name);
  const std::string dotted(dotted_key);
  const size_t dot = dotted.rfind('.');
  const std::string table = dot == std::string::npos ? std::string() : dotted.substr(0, dot);
  const std::string name = dot == std::string::npos ? dotted : dotted.substr(dot + 1);

  const auto b = detail::find_binding(bindings_, table);
  const auto index = b ? detail::find_param(*bindings_[*b], name) : std::nullopt;
  if (!index) {
    throw ConfigError(source + ": " + detail::unknown_key_message(bindings_, table, dotted, false),
                      source, 0, dotted);
  }
  auto checked = detail::check_override(bindings_[*b]->spec(*index), value_text);
  if (!checked.value) {
    throw ConfigError(source + ": key '" + dotted + "': " + checked.error, source, 0, dotted);
  }
  bindings_[*b]->put(*index, *checked.value);
  origins_[*b][*index] = source;
  if (sources_.empty() || sources_.back() != source) {
    sources_.push_back(source);
  }
}

}  // namespace fsae::config
