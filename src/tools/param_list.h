// A parameter table as text for people and programs: the --list, --list-json and
// --list-markdown outputs of domino_run (and of the node's option table in the tests).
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

/// {"keys": [{key, type, unit, range, lo, hi, lo_open, hi_open, choices, sizes, default, doc,
/// group, derived}, ...], "retired": [{key, message}, ...]}; lo/hi are null for keys without
/// numeric bounds.
nlohmann::json paramListJson(const std::vector<core::ParamInfo>& infos,
                             const std::vector<core::RetiredParam>& retired);

/// A Markdown table: key | unit | range | default | meaning.
std::string paramListMarkdown(const std::vector<core::ParamInfo>& infos);

}  // namespace tools
}  // namespace domino_sim
