// Prints the node's option table as JSON (the same form as domino_run --list-json), for
// test/tools/test_param_table.py, which checks cfg/Wave.cfg's node keys against it.
#include <iostream>

#include "domino_sim/ros_bridge/params.h"
#include "param_list.h"

int main() {
  const auto& t = domino_sim::ros_bridge::nodeParamTable();
  std::cout << domino_sim::tools::paramListJson(t.infos(), t.retired()).dump(2) << "\n";
  return 0;
}
