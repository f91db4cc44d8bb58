// domino_run: run one domino scene without ROS, as fast as the machine allows.
//   domino_run [--config FILE] [--json FILE] [--quiet] [--list|--list-json|--list-markdown] key=value ...
// Keys override config/paper.yaml (or --config FILE); see --list for every key. Retired keys
// (pair_window) are accepted with a warning on stderr.
// Exit status: 0 done, 2 bad input, 3 numerical blow-up (the JSON then says why).
#include <limits.h>
#include <stdlib.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "domino_sim/core/params.h"
#include "param_list.h"
#include "run_report.h"

#ifndef DOMINO_SIM_DEFAULT_CONFIG
#define DOMINO_SIM_DEFAULT_CONFIG ""
#endif

namespace {

bool isFile(const std::string& p) { return !p.empty() && std::ifstream(p).good(); }

// The package's config/paper.yaml: in an install space or a devel space next to the
// executable (<prefix>/lib/domino_sim/domino_run -> <prefix>/share/domino_sim/config/), else
// the source tree this binary was built from (devel spaces share no config).
std::string defaultConfigPath() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (n > 0) {
    const std::string exe(buf, static_cast<std::size_t>(n));
    const std::string dir = exe.substr(0, exe.find_last_of('/'));
    const std::string shared = dir + "/../../share/domino_sim/config/paper.yaml";
    char real[4096];
    if (isFile(shared) && realpath(shared.c_str(), real)) return real;
  }
  return DOMINO_SIM_DEFAULT_CONFIG;
}

void usage(std::ostream& os) {
  os << "usage: domino_run [--config FILE] [--json FILE] [--quiet] [--list|--list-json|--list-markdown] key=value ...\n"
        "  --config FILE  base parameters (default: the package's config/paper.yaml, here\n"
        "                 " << defaultConfigPath() << ")\n"
        "  --json FILE    write the measurements and parameters as JSON\n"
        "  --quiet        no summary on stdout\n"
        "  --list         print every key with unit, range and meaning, then exit\n"
        "  --list-json    the same as JSON (type, unit, range, lo, hi, open ends, choices,\n"
        "                 default, doc, group of every key), then exit\n"
        "  --list-markdown  the same as a Markdown table (as in the README), then exit\n";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace domino_sim;
  std::string config_path = defaultConfigPath();
  std::string json_path;
  bool quiet = false;
  std::vector<std::string> kv;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--config" || a == "--json") {
      if (i + 1 >= argc) {
        std::cerr << "domino_run: " << a << " needs a file name\n";
        return 2;
      }
      (a == "--config" ? config_path : json_path) = argv[++i];
    } else if (a == "--quiet") {
      quiet = true;
    } else if (a == "--list" || a == "--list-json" || a == "--list-markdown") {
      const core::ParamTable<core::SimConfig>& t = core::simParamTable();
      if (a == "--list") std::cout << tools::paramListText(t.infos(), t.retired());
      if (a == "--list-json") std::cout << tools::paramListJson(t.infos(), t.retired()).dump(2) << "\n";
      if (a == "--list-markdown") std::cout << tools::paramListMarkdown(t.infos());
      return 0;
    } else if (a == "-h" || a == "--help") {
      usage(std::cout);
      return 0;
    } else if (a.rfind("--", 0) == 0) {
      std::cerr << "domino_run: unknown option '" << a << "'\n";
      usage(std::cerr);
      return 2;
    } else {
      kv.push_back(a);
    }
  }

  core::SimConfig cfg;
  std::vector<std::string> warnings;
  if (!config_path.empty()) {
    const std::string err = core::loadYamlFile(config_path, cfg, &warnings);
    if (!err.empty()) {
      std::cerr << "domino_run: " << err << "\n";
      return 2;
    }
  }
  std::string err = core::applyKeyValues(kv, cfg, &warnings);
  for (const std::string& w : warnings) std::cerr << "domino_run: warning: " << w << "\n";
  if (err.empty()) err = core::validateConfig(cfg);
  if (!err.empty()) {
    std::cerr << "domino_run: " << err << "\n";
    return 2;
  }

  // open the output before running, so that an unwritable path fails at once
  std::ofstream json_out;
  if (!json_path.empty()) {
    json_out.open(json_path);
    if (!json_out) {
      std::cerr << "domino_run: --json: cannot write '" << json_path << "'\n";
      return 2;
    }
  }

  tools::RunResult r;
  try {
    r = tools::runRow(cfg);
  } catch (const std::exception& ex) {
    std::cerr << "domino_run: " << ex.what() << "\n";
    return 2;
  }
  if (!quiet) std::cout << tools::summary(r);
  for (const std::string& w : r.warnings) std::cerr << "domino_run: warning: " << w << "\n";
  if (json_out.is_open()) {
    tools::writeJson(json_out, r);
    json_out << "\n";
    json_out.close();
    if (!json_out) {
      std::cerr << "domino_run: --json: writing '" << json_path << "' failed\n";
      return 2;
    }
  }
  if (!r.ok) {
    std::cerr << "domino_run: " << r.error << "\n";
    return 3;
  }
  return 0;
}
