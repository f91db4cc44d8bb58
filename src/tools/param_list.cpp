#include "param_list.h"

namespace domino_sim {
namespace tools {

nlohmann::json toJson(const core::ParamValue& v) {
  struct Visitor {
    nlohmann::json operator()(bool b) const { return b; }
    nlohmann::json operator()(std::int64_t n) const { return n; }
    nlohmann::json operator()(double d) const { return d; }
    nlohmann::json operator()(const std::string& s) const { return s; }
    nlohmann::json operator()(const std::vector<double>& l) const { return l; }
  };
  return std::visit(Visitor{}, v);
}

std::string paramListText(const std::vector<core::ParamInfo>& infos,
                          const std::vector<core::RetiredParam>& retired) {
  std::string out;
  for (const core::ParamInfo& p : infos)
    out += p.key + "  [" + p.unit + "]  " + p.range + "  default " + core::formatValue(p.def) + "\n    " +
           p.doc + "\n";
  for (const core::RetiredParam& r : retired) out += r.key + "  (retired)\n    " + r.message + "\n";
  return out;
}

}  // namespace tools
}  // namespace domino_sim
