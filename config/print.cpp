// The effective configuration, as data (params) and as TOML that loads back (print).
#include <ostream>

#include "config/detail/text.hpp"
#include "config/params.hpp"

namespace fsae::config {

std::vector<ParamInfo> Loader::params() const {
  std::vector<ParamInfo> out;
  for (size_t b = 0; b < bindings_.size(); ++b) {
    const auto& binding = *bindings_[b];
    for (size_t i = 0; i < binding.size(); ++i) {
      const ParamSpec& spec = binding.spec(i);
      out.push_back(
          ParamInfo{binding.table() + "." + spec.key, detail::kind_name(spec.kind), spec.unit,
                    detail::range_text(spec), detail::toml_literal(spec.default_value),
                    detail::toml_literal(binding.get(i)), spec.description, origins_[b][i]});
    }
  }
  return out;
}

void Loader::print(std::ostream& out) const {
  std::vector<std::string> sources{"defaults"};
  sources.insert(sources.end(), sources_.begin(), sources_.end());
  out << "# Effective configuration from: " << detail::join(sources, ", ") << ".\n"
      << "# Valid TOML; load it back with --config FILE.\n";
  for (size_t b = 0; b < bindings_.size(); ++b) {
    const auto& binding = *bindings_[b];
    out << "\n[" << binding.table() << "]\n";
    for (size_t i = 0; i < binding.size(); ++i) {
      const ParamSpec& spec = binding.spec(i);
      out << "# " << spec.description << "\n# " << detail::kind_name(spec.kind);
      if (!spec.unit.empty()) {
        out << ", " << spec.unit;
      }
      out << ", " << detail::range_text(spec) << ", default "
          << detail::toml_literal(spec.default_value);
      if (origins_[b][i] != "default") {
        out << ", from " << origins_[b][i];
      }
      out << "\n" << spec.key << " = " << detail::toml_literal(binding.get(i)) << "\n";
    }
  }
}

}  // namespace fsae::config
