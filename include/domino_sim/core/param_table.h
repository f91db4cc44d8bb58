// A typed parameter table over a settings struct: each key is written once, with its type,
// unit, typed range, typed default, one-line doc and the field it sets. Values are typed
// (ParamValue) inside; text appears only at the edges (YAML files, key=value, a ROS string),
// each type with one parser (parseParam). The core's SimConfig (params.h) and the ROS node's
// NodeOptions (ros_bridge/params.h) each have one such table.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace domino_sim {
namespace core {

enum class ParamType { kDouble, kInt, kBool, kEnum, kVector, kString };

/// "double", "int", "bool", "enum", "vector", "string".
const char* toString(ParamType t);

/// A typed value: bool, integer, double, string (enum choices and free text) or a list of
/// doubles (squareness).
using ParamValue = std::variant<bool, std::int64_t, double, std::string, std::vector<double>>;

/// Allowed numbers: [lo, hi], with either end open. Integer keys use closed ends.
struct ParamBounds {
  double lo = 0.0, hi = 0.0;
  bool lo_open = false, hi_open = false;

  static ParamBounds closed(double lo, double hi) { return {lo, hi, false, false}; }
  static ParamBounds openLo(double lo, double hi) { return {lo, hi, true, false}; }  ///< (lo, hi]
  static ParamBounds openHi(double lo, double hi) { return {lo, hi, false, true}; }  ///< [lo, hi)
  bool contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  /// "(0, 10]"; integers print as integers.
  std::string text() const;
};

/// What a key is: everything but the field it sets.
struct ParamInfo {
  std::string key;
  ParamType type = ParamType::kDouble;
  std::string unit = "-";  ///< SI unit, "-" for dimensionless
  std::string range;       ///< allowed values as text ("(0, 10]", "spring|dynamic"), from the fields below
  std::string doc;         ///< one line: what it is
  std::string group;       ///< section of the table (scene, domino, contact, solver, run, ...)
  ParamValue def;          ///< default, of the key's type
  ParamBounds bounds;      ///< kDouble, kInt, and each element of a kVector
  std::vector<std::string> choices;  ///< kEnum: the allowed names; kDouble: words allowed besides numbers ("auto")
  std::vector<std::size_t> sizes;    ///< kVector: the allowed lengths
  /// sets other fields (restitution sets eta_n and eta_t): not checked by validate, not applied
  /// as a default, not a line of its own in the YAML files
  bool derived = false;
};

/// A key that is no longer used: accepted with a warning, ignored.
struct RetiredParam {
  std::string key;
  std::string message;  ///< the warning, e.g. "pair_window is no longer needed: ...; ignored"
};

/// A number as text, shortest that reads back the same ("1.8", "100000", "1e9", "2e-7").
std::string formatNumber(double v);
/// A value as text, in the form parseParam reads ("1.8", "30", "true", "ab3", "7,7,7").
std::string formatValue(const ParamValue& v);

/// Convert v to the key's type and check it against the key's range. An integer is fine for a
/// double key and a single number for a list key; a non-integral double for an integer key
/// is an error. "" and *out set, or a message naming the key, the value and the allowed range.
std::string checkParam(const ParamInfo& p, const ParamValue& v, ParamValue* out);

/// The text edge: parse text by the key's type (a list key takes "m,n,p"). "" and *out set
/// (not yet range-checked), or a message naming the key and the range.
std::string parseParam(const ParamInfo& p, const std::string& text, ParamValue* out);
/// A list from a YAML sequence; only list keys take one.
std::string parseParam(const ParamInfo& p, const std::vector<std::string>& items, ParamValue* out);

/// A value as a text source gives it: one scalar, or a list of scalars (a YAML sequence).
struct ParamText {
  std::string scalar;
  std::vector<std::string> items;
  bool is_list = false;
};
/// Read a flat YAML map of key: value (a file when is_file, else the text itself), in order.
/// "" or a message (file errors start with the path, parse errors of text with "YAML:").
std::string readYamlMap(const std::string& source, bool is_file,
                        std::vector<std::pair<std::string, ParamText>>* out);

/// The table of one settings struct. Built once, in documentation order, by the adders
/// below; each takes the field as an accessor usable on a const and a mutable Config,
/// e.g. [](auto& c) -> auto& { return c.scene.count; }.
template <typename Config>
class ParamTable {
 public:
  struct Entry {
    ParamInfo info;
    std::function<ParamValue(const Config&)> get;
    std::function<void(Config&, const ParamValue&)> put;  ///< v already of the key's type, in range
  };

  /// Later entries belong to this group.
  ParamTable& group(const std::string& name) {
    group_ = name;
    return *this;
  }

  template <typename Ref>
  ParamTable& real(const std::string& key, const std::string& unit, ParamBounds b, double def,
                   const std::string& doc, Ref ref) {
    ParamInfo p = info(key, ParamType::kDouble, unit, doc, def);
    p.bounds = b;
    p.range = b.text();
    return add(std::move(p), [ref](const Config& c) { return ParamValue(static_cast<double>(ref(c))); },
               [ref](Config& c, const ParamValue& v) { ref(c) = std::get<double>(v); });
  }

  /// A double field that also takes a word (e.g. t_end=auto): put(cfg, nullopt-or-number).
  template <typename Get, typename Put>
  ParamTable& realOrWord(const std::string& key, const std::string& unit, ParamBounds b, double def,
                         const std::string& word, const std::string& doc, Get get, Put put) {
    ParamInfo p = info(key, ParamType::kDouble, unit, doc, def);
    p.bounds = b;
    p.choices = {word};
    p.range = b.text() + " or " + word;
    return add(std::move(p), [get](const Config& c) { return get(c); },
               [put](Config& c, const ParamValue& v) { put(c, v); });
  }

  template <typename Ref>
  ParamTable& integer(const std::string& key, const std::string& unit, std::int64_t lo, std::int64_t hi,
                      std::int64_t def, const std::string& doc, Ref ref) {
    using Field = std::decay_t<decltype(ref(std::declval<Config&>()))>;
    ParamInfo p = info(key, ParamType::kInt, unit, doc, def);
    p.bounds = ParamBounds::closed(static_cast<double>(lo), static_cast<double>(hi));
    p.range = p.bounds.text();
    return add(std::move(p),
               [ref](const Config& c) { return ParamValue(static_cast<std::int64_t>(ref(c))); },
               [ref](Config& c, const ParamValue& v) { ref(c) = static_cast<Field>(std::get<std::int64_t>(v)); });
  }

  template <typename Ref>
  ParamTable& boolean(const std::string& key, bool def, const std::string& doc, Ref ref) {
    ParamInfo p = info(key, ParamType::kBool, "-", doc, def);
    p.range = "true|false";
    return add(std::move(p), [ref](const Config& c) { return ParamValue(static_cast<bool>(ref(c))); },
               [ref](Config& c, const ParamValue& v) { ref(c) = std::get<bool>(v); });
  }

  /// An enum field: each name with its value.
  template <typename E, typename Ref>
  ParamTable& enumeration(const std::string& key, std::vector<std::pair<std::string, E>> values, E def,
                          const std::string& doc, Ref ref) {
    std::string def_name;
    for (const auto& v : values)
      if (v.second == def) def_name = v.first;
    ParamInfo p = info(key, ParamType::kEnum, "-", doc, def_name);
    for (const auto& v : values) p.choices.push_back(v.first);
    p.range = joinChoices(p.choices);
    return add(
        std::move(p),
        [ref, values](const Config& c) {
          for (const auto& v : values)
            if (v.second == ref(c)) return ParamValue(v.first);
          return ParamValue(std::string("?"));
        },
        [ref, values](Config& c, const ParamValue& x) {
          for (const auto& v : values)
            if (v.first == std::get<std::string>(x)) ref(c) = v.second;
        });
  }

  /// A std::string field that takes one of a few names.
  template <typename Ref>
  ParamTable& choice(const std::string& key, std::vector<std::string> names, const std::string& def,
                     const std::string& doc, Ref ref) {
    ParamInfo p = info(key, ParamType::kEnum, "-", doc, def);
    p.choices = std::move(names);
    p.range = joinChoices(p.choices);
    return add(std::move(p), [ref](const Config& c) { return ParamValue(std::string(ref(c))); },
               [ref](Config& c, const ParamValue& v) { ref(c) = std::get<std::string>(v); });
  }

  /// A free std::string field; range_text says what is allowed (not checked).
  template <typename Ref>
  ParamTable& text(const std::string& key, const std::string& range_text, const std::string& def,
                   const std::string& doc, Ref ref) {
    ParamInfo p = info(key, ParamType::kString, "-", doc, def);
    p.range = range_text;
    return add(std::move(p), [ref](const Config& c) { return ParamValue(std::string(ref(c))); },
               [ref](Config& c, const ParamValue& v) { ref(c) = std::get<std::string>(v); });
  }

  /// Any entry (lists, derived keys); p.group is filled in. The default must pass checkParam.
  ParamTable& add(ParamInfo p, std::function<ParamValue(const Config&)> get,
                  std::function<void(Config&, const ParamValue&)> put) {
    p.group = group_;
    ParamValue def;
    const std::string err = checkParam(p, p.def, &def);
    if (!err.empty()) throw std::logic_error("parameter table: default of " + err);
    p.def = def;
    entries_.push_back({p, std::move(get), std::move(put)});
    infos_.push_back(std::move(p));
    return *this;
  }

  /// A key that is no longer needed: accepted with this warning and ignored.
  ParamTable& retire(const std::string& key, const std::string& message) {
    retired_.push_back({key, message});
    return *this;
  }

  const std::vector<Entry>& entries() const { return entries_; }
  const std::vector<ParamInfo>& infos() const { return infos_; }
  const std::vector<RetiredParam>& retired() const { return retired_; }

  const Entry* find(const std::string& key) const {
    for (const Entry& e : entries_)
      if (e.info.key == key) return &e;
    return nullptr;
  }
  /// The warning for a retired key, nullptr for any other.
  const std::string* retiredMessage(const std::string& key) const {
    for (const RetiredParam& r : retired_)
      if (r.key == key) return &r.message;
    return nullptr;
  }

  /// Set one key from a typed value. A retired key adds its warning to *warnings (if given)
  /// and changes nothing. "" on success; else a message naming the key, the value and the
  /// range, and cfg is unchanged.
  std::string set(Config& cfg, const std::string& key, const ParamValue& v,
                  std::vector<std::string>* warnings = nullptr) const {
    if (const std::string* msg = retiredMessage(key)) {
      if (warnings) warnings->push_back(*msg);
      return "";
    }
    const Entry* e = find(key);
    if (!e) return unknownKey(key);
    ParamValue typed;
    const std::string err = checkParam(e->info, v, &typed);
    if (err.empty()) e->put(cfg, typed);
    return err;
  }

  /// Set one key from text (key=value, a ROS string): parseParam, then set.
  std::string setText(Config& cfg, const std::string& key, const ParamText& t,
                      std::vector<std::string>* warnings = nullptr) const {
    if (retiredMessage(key)) return set(cfg, key, ParamValue(), warnings);
    const Entry* e = find(key);
    if (!e) return unknownKey(key);
    ParamValue v;
    const std::string err = t.is_list ? parseParam(e->info, t.items, &v) : parseParam(e->info, t.scalar, &v);
    return err.empty() ? set(cfg, key, v) : err;
  }

  /// The current value of a key; nullopt for unknown keys.
  std::optional<ParamValue> get(const Config& cfg, const std::string& key) const {
    const Entry* e = find(key);
    if (!e) return std::nullopt;
    return e->get(cfg);
  }

  /// Every field against its own range (the struct may have been filled in code).
  /// "" or the first message.
  std::string validate(const Config& cfg) const {
    for (const Entry& e : entries_) {
      if (e.info.derived) continue;
      ParamValue typed;
      const std::string err = checkParam(e.info, e.get(cfg), &typed);
      if (!err.empty()) return err;
    }
    return "";
  }

  /// Give every field its default.
  void applyDefaults(Config& cfg) const {
    for (const Entry& e : entries_)
      if (!e.info.derived) e.put(cfg, e.info.def);
  }

  /// Apply a flat YAML map (a file when is_file, else the text). Unknown keys and bad values
  /// are errors; cfg changes only on success. Messages from a file start with its path.
  std::string loadYaml(const std::string& source, bool is_file, Config& cfg,
                       std::vector<std::string>* warnings = nullptr) const {
    const std::string where = is_file ? source + ": " : "";
    std::vector<std::pair<std::string, ParamText>> items;
    std::string err = readYamlMap(source, is_file, &items);
    if (!err.empty()) return err;
    Config c = cfg;
    std::vector<std::string> w;
    for (const auto& kv : items) {
      err = setText(c, kv.first, kv.second, &w);
      if (!err.empty()) return where + err;
    }
    cfg = c;
    if (warnings)
      for (const std::string& s : w) warnings->push_back(where + s);
    return "";
  }

  /// "unknown key 'x'; known keys: a, b, ..."
  std::string unknownKey(const std::string& key) const {
    std::string known;
    for (const Entry& e : entries_) known += (known.empty() ? "" : ", ") + e.info.key;
    return "unknown key '" + key + "'; known keys: " + known;
  }

 private:
  ParamInfo info(const std::string& key, ParamType type, const std::string& unit,
                 const std::string& doc, ParamValue def) const {
    ParamInfo p;
    p.key = key;
    p.type = type;
    p.unit = unit;
    p.doc = doc;
    p.def = std::move(def);
    return p;
  }
  static std::string joinChoices(const std::vector<std::string>& names) {
    std::string s;
    for (const std::string& n : names) s += (s.empty() ? "" : "|") + n;
    return s;
  }

  std::string group_;
  std::vector<Entry> entries_;
  std::vector<ParamInfo> infos_;
  std::vector<RetiredParam> retired_;
};

}  // namespace core
}  // namespace domino_sim
