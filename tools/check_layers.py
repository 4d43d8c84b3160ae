#!/usr/bin/env python3
"""Fails on an #include that runs up or sideways through corca's layers.

The layers are those the build declares (cmake/CorcaLayers.cmake), read from the layers.json that
CMake writes into the build tree: each layer's folders and files, the include prefixes of the
headers it generates, and the layers its target links. A file may include headers of its own
layer and of the layers below it (what its layer links, and what those link, all the way down);
any other include is an error, reported as file:line. Every C++ file of the scanned folders must
belong to a layer, and every quoted include must name a header some layer provides.

  check_layers.py --layers build/layers.json --root .   # check the tree
  check_layers.py --self-test                           # check the checker
"""

import argparse
import json
import os
import re
import sys
import tempfile

SCANNED = ["common", "io", "idl", "dds", "tools", "agent", "coordinator", "simhost", "tests"]
CPP_SUFFIXES = (".h", ".hpp", ".cpp", ".cc")
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def under(path, prefix):
    return path == prefix or path.startswith(prefix + "/")


def longest_match(path, prefixes):
    """The layer whose prefix is the longest one `path` starts with, or None."""
    best = None
    for prefix, layer in prefixes:
        if under(path, prefix) and (best is None or len(prefix) > len(best[0])):
            best = (prefix, layer)
    return best[1] if best else None


class Layers:
    def __init__(self, declaration):
        self.order = [layer["name"] for layer in declaration["layers"]]
        self.rank = {name: i for i, name in enumerate(self.order)}
        self.deps = {layer["name"]: layer["deps"] for layer in declaration["layers"]}
        layers = declaration["layers"]
        self.owned = [(p, layer["name"]) for layer in layers for p in layer["sources"]]
        generated = [(p, layer["name"]) for layer in layers for p in layer["generated"]]
        self.provided = self.owned + generated
        self.below = {}
        for name in self.order:
            reach = set()
            for dep in self.deps[name]:
                reach.add(dep)
                reach |= self.below.get(dep, set())
            self.below[name] = reach

    def declaration_errors(self):
        errors = []
        for name in self.order:
            for dep in self.deps[name]:
                if dep not in self.rank:
                    errors.append(f"layer {name} links {dep}, which is not a declared layer")
                elif self.rank[dep] >= self.rank[name]:
                    errors.append(f"layer {name} links {dep}, which is declared above it")
        return errors

    def owner(self, path):
        return longest_match(path, self.owned)

    def provider(self, header):
        return longest_match(header, self.provided)


def scanned_files(root):
    for top in SCANNED:
        for folder, dirs, files in os.walk(os.path.join(root, top)):
            dirs[:] = sorted(d for d in dirs if d != "node_modules")
            for name in sorted(files):
                if name.endswith(CPP_SUFFIXES):
                    yield os.path.relpath(os.path.join(folder, name), root).replace(os.sep, "/")


def check(root, layers):
    """Returns (errors, number of includes checked)."""
    errors = list(layers.declaration_errors())
    checked = 0
    for path in scanned_files(root):
        layer = layers.owner(path)
        if layer is None:
            errors.append(f"{path}:1: belongs to no layer (declare it in its CMakeLists.txt)")
            continue
        with open(os.path.join(root, path), encoding="utf-8") as text:
            lines = text.readlines()
        for number, line in enumerate(lines, 1):
            match = INCLUDE.match(line)
            if not match:
                continue
            header = match.group(1)
            checked += 1
            target = layers.provider(header)
            if target is None:
                beside = os.path.normpath(os.path.join(os.path.dirname(path), header))
                if os.path.isfile(os.path.join(root, beside)):
                    target = layers.owner(beside.replace(os.sep, "/"))
            where = f'{path}:{number}: includes "{header}"'
            if target is None:
                errors.append(f"{where}, which no layer provides")
            elif target != layer and target not in layers.below[layer]:
                if layer in layers.below[target]:
                    way, why = "up", "which is above it"
                else:
                    way, why = "sideways", "which it does not link"
                errors.append(f"{where}: {way} from layer {layer} to layer {target}, {why}")
    return errors, checked


def self_test():
    """A tree with one layer above another: includes down pass, up and sideways fail by line."""
    def layer(name, deps, generated=()):
        return {"name": name, "target": "t_" + name, "sources": ["common/" + name],
                "generated": list(generated), "deps": deps}

    declaration = {"layers": [layer("low", []), layer("side", []), layer("high", ["low"], ["gen"])]}
    files = {
        "common/low/low.h": "#pragma once\n",
        "common/side/side.h": "#pragma once\n",
        "common/high/high.h": '#pragma once\n#include "common/low/low.h"\n#include "gen/made.h"\n',
        "common/high/high.cpp": '#include "common/high/high.h"\n',
    }
    failures = []

    def run(extra):
        with tempfile.TemporaryDirectory() as root:
            for path, text in {**files, **extra}.items():
                os.makedirs(os.path.join(root, os.path.dirname(path)), exist_ok=True)
                with open(os.path.join(root, path), "w", encoding="utf-8") as out:
                    out.write(text)
            return check(root, Layers(declaration))[0]

    def expect(label, extra, wanted):
        errors = run(extra)
        if len(errors) != len(wanted) or any(w not in e for w, e in zip(wanted, errors)):
            failures.append(f"{label}: wanted {wanted}, got {errors}")

    expect("includes down", {}, [])
    expect("include up",
           {"common/low/low.cpp": '#include "common/low/low.h"\n\n#include "common/high/high.h"\n'},
           ['common/low/low.cpp:3: includes "common/high/high.h": up from layer low to layer high'])
    expect("include sideways", {"common/high/two.cpp": '#include "common/side/side.h"\n'},
           ['common/high/two.cpp:1: includes "common/side/side.h": sideways from layer high to '
            'layer side'])
    expect("unknown header", {"common/low/x.cpp": '#include "nowhere/x.h"\n'},
           ['common/low/x.cpp:1: includes "nowhere/x.h", which no layer provides'])
    expect("file of no layer", {"common/stray/s.h": "#pragma once\n"},
           ["common/stray/s.h:1: belongs to no layer"])
    declaration["layers"][0]["deps"] = ["high"]
    expect("declared upwards", {}, ["layer low links high, which is declared above it"])
    if failures:
        print("\n".join(failures))
        return 1
    print("check_layers self-test: up, sideways, unknown and stray includes are caught")
    return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--layers", help="layers.json from the build tree")
    parser.add_argument("--root", help="the source tree")
    parser.add_argument("--self-test", action="store_true")
    args = parser.parse_args()
    if args.self_test:
        return self_test()
    if not args.layers or not args.root:
        parser.error("--layers and --root are required")
    with open(args.layers, encoding="utf-8") as text:
        layers = Layers(json.load(text))
    errors, checked = check(args.root, layers)
    for error in errors:
        print(error)
    if errors:
        print(f"{len(errors)} include(s) break the layers "
              "(cmake/CorcaLayers.cmake, docs/architecture.md)")
        return 1
    print(f"{checked} includes checked: every one points down the {len(layers.order)} layers")
    return 0


if __name__ == "__main__":
    sys.exit(main())
