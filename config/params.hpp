// Parameters declared once (name, type, unit, range, default, description) and loaded from TOML.
// See config/README.md. Nothing here runs in a real-time loop; it allocates freely.
#pragma once

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <iosfwd>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace fsae::config {

// The order matches Value's alternatives, so value.index() == static_cast<size_t>(kind).
enum class Kind { real, integer, flag, text };

// A parameter value apart from the field that stores it. int fields travel as int64_t: their
// declared range is checked to fit int, so narrowing on store is exact.
using Value = std::variant<double, int64_t, bool, std::string>;

// Everything about a parameter except where it lives; loading and printing work on this alone.
struct ParamSpec {
  std::string key;
  Kind kind = Kind::real;
  std::string unit;
  double real_min = 0.0;
  double real_max = 0.0;
  int64_t int_min = 0;
  int64_t int_max = 0;
  Value default_value;
  std::vector<std::string> allowed;  // text only; empty means any string
  std::string description;
  bool int_field = false;  // set from the field type by Param, never by hand
};

struct ConfigError : std::runtime_error {
  ConfigError(const std::string& message, std::string source_name, int line_number,
              std::string dotted_key, int column_number = 0);
  std::string source;  // file path as given, or "command line"
  int line;            // 1-based; 0 when there is no line (command line, unreadable file)
  std::string key;     // dotted key, e.g. "loop.rate_hz"; empty for syntax and file errors
  int column;          // 1-based for syntax errors, else 0
};

// Text fields are for display; default_text and value_text are TOML literals ("1000.0",
// "\"info\"").
struct ParamInfo {
  std::string key;  // dotted: "loop.rate_hz"
  std::string type;
  std::string unit;
  std::string range;
  std::string default_text;
  std::string value_text;
  std::string description;
  std::string origin;  // "default", "fsae.toml:3" or "command line": where value_text came from
};

namespace detail {
struct DeclaredParam {
  const ParamSpec* spec;
  Kind field_kind;
  bool field_is_null;
};
// Throws std::logic_error naming the table and key of the first bad declaration.
void validate_section(const std::string& table, const std::vector<DeclaredParam>& params);
[[noreturn]] void throw_duplicate_field(const std::string& table, const std::string& first,
                                        const std::string& second);
}  // namespace detail

template <class Cfg>
class Param {
 public:
  using Field =
      std::variant<double Cfg::*, int64_t Cfg::*, int Cfg::*, bool Cfg::*, std::string Cfg::*>;

  Param(ParamSpec spec, Field field) : spec_(std::move(spec)), field_(field) {
    spec_.int_field = std::holds_alternative<int Cfg::*>(field_);
  }

  const ParamSpec& spec() const { return spec_; }
  const Field& field() const { return field_; }

  Kind field_kind() const {
    static constexpr Kind kinds[] = {Kind::real, Kind::integer, Kind::integer, Kind::flag,
                                     Kind::text};
    return kinds[field_.index()];
  }

  bool field_is_null() const {
    return std::visit([](auto member) { return member == nullptr; }, field_);
  }

  // Precondition: value holds the alternative of spec().kind and lies in its range.
  // noinline: inlined into a caller that holds a Cfg with no string field, g++ 12 -O3 flags the
  // (unreachable) std::string alternative with a false -Warray-bounds.
  [[gnu::noinline]] void store(Cfg& cfg, const Value& value) const {
    std::visit(
        [&](auto member) {
          using T = std::remove_reference_t<decltype(cfg.*member)>;
          if constexpr (std::is_same_v<T, int>) {
            cfg.*member = static_cast<int>(std::get<int64_t>(value));
          } else {
            cfg.*member = std::get<T>(value);
          }
        },
        field_);
  }

  [[gnu::noinline]] Value fetch(const Cfg& cfg) const {
    return std::visit(
        [&](auto member) -> Value {
          using T = std::remove_cvref_t<decltype(cfg.*member)>;
          if constexpr (std::is_same_v<T, int>) {
            return static_cast<int64_t>(cfg.*member);
          } else {
            return cfg.*member;
          }
        },
        field_);
  }

 private:
  ParamSpec spec_;
  Field field_;
};

namespace detail {
inline ParamSpec make_spec(std::string_view key, Kind kind, std::string_view unit, Value def,
                           std::string_view description) {
  ParamSpec spec;
  spec.key = std::string(key);
  spec.kind = kind;
  spec.unit = std::string(unit);
  spec.default_value = std::move(def);
  spec.description = std::string(description);
  return spec;
}
}  // namespace detail

template <class Cfg>
Param<Cfg> real(std::string_view key, double Cfg::*field, std::string_view unit, double min,
                double max, double default_value, std::string_view description) {
  ParamSpec spec = detail::make_spec(key, Kind::real, unit, default_value, description);
  spec.real_min = min;
  spec.real_max = max;
  return Param<Cfg>(std::move(spec), field);
}

// For int64_t and int fields; Section rejects an int field whose range does not fit int.
template <class Cfg, class Int>
requires std::is_same_v<Int, int64_t> || std::is_same_v<Int, int> Param<Cfg> integer(
    std::string_view key, Int Cfg::*field, std::string_view unit, int64_t min, int64_t max,
    int64_t default_value, std::string_view description) {
  ParamSpec spec = detail::make_spec(key, Kind::integer, unit, default_value, description);
  spec.int_min = min;
  spec.int_max = max;
  return Param<Cfg>(std::move(spec), field);
}

template <class Cfg>
Param<Cfg> flag(std::string_view key, bool Cfg::*field, bool default_value,
                std::string_view description) {
  return Param<Cfg>(detail::make_spec(key, Kind::flag, "", default_value, description), field);
}

template <class Cfg>
Param<Cfg> text(std::string_view key, std::string Cfg::*field, std::string default_value,
                std::vector<std::string> allowed, std::string_view description) {
  ParamSpec spec =
      detail::make_spec(key, Kind::text, "", Value{std::move(default_value)}, description);
  spec.allowed = std::move(allowed);
  return Param<Cfg>(std::move(spec), field);
}

// One TOML table ("loop", or nested "drivers.gps") and the parameters stored in a Cfg.
template <class Cfg>
class Section {
 public:
  Section(std::string table, std::vector<Param<Cfg>> params)
      : table_(std::move(table)), params_(std::move(params)) {
    std::vector<detail::DeclaredParam> declared;
    declared.reserve(params_.size());
    for (const auto& p : params_) {
      declared.push_back({&p.spec(), p.field_kind(), p.field_is_null()});
    }
    detail::validate_section(table_, declared);
    // Two keys writing one field would make the printed config disagree with itself.
    for (size_t i = 0; i < params_.size(); ++i) {
      for (size_t j = i + 1; j < params_.size(); ++j) {
        if (params_[i].field() == params_[j].field()) {
          detail::throw_duplicate_field(table_, params_[i].spec().key, params_[j].spec().key);
        }
      }
    }
  }

  // Lets `Section s{"loop", {real(...), ...}}` deduce Cfg.
  Section(std::string table, std::initializer_list<Param<Cfg>> params)
      : Section(std::move(table), std::vector<Param<Cfg>>(params)) {}

  Cfg defaults() const {
    Cfg cfg{};
    for (const auto& p : params_) {
      p.store(cfg, p.spec().default_value);
    }
    return cfg;
  }

  const std::string& table() const { return table_; }
  const std::vector<Param<Cfg>>& params() const { return params_; }

 private:
  std::string table_;
  std::vector<Param<Cfg>> params_;
};

namespace detail {
// The loader's type-erased view of one Section bound to one target.
class Binding {
 public:
  virtual ~Binding() = default;
  virtual const std::string& table() const = 0;
  virtual size_t size() const = 0;
  virtual const ParamSpec& spec(size_t index) const = 0;
  virtual Value get(size_t index) const = 0;
  virtual void put(size_t index, const Value& value) = 0;
};

template <class Cfg>
class BoundSection final : public Binding {
 public:
  BoundSection(const Section<Cfg>& section, Cfg& target) : section_(section), target_(target) {}
  const std::string& table() const override { return section_.table(); }
  size_t size() const override { return section_.params().size(); }
  const ParamSpec& spec(size_t index) const override { return section_.params()[index].spec(); }
  Value get(size_t index) const override { return section_.params()[index].fetch(target_); }
  void put(size_t index, const Value& value) override {
    section_.params()[index].store(target_, value);
  }

 private:
  const Section<Cfg>& section_;
  Cfg& target_;
};
}  // namespace detail

class Loader {
 public:
  Loader();
  ~Loader();
  Loader(Loader&&) noexcept;
  Loader& operator=(Loader&&) noexcept;
  Loader(const Loader&) = delete;
  Loader& operator=(const Loader&) = delete;

  // Writes the defaults into target now; later loads write into it. The Section and the target
  // must outlive the Loader. Throws std::logic_error if the table is already bound or clashes
  // with a key of another bound section.
  template <class Cfg>
  void bind(const Section<Cfg>& section, Cfg& target) {
    add_binding(std::make_unique<detail::BoundSection<Cfg>>(section, target));
  }

  // All-or-nothing: on any error no target changes. Throws ConfigError listing every bad value
  // (what() has one line per problem; source/line/key describe the first by line).
  void load_file(const std::filesystem::path& path);
  void load_string(std::string_view toml_text, std::string_view source_name);

  // A command-line override, checked exactly like a file value. Text params take the raw text
  // (or a quoted TOML string); other kinds parse value_text as a TOML value.
  void set(std::string_view dotted_key, std::string_view value_text,
           std::string_view source = "command line");

  // Valid TOML that load_file accepts back; each key has comments with its description, type,
  // unit, range, default and where its value came from.
  void print(std::ostream& out) const;
  std::vector<ParamInfo> params() const;

 private:
  void add_binding(std::unique_ptr<detail::Binding> binding);

  std::vector<std::unique_ptr<detail::Binding>> bindings_;
  std::vector<std::vector<std::string>> origins_;  // [binding][param]
  std::vector<std::string> sources_;               // files and "command line", in load order
};

}  // namespace fsae::config
