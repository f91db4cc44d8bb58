// A parameter table as text for people and programs: domino_run's --list, and typed values
// as JSON (the report's params).
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "domino_sim/core/param_table.h"

namespace domino_sim {
namespace tools {

/// A typed value as JSON: numbers as numbers, bools as bools, text as strings, lists as arrays.
nlohmann::json toJson(const core::ParamValue& v);

/// Every key: "key  [unit]  range  default X" and its doc on the next line; then the retired keys.
std::string paramListText(const std::vector<core::ParamInfo>& infos,
                          const std::vector<core::RetiredParam>& retired);

}  // namespace tools
}  // namespace domino_sim
