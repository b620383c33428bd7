#!/usr/bin/env python3
"""No include climbs from a lower layer to a higher one (docs/architecture.md "Layers").

  tools/check_layers.py [SRC]     SRC defaults to src/froude; exit 1 and one line per climb
  tools/check_layers.py --check   also proves on a made-up tree that a climb is caught

A file under src/froude/LAYER/ may include "froude/OTHER/..." only where OTHER is LAYER or lies
below it in LAYERS; a folder not in LAYERS is an error, so a new folder must be placed.
"""
import os
import re
import sys
import tempfile

# From the ground up; folders on one line share a level.
LAYERS = [["sph"], ["particles"], ["neighbours"], ["backends"], ["boundaries"], ["bodies"],
          ["solver"], ["gauges"], ["io", "geometry"], ["parallel"], ["setup"], ["levels"], ["run"], ["towtank"]]
LEVEL = {name: i for i, group in enumerate(LAYERS) for name in group}
INCLUDE = re.compile(r'\s*#\s*include\s+"froude/(\w+)/')


def climbs(root):
    found = []
    for folder, _, files in sorted(os.walk(root)):
        for name in sorted(files):
            path = os.path.join(folder, name)
            layer = os.path.relpath(path, root).split(os.sep)[0]
            if layer not in LEVEL:
                if os.path.dirname(os.path.relpath(path, root)):
                    found.append(f"{path}: folder '{layer}' is not a layer (tools/check_layers.py LAYERS)")
                continue
            with open(path, encoding="utf-8", errors="replace") as f:
                for line_no, line in enumerate(f, 1):
                    m = INCLUDE.match(line)
                    if m and LEVEL.get(m.group(1), len(LAYERS)) > LEVEL[layer]:
                        found.append(f"{path}:{line_no}: {layer}/ includes {m.group(1)}/, a higher layer")
    return found


def self_test():
    with tempfile.TemporaryDirectory() as tmp:
        for rel, text in [("sph/a.hpp", '#include "froude/sph/b.hpp"\n'),
                          ("solver/s.hpp", '#include "froude/boundaries/x.hpp"\n'),
                          ("boundaries/x.cpp", '#include <cmath>\n  #include "froude/gauges/gauges.hpp"\n')]:
            os.makedirs(os.path.join(tmp, os.path.dirname(rel)), exist_ok=True)
            with open(os.path.join(tmp, rel), "w") as f:
                f.write(text)
        found = climbs(tmp)
        if len(found) != 1 or "boundaries/x.cpp:2: boundaries/ includes gauges/" not in found[0]:
            print("check_layers self-test failed:", found)
            return False
    return True


def main(argv):
    check = "--check" in argv
    args = [a for a in argv if a != "--check"]
    root = args[0] if args else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "src", "froude")
    if check and not self_test():
        return 1
    found = climbs(root)
    for line in found:
        print(line)
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
