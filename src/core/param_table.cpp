#include "domino_sim/core/param_table.h"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace domino_sim {
namespace core {

const char* toString(ParamType t) {
  switch (t) {
    case ParamType::kDouble: return "double";
    case ParamType::kInt: return "int";
    case ParamType::kBool: return "bool";
    case ParamType::kEnum: return "enum";
    case ParamType::kVector: return "vector";
    case ParamType::kString: return "string";
  }
  return "?";
}

std::string formatNumber(double v) {
  char buf[40];
  if (v == std::round(v) && std::abs(v) < 1e6) {
    std::snprintf(buf, sizeof(buf), "%.0f", v);
    return buf;
  }
  // shortest text that reads back to the same double, exponent without padding ("1e9", "2e-7")
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  for (int prec = 1; prec <= 17; ++prec) {
    std::snprintf(buf, sizeof(buf), "%.*g", prec, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  std::string s = buf;
  const auto e = s.find('e');
  if (e != std::string::npos) {
    std::string mant = s.substr(0, e), ex = s.substr(e + 1);
    const bool neg = !ex.empty() && ex[0] == '-';
    if (!ex.empty() && (ex[0] == '+' || ex[0] == '-')) ex = ex.substr(1);
    while (ex.size() > 1 && ex[0] == '0') ex = ex.substr(1);
    s = mant + "e" + (neg ? "-" : "") + ex;
  }
  return s;
}

std::string ParamBounds::text() const {
  return std::string(lo_open ? "(" : "[") + formatNumber(lo) + ", " + formatNumber(hi) + (hi_open ? ")" : "]");
}

std::string formatValue(const ParamValue& v) {
  struct Visitor {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(std::int64_t n) const { return std::to_string(n); }
    std::string operator()(double d) const { return formatNumber(d); }
    std::string operator()(const std::string& s) const { return s; }
    std::string operator()(const std::vector<double>& l) const {
      std::string s;
      for (double d : l) s += (s.empty() ? "" : ",") + formatNumber(d);
      return s;
    }
  };
  return std::visit(Visitor{}, v);
}

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

// "; allowed (0, 10] m" (no unit for "-")
std::string allowed(const ParamInfo& p) {
  const std::string unit = p.unit == "-" || p.unit.empty() ? "" : " " + p.unit;
  if (p.type == ParamType::kDouble && !p.choices.empty()) {
    // a number with a unit, or a word: "(0, 1e6] s or auto"
    std::string words;
    for (const std::string& w : p.choices) words += " or " + w;
    return "allowed " + p.bounds.text() + unit + words;
  }
  return "allowed " + p.range + unit;
}

// the value as a message shows it: text quoted, numbers plain
std::string shown(const ParamValue& v) {
  if (std::holds_alternative<std::string>(v)) return "'" + std::get<std::string>(v) + "'";
  if (std::holds_alternative<std::vector<double>>(v)) return "'" + formatValue(v) + "'";
  return formatValue(v);
}

bool asNumber(const ParamValue& v, double* out) {
  if (std::holds_alternative<double>(v)) *out = std::get<double>(v);
  else if (std::holds_alternative<std::int64_t>(v)) *out = static_cast<double>(std::get<std::int64_t>(v));
  else return false;
  return true;
}

// one number of a double or list key against the bounds
std::string checkNumber(const ParamInfo& p, double x, const std::string& range_text) {
  std::string unit = p.unit == "-" || p.unit.empty() ? "" : " " + p.unit;
  if (p.type == ParamType::kDouble)
    for (const std::string& w : p.choices) unit += " or " + w;  // "(0, 1e6] s or auto"
  if (!std::isfinite(x)) return p.key + ": " + formatNumber(x) + " is not a finite number; allowed " + range_text + unit;
  if (!p.bounds.contains(x)) return p.key + ": " + formatNumber(x) + " is out of range; allowed " + range_text + unit;
  return "";
}

// a number from text; the message names the key, the text and the range
std::string parseDouble(const ParamInfo& p, const std::string& text, double* out) {
  const std::string t = trim(text);
  if (t.empty()) return p.key + ": empty value, expected a number; " + allowed(p);
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(t.c_str(), &end);
  if (end != t.c_str() + t.size()) return p.key + ": '" + t + "' is not a number; " + allowed(p);
  if (!std::isfinite(v) || errno == ERANGE) return p.key + ": '" + t + "' is not a finite number; " + allowed(p);
  *out = v;
  return "";
}

}  // namespace

std::string checkParam(const ParamInfo& p, const ParamValue& v, ParamValue* out) {
  switch (p.type) {
    case ParamType::kDouble: {
      if (std::holds_alternative<std::string>(v))
        for (const std::string& word : p.choices)
          if (word == std::get<std::string>(v)) {
            *out = v;
            return "";
          }
      double x;
      if (!asNumber(v, &x)) return p.key + ": " + shown(v) + " is not a number; " + allowed(p);
      const std::string err = checkNumber(p, x, p.bounds.text());
      if (err.empty()) *out = x;
      return err;
    }
    case ParamType::kInt: {
      std::int64_t n;
      if (std::holds_alternative<std::int64_t>(v)) {
        n = std::get<std::int64_t>(v);
      } else if (std::holds_alternative<double>(v)) {
        const double x = std::get<double>(v);
        if (!std::isfinite(x) || x != std::trunc(x)) return p.key + ": " + shown(v) + " is not an integer; " + allowed(p);
        if (std::abs(x) >= 9.0e18) return p.key + ": " + shown(v) + " is out of range; " + allowed(p);
        n = static_cast<std::int64_t>(x);
      } else {
        return p.key + ": " + shown(v) + " is not an integer; " + allowed(p);
      }
      if (!p.bounds.contains(static_cast<double>(n)))
        return p.key + ": " + std::to_string(n) + " is out of range; " + allowed(p);
      *out = n;
      return "";
    }
    case ParamType::kBool: {
      if (std::holds_alternative<bool>(v)) {
        *out = v;
        return "";
      }
      if (std::holds_alternative<std::int64_t>(v) && (std::get<std::int64_t>(v) == 0 || std::get<std::int64_t>(v) == 1)) {
        *out = std::get<std::int64_t>(v) == 1;
        return "";
      }
      return p.key + ": " + shown(v) + " is not a boolean; allowed true|false";
    }
    case ParamType::kEnum: {
      if (std::holds_alternative<std::string>(v))
        for (const std::string& c : p.choices)
          if (c == std::get<std::string>(v)) {
            *out = v;
            return "";
          }
      return p.key + ": " + shown(v) + " is not allowed; " + allowed(p);
    }
    case ParamType::kString: {
      if (!std::holds_alternative<std::string>(v)) return p.key + ": " + shown(v) + " is not text; " + allowed(p);
      *out = v;
      return "";
    }
    case ParamType::kVector: {
      std::vector<double> l;
      double x;
      if (std::holds_alternative<std::vector<double>>(v)) l = std::get<std::vector<double>>(v);
      else if (asNumber(v, &x)) l = {x};
      else return p.key + ": " + shown(v) + " is not a list of numbers; " + allowed(p);
      for (double e : l) {
        const std::string err = checkNumber(p, e, p.bounds.text());
        if (!err.empty()) return err;
      }
      bool size_ok = p.sizes.empty();
      for (std::size_t s : p.sizes) size_ok = size_ok || s == l.size();
      if (!size_ok)
        return p.key + ": " + shown(ParamValue(l)) + " has " + std::to_string(l.size()) + " values; " + allowed(p);
      *out = std::move(l);
      return "";
    }
  }
  return p.key + ": unknown type";
}

std::string parseParam(const ParamInfo& p, const std::string& text, ParamValue* out) {
  const std::string t = trim(text);
  switch (p.type) {
    case ParamType::kDouble: {
      for (const std::string& word : p.choices)
        if (t == word) {
          *out = t;
          return "";
        }
      double v;
      const std::string err = parseDouble(p, t, &v);
      if (err.empty()) *out = v;
      return err;
    }
    case ParamType::kInt: {
      char* end = nullptr;
      errno = 0;
      const long long n = std::strtoll(t.c_str(), &end, 10);
      if (!t.empty() && end == t.c_str() + t.size() && errno != ERANGE) {
        *out = static_cast<std::int64_t>(n);
        return "";
      }
      // "1e3" is an integer; "3.5" is a number but not an integer (checkParam says so)
      double v;
      if (parseDouble(p, t, &v).empty()) {
        *out = v;
        return "";
      }
      return p.key + ": '" + t + "' is not an integer; " + allowed(p);
    }
    case ParamType::kBool:
      if (t == "true" || t == "1" || t == "True") *out = true;
      else if (t == "false" || t == "0" || t == "False") *out = false;
      else return p.key + ": '" + t + "' is not a boolean; allowed true|false";
      return "";
    case ParamType::kEnum:
    case ParamType::kString:
      *out = t;
      return "";
    case ParamType::kVector: {
      std::vector<std::string> items;
      std::stringstream ss(t);
      std::string item;
      while (std::getline(ss, item, ',')) items.push_back(item);
      return parseParam(p, items, out);
    }
  }
  return p.key + ": unknown type";
}

std::string parseParam(const ParamInfo& p, const std::vector<std::string>& items, ParamValue* out) {
  if (p.type != ParamType::kVector) return p.key + ": a list is not allowed; " + allowed(p);
  std::vector<double> l;
  for (const std::string& item : items) {
    double v;
    const std::string err = parseDouble(p, item, &v);
    if (!err.empty()) return err;
    l.push_back(v);
  }
  *out = std::move(l);
  return "";
}

namespace {

std::string readMap(const YAML::Node& root, std::vector<std::pair<std::string, ParamText>>* out) {
  if (root.IsNull()) return "";
  if (!root.IsMap()) return "the file is not a map of key: value";
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    ParamText t;
    const YAML::Node& n = kv.second;
    if (n.IsScalar()) {
      t.scalar = n.Scalar();
    } else if (n.IsSequence()) {
      t.is_list = true;
      for (const auto& item : n) {
        if (!item.IsScalar()) return key + ": nested lists are not allowed";
        t.items.push_back(item.Scalar());
      }
    } else {
      return key + ": expected a value or a list, got " + (n.IsMap() ? "a map" : "nothing");
    }
    out->emplace_back(key, std::move(t));
  }
  return "";
}

}  // namespace

std::string readYamlMap(const std::string& source, bool is_file,
                        std::vector<std::pair<std::string, ParamText>>* out) {
  try {
    if (!is_file) return readMap(YAML::Load(source), out);
    const std::string err = readMap(YAML::LoadFile(source), out);
    return err.empty() ? err : source + ": " + err;
  } catch (const YAML::BadFile&) {
    return source + ": cannot be read";
  } catch (const YAML::Exception& ex) {
    return is_file ? source + ": " + ex.what() : std::string("YAML: ") + ex.what();
  }
}

}  // namespace core
}  // namespace domino_sim
