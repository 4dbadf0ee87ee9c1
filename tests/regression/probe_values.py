#!/usr/bin/python3
"""Regression check of an example case by numbers: a few probe values of a run against stored ones.

probe_values.py check RUN_DIR EXPECTED.csv     exit 1 naming every value off by more than its tolerance
probe_values.py write RUN_DIR EXPECTED.csv TOLERANCE WHY [PROBE:COLUMN@ROW ...]
    store the values (ROW: a row index of the probe CSV, negative from the end; default: every
    column of every probe at its first and last row) with the relative tolerance and its reason

EXPECTED.csv: probe,column,time,value,tolerance,why (lines starting with # are comments). A value
is compared at the row of the same time; |measured - expected| <= tolerance * max(|expected|, floor),
floor = 1e-6 x the largest |expected| of that probe column: a value that is zero to round-off
(the tip of an unloaded plate, 1e-17 m beside 3e-4 m later) is compared to tolerance x 1e-6 x
that largest, some 40 double-precision round-offs of it, not to its own noise.
"""
import csv
import sys
from pathlib import Path


def read_probe(run_dir, name):
    with open(Path(run_dir) / "probes" / f"{name}.csv") as f:
        rows = list(csv.reader(f))
    header, values = rows[0], [[float(v) for v in r] for r in rows[1:]]
    return header, values


def check(run_dir, expected_file):
    failures, count = [], 0
    largest = {}
    with open(expected_file) as f:
        expected = list(csv.DictReader(line for line in f if not line.startswith("#")))
    for e in expected:
        key = (e["probe"], e["column"])
        largest[key] = max(largest.get(key, 0.0), abs(float(e["value"])))
    for e in expected:
        header, rows = read_probe(run_dir, e["probe"])
        column = header.index(e["column"])
        t, value, tol = float(e["time"]), float(e["value"]), float(e["tolerance"])
        match = [r for r in rows if abs(r[0] - t) <= 1e-9 * max(1.0, abs(t))]
        if not match:
            failures.append(f"{e['probe']}.{e['column']}: no row at t = {t:g} s")
            continue
        got = match[0][column]
        scale = max(abs(value), 1e-6 * largest[(e["probe"], e["column"])])
        count += 1
        if not abs(got - value) <= tol * scale:
            failures.append(f"{e['probe']}.{e['column']} at t = {t:g} s: {got!r}, expected {value!r} "
                            f"(relative difference {abs(got - value) / scale:.3g} > tolerance {tol:g}: {e['why']})")
    for f_ in failures:
        print(f"regression: {f_}", file=sys.stderr)
    print(f"{count} probe values compared, {len(failures)} off")
    return 1 if failures or count == 0 else 0


def write(run_dir, expected_file, tolerance, why, picks):
    out = []
    probes = sorted(p.stem for p in (Path(run_dir) / "probes").glob("*.csv"))
    if not picks:
        picks = [f"{p}:*@0" for p in probes] + [f"{p}:*@-1" for p in probes]
    for pick in picks:
        name, rest = pick.split(":")
        column, row = rest.split("@")
        header, rows = read_probe(run_dir, name)
        r = rows[int(row)]
        for c in (header[1:] if column == "*" else [column]):
            entry = [name, c, repr(r[0]), repr(r[header.index(c)]), tolerance, why]
            if entry not in out:  # a run of one step has one row: first and last are the same
                out.append(entry)
    with open(expected_file, "w", newline="") as f:
        f.write(f"# Written by tests/regression/probe_values.py write from {run_dir}\n")
        w = csv.writer(f)
        w.writerow(["probe", "column", "time", "value", "tolerance", "why"])
        w.writerows(out)


if __name__ == "__main__":
    if len(sys.argv) >= 4 and sys.argv[1] == "check":
        sys.exit(check(sys.argv[2], sys.argv[3]))
    if len(sys.argv) >= 6 and sys.argv[1] == "write":
        write(sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5], sys.argv[6:])
        sys.exit(0)
    sys.exit(__doc__)
