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

nlohmann::json paramListJson(const std::vector<core::ParamInfo>& infos,
                             const std::vector<core::RetiredParam>& retired) {
  nlohmann::json keys = nlohmann::json::array();
  for (const core::ParamInfo& p : infos) {
    const bool numeric = p.type == core::ParamType::kDouble || p.type == core::ParamType::kInt ||
                         p.type == core::ParamType::kVector;
    nlohmann::json k;
    k["key"] = p.key;
    k["type"] = core::toString(p.type);
    k["unit"] = p.unit;
    k["range"] = p.range;
    if (numeric && p.type == core::ParamType::kInt) {
      k["lo"] = static_cast<std::int64_t>(p.bounds.lo);
      k["hi"] = static_cast<std::int64_t>(p.bounds.hi);
    } else if (numeric) {
      k["lo"] = p.bounds.lo;
      k["hi"] = p.bounds.hi;
    } else {
      k["lo"] = nullptr;
      k["hi"] = nullptr;
    }
    k["lo_open"] = numeric && p.bounds.lo_open;
    k["hi_open"] = numeric && p.bounds.hi_open;
    k["choices"] = p.choices;
    k["sizes"] = p.sizes;
    k["default"] = toJson(p.def);
    k["doc"] = p.doc;
    k["group"] = p.group;
    k["derived"] = p.derived;
    keys.push_back(k);
  }
  nlohmann::json r = nlohmann::json::array();
  for (const core::RetiredParam& x : retired) r.push_back({{"key", x.key}, {"message", x.message}});
  return {{"keys", keys}, {"retired", r}};
}

namespace {

// a table cell: '|' escaped (also inside code spans, as GitHub tables need)
std::string cell(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

}  // namespace

std::string paramListMarkdown(const std::vector<core::ParamInfo>& infos) {
  std::string out = "| key | unit | range | default | meaning |\n|---|---|---|---|---|\n";
  for (const core::ParamInfo& p : infos)
    out += "| `" + p.key + "` | " + cell(p.unit) + " | `" + cell(p.range) + "` | `" +
           cell(core::formatValue(p.def)) + "` | " + cell(p.doc) + " |\n";
  return out;
}

}  // namespace tools
}  // namespace domino_sim
