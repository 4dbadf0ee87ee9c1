#!/usr/bin/python3
"""The layers of src/ryushi (docs/architecture.md): a folder includes only its own headers and
those of the folders in the layers below it; case/ builds runs and nothing includes it.
Exits 1 naming every include that runs the wrong way."""
import re
import sys
from pathlib import Path

LAYERS = [
    ["core"],
    ["kernels", "neighbors", "linsolve"],
    ["operators", "io"],
    ["geometry", "scheme"],
    ["fluid", "structure"],
    ["fsi"],
    ["case"],
]
RANK = {folder: rank for rank, folders in enumerate(LAYERS) for folder in folders}
SRC = Path(__file__).resolve().parents[1] / "src" / "ryushi"

bad = []
for path in sorted(SRC.rglob("*.[ch]pp")):
    folder = path.relative_to(SRC).parts[0]
    if folder not in RANK:
        bad.append(f"{path}: folder '{folder}' is in no layer (tests/layers_test.py)")
        continue
    for n, line in enumerate(path.read_text().splitlines(), 1):
        m = re.match(r'\s*#include "ryushi/([a-z_]+)/', line)
        if m and m.group(1) != folder and RANK.get(m.group(1), 99) >= RANK[folder]:
            bad.append(f"{path.relative_to(SRC.parents[1])}:{n}: '{folder}' includes '{m.group(1)}' "
                       f"(layer {RANK.get(m.group(1))} >= {RANK[folder]})")
for b in bad:
    print(b)
print(f"layers: {len(bad)} include(s) the wrong way")
sys.exit(1 if bad else 0)
