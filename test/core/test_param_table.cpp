// ParamTable<Config> on a small settings struct: typed set/get, conversions, ranges with
// open and closed ends, enums, lists, retired keys, the YAML edge and defaults.
#include <gtest/gtest.h>

#include <cmath>

#include "domino_sim/core/param_table.h"

using namespace domino_sim::core;

namespace {

enum class Shape { kRound, kSquare };

struct Toy {
  double rate{};
  int n{};
  bool on{};
  Shape shape{};
  std::string mode;
  std::string path;
  std::vector<double> xs;
};

ParamTable<Toy> toyTable() {
  ParamTable<Toy> t;
  t.group("a");
  t.real("rate", "Hz", ParamBounds::openLo(0.0, 10.0), 2.5, "a rate", [](auto& c) -> auto& { return c.rate; });
  t.integer("n", "-", -3, 7, 4, "a count", [](auto& c) -> auto& { return c.n; });
  t.group("b");
  t.boolean("on", true, "a switch", [](auto& c) -> auto& { return c.on; });
  t.enumeration<Shape>("shape", {{"round", Shape::kRound}, {"square", Shape::kSquare}}, Shape::kSquare,
                       "a shape", [](auto& c) -> auto& { return c.shape; });
  t.choice("mode", {"x", "y"}, "y", "a mode", [](auto& c) -> auto& { return c.mode; });
  t.text("path", "a file path", "f.txt", "a path", [](auto& c) -> auto& { return c.path; });
  ParamInfo p;
  p.key = "xs";
  p.type = ParamType::kVector;
  p.bounds = ParamBounds::openHi(0.0, 1.0);
  p.sizes = {2};
  p.range = "two values, each in " + p.bounds.text();
  p.def = std::vector<double>{0.0, 0.5};
  p.doc = "a list";
  t.add(p, [](const Toy& c) { return ParamValue(c.xs); }, [](Toy& c, const ParamValue& v) { c.xs = std::get<std::vector<double>>(v); });
  t.retire("old", "old is no longer needed; ignored");
  return t;
}

const ParamTable<Toy>& table() {
  static const ParamTable<Toy> t = toyTable();
  return t;
}

}  // namespace

TEST(ParamTable, DefaultsTypesAndGroups) {
  Toy c;
  table().applyDefaults(c);
  EXPECT_EQ(c.rate, 2.5);
  EXPECT_EQ(c.n, 4);
  EXPECT_TRUE(c.on);
  EXPECT_EQ(c.shape, Shape::kSquare);
  EXPECT_EQ(c.mode, "y");
  EXPECT_EQ(c.path, "f.txt");
  EXPECT_EQ(c.xs, (std::vector<double>{0.0, 0.5}));
  EXPECT_EQ(table().validate(c), "");
  for (const ParamInfo& p : table().infos()) EXPECT_EQ(*table().get(c, p.key), p.def) << p.key;
  EXPECT_EQ(table().find("rate")->info.group, "a");
  EXPECT_EQ(table().find("shape")->info.group, "b");
  EXPECT_EQ(table().find("rate")->info.range, "(0, 10]");
  EXPECT_EQ(table().find("n")->info.range, "[-3, 7]");
  EXPECT_EQ(table().find("shape")->info.range, "round|square");
  EXPECT_EQ(table().find("shape")->info.def, ParamValue(std::string("square")));
  EXPECT_FALSE(table().get(c, "nope").has_value());
}

TEST(ParamTable, OpenAndClosedEnds) {
  Toy c;
  table().applyDefaults(c);
  EXPECT_EQ(table().set(c, "rate", 0.0), "rate: 0 is out of range; allowed (0, 10] Hz");
  EXPECT_EQ(table().set(c, "rate", 10.0), "");
  EXPECT_EQ(table().set(c, "n", std::int64_t{-3}), "");
  EXPECT_EQ(table().set(c, "n", std::int64_t{8}), "n: 8 is out of range; allowed [-3, 7]");
  EXPECT_EQ(table().set(c, "xs", std::vector<double>{0.0, 1.0}), "xs: 1 is out of range; allowed [0, 1)");
  EXPECT_EQ(table().set(c, "xs", std::vector<double>{0.5}), "xs: '0.5' has 1 values; allowed two values, each in [0, 1)");
}

TEST(ParamTable, Conversions) {
  Toy c;
  table().applyDefaults(c);
  EXPECT_EQ(table().set(c, "rate", std::int64_t{3}), "");  // integer for a double key
  EXPECT_EQ(c.rate, 3.0);
  EXPECT_EQ(table().set(c, "n", 5.0), "");  // integral double for an integer key
  EXPECT_EQ(c.n, 5);
  EXPECT_EQ(table().set(c, "n", 5.5), "n: 5.5 is not an integer; allowed [-3, 7]");
  EXPECT_EQ(table().set(c, "n", std::nan("")), "n: nan is not an integer; allowed [-3, 7]");
  EXPECT_EQ(table().set(c, "on", std::int64_t{0}), "");  // a ROS 0/1
  EXPECT_FALSE(c.on);
  EXPECT_EQ(table().set(c, "on", std::string("yes")), "on: 'yes' is not a boolean; allowed true|false");
  EXPECT_EQ(table().set(c, "rate", std::string("3")), "rate: '3' is not a number; allowed (0, 10] Hz")
      << "typed set never parses text";
  EXPECT_EQ(table().set(c, "shape", std::string("round")), "");
  EXPECT_EQ(c.shape, Shape::kRound);
  EXPECT_EQ(table().set(c, "mode", std::string("z")), "mode: 'z' is not allowed; allowed x|y");
  EXPECT_EQ(table().set(c, "path", std::string("any thing")), "");
  EXPECT_EQ(c.path, "any thing");
  EXPECT_EQ(c.n, 5) << "failed sets change nothing";
}

TEST(ParamTable, TextEdge) {
  Toy c;
  table().applyDefaults(c);
  ParamText t;
  t.scalar = " 7 ";
  EXPECT_EQ(table().setText(c, "rate", t), "");
  EXPECT_EQ(c.rate, 7.0);
  t.scalar = "0.25, 0.75";
  EXPECT_EQ(table().setText(c, "xs", t), "");
  EXPECT_EQ(c.xs, (std::vector<double>{0.25, 0.75}));
  t.scalar = "fast";
  EXPECT_EQ(table().setText(c, "rate", t), "rate: 'fast' is not a number; allowed (0, 10] Hz");
  t.scalar = "inf";
  EXPECT_EQ(table().setText(c, "rate", t), "rate: 'inf' is not a finite number; allowed (0, 10] Hz");
  t.scalar = "2.5";
  EXPECT_EQ(table().setText(c, "n", t), "n: 2.5 is not an integer; allowed [-3, 7]");
  t.scalar = "1e0";
  EXPECT_EQ(table().setText(c, "n", t), "");
  EXPECT_EQ(c.n, 1);
}

TEST(ParamTable, RetiredKeysWarnAndChangeNothing) {
  Toy c, before;
  table().applyDefaults(c);
  table().applyDefaults(before);
  std::vector<std::string> w;
  EXPECT_EQ(table().set(c, "old", 1.0, &w), "");
  ParamText t;
  t.scalar = "whatever";
  EXPECT_EQ(table().setText(c, "old", t, &w), "");
  EXPECT_EQ(w, (std::vector<std::string>{"old is no longer needed; ignored", "old is no longer needed; ignored"}));
  EXPECT_EQ(c.rate, before.rate);
  EXPECT_EQ(table().set(c, "older", 1.0).rfind("unknown key 'older'; known keys: rate, n, on, shape, mode, path, xs", 0), 0u);
  ASSERT_NE(table().retiredMessage("old"), nullptr);
  EXPECT_EQ(table().retiredMessage("rate"), nullptr);
}

TEST(ParamTable, Yaml) {
  Toy c;
  table().applyDefaults(c);
  std::vector<std::string> w;
  EXPECT_EQ(table().loadYaml("rate: 1\nxs: [0.1, 0.2]\nold: 3\nshape: round\n", false, c, &w), "");
  EXPECT_EQ(c.rate, 1.0);
  EXPECT_EQ(c.xs, (std::vector<double>{0.1, 0.2}));
  EXPECT_EQ(c.shape, Shape::kRound);
  EXPECT_EQ(w.size(), 1u);
  EXPECT_EQ(table().loadYaml("rate: 2\nn: [1, 2]\n", false, c), "n: a list is not allowed; allowed [-3, 7]");
  EXPECT_EQ(c.rate, 1.0) << "a failed load changes nothing";
  EXPECT_EQ(table().loadYaml("xs: [[1]]\n", false, c), "xs: nested lists are not allowed");
  EXPECT_EQ(table().loadYaml("rate: {a: 1}\n", false, c), "rate: expected a value or a list, got a map");
  EXPECT_EQ(table().loadYaml("- 1\n", false, c), "the file is not a map of key: value");
  EXPECT_EQ(table().loadYaml("rate: [1\n", false, c).rfind("YAML: ", 0), 0u);
  EXPECT_EQ(table().loadYaml("/nonexistent/t.yaml", true, c), "/nonexistent/t.yaml: cannot be read");
}

TEST(ParamTable, ADefaultOutOfItsRangeIsABug) {
  ParamTable<Toy> t;
  EXPECT_THROW(t.real("rate", "Hz", ParamBounds::openLo(0.0, 1.0), 0.0, "x", [](auto& c) -> auto& { return c.rate; }),
               std::logic_error);
}

TEST(ParamTable, Formatting) {
  EXPECT_EQ(formatNumber(5e-5), "5e-5");
  EXPECT_EQ(formatNumber(1e-3), "0.001");
  EXPECT_EQ(formatNumber(-1), "-1");
  EXPECT_EQ(formatNumber(1.5708), "1.5708");
  EXPECT_EQ(formatNumber(2147483647.0), "2147483647");
  EXPECT_EQ(formatNumber(1e30), "1e30");
  EXPECT_EQ(formatValue(ParamValue(true)), "true");
  EXPECT_EQ(formatValue(ParamValue(std::int64_t{-2})), "-2");
  EXPECT_EQ(formatValue(ParamValue(std::string("ab3"))), "ab3");
  EXPECT_EQ(ParamBounds::openHi(0, 1).text(), "[0, 1)");
  EXPECT_EQ(std::string(toString(ParamType::kVector)), "vector");
}
