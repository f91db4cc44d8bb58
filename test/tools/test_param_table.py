#!/usr/bin/python3
"""Every place that writes a parameter down agrees with the typed tables: config/paper.yaml,
the README's parameter table and cfg/Wave.cfg against `domino_run --list-json` (the core's
table), Wave.cfg's node keys against the node's table (node_option_list).

usage: test_param_table.py DOMINO_RUN NODE_OPTION_LIST SOURCE_DIR"""
import json
import os
import subprocess
import sys
import types
import unittest

import yaml

EXE, NODE_LIST, SRC = (sys.argv[1:4] if len(sys.argv) > 3 else ("domino_run", "node_option_list", "."))


def read(*parts):
    with open(os.path.join(SRC, *parts)) as f:
        return f.read()


def table(exe):
    p = subprocess.run([exe, "--list-json"], capture_output=True, text=True, timeout=60, check=True)
    return {k["key"]: k for k in json.loads(p.stdout)["keys"]}


def number(v):
    """A YAML 1.1 reader keeps 1e-3 (no dot) as text; the C++ reader takes it as a number."""
    if isinstance(v, str):
        try:
            return float(v)
        except ValueError:
            return v
    return v


def wave_cfg_entries():
    """Run cfg/Wave.cfg with a stub ParameterGenerator (nothing is generated); return
    {name: dict(type, level, description, default, min, max, edit_method)}."""
    added = {}

    class Group:
        def add(self, name, paramtype, level, description, default=None, min=None, max=None, edit_method=""):
            added[name] = dict(type=paramtype, level=level, description=description, default=default,
                               min=min, max=max, edit_method=edit_method)

    class ParameterGenerator(Group):
        def add_group(self, name, **kw):
            return Group()

        def const(self, name, paramtype, value, descr):
            return dict(name=name, type=paramtype, value=value, description=descr)

        def enum(self, constants, description):
            return dict(constants=constants, description=description)

        def generate(self, pkg, node, name):
            return 0

    gen_mod = types.ModuleType("dynamic_reconfigure.parameter_generator_catkin")
    gen_mod.ParameterGenerator = ParameterGenerator
    for t in ("double_t", "int_t", "str_t", "bool_t"):
        setattr(gen_mod, t, t)
    pkg = types.ModuleType("dynamic_reconfigure")
    pkg.parameter_generator_catkin = gen_mod
    saved = {k: sys.modules.get(k) for k in ("dynamic_reconfigure", gen_mod.__name__)}
    sys.modules["dynamic_reconfigure"] = pkg
    sys.modules[gen_mod.__name__] = gen_mod
    try:
        path = os.path.join(SRC, "cfg", "Wave.cfg")
        code = compile(read("cfg", "Wave.cfg"), path, "exec")
        try:
            exec(code, {"__name__": "__main__", "exit": sys.exit})
        except SystemExit as e:
            assert not e.code, "Wave.cfg exited with %r" % e.code
    finally:
        for k, v in saved.items():
            if v is None:
                sys.modules.pop(k, None)
            else:
                sys.modules[k] = v
    return added


class ParamTable(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.core = table(EXE)
        cls.node = table(NODE_LIST)

    def test_paper_yaml_holds_every_key_at_its_default_with_its_range(self):
        text = read("config", "paper.yaml")
        values = yaml.safe_load(text)
        comments = {}
        for line in text.splitlines():
            if line[:1].isalpha() and ":" in line and "#" in line:
                comments[line.split(":", 1)[0]] = line.split("#", 1)[1]
        keys = {k for k, p in self.core.items() if not p["derived"]}
        self.assertEqual(set(values), keys, "paper.yaml keys against the table")
        for key in sorted(keys):
            p = self.core[key]
            self.assertEqual(number(values[key]), p["default"], key)
            self.assertIn("(%s); %s" % (p["unit"], p["range"]), comments.get(key, ""),
                          "%s: the comment should say (unit); range" % key)

    def test_readme_table_is_the_list_markdown_output(self):
        md = subprocess.run([EXE, "--list-markdown"], capture_output=True, text=True, timeout=60,
                            check=True).stdout
        readme = read("README.md")
        begin, end = "<!-- params:begin -->\n", "<!-- params:end -->"
        self.assertIn(begin, readme)
        self.assertIn(end, readme)
        inside = readme.split(begin, 1)[1].split(end, 1)[0]
        self.assertEqual(inside.strip("\n"), md.strip("\n"),
                         "README parameter table differs from `domino_run --list-markdown`")

    def check_cfg_entry(self, name, e, p):
        self.assertEqual(e["description"], "%s (%s); %s" % (p["doc"], p["unit"], p["range"]), name)
        if p["type"] == "vector":
            self.assertEqual(e["type"], "str_t", name)
            self.assertEqual([float(x) for x in e["default"].split(",")], p["default"], name)
        elif p["type"] == "enum":
            self.assertEqual(e["type"], "str_t", name)
            self.assertEqual(e["default"], p["default"], name)
            self.assertEqual([c["value"] for c in e["edit_method"]["constants"]], p["choices"], name)
        elif p["type"] == "bool":
            self.assertEqual(e["type"], "bool_t", name)
            self.assertIs(e["default"], p["default"], name)
        else:
            self.assertEqual(e["type"], {"int": "int_t", "double": "double_t"}[p["type"]], name)
            self.assertEqual(e["default"], p["default"], name)
            self.assertEqual(type(e["default"]), type(p["default"]), name)
            # an open bound: dynamic_reconfigure has closed ends, the core refuses the bound
            self.assertEqual(e["min"], p["lo"], name)
            self.assertEqual(e["max"], p["hi"], name)

    def test_wave_cfg_matches_the_tables(self):
        entries = wave_cfg_entries()
        core_keys = [k for k in entries if k in self.core]
        node_keys = [k for k in entries if k in self.node]
        self.assertEqual(sorted(core_keys + node_keys), sorted(entries), "Wave.cfg names a key in no table")
        self.assertEqual(sorted(node_keys),
                         ["contact_markers", "floor_events", "real_time_factor", "state_rate", "tf_rate"])
        for name in core_keys:
            self.check_cfg_entry(name, entries[name], self.core[name])
        for name in node_keys:
            self.check_cfg_entry(name, entries[name], self.node[name])

    def test_list_json_fields(self):
        for tbl in (self.core, self.node):
            for key, p in tbl.items():
                for f in ("type", "unit", "range", "lo", "hi", "lo_open", "hi_open", "choices", "default",
                          "doc", "group"):
                    self.assertIn(f, p, key)
        seed = self.core["seed"]
        self.assertEqual((seed["lo"], seed["hi"], seed["range"]), (0, 2147483647, "[0, 2147483647]"))
        s = self.core["spacing_ratio"]
        self.assertEqual((s["lo"], s["hi"], s["lo_open"], s["hi_open"]), (0.0, 10.0, True, False))
        self.assertEqual(self.core["friction_model"]["choices"], ["spring", "dynamic"])
        self.assertNotIn("pair_window", self.core)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]])
