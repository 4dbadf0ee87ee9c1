"""Shared helpers of the ryushi validation harness (docs/validation.md).

A case's `run` script (run under /usr/bin/python3) uses them to
  - parse `run [--quick] [--out DIR]`                    -> parse_args
  - find and call its compiled driver (RYUSHI_BUILD_DIR)  -> find_driver, run_driver
  - print one metric line per compared quantity,
    write metrics.csv and return the exit status          -> Report
  - write CSVs and log-log convergence plots              -> write_csv, loglog_plot
`run_all` reads the metric lines back with parse_metric_line.

Metric line (one per metric, E and T relative errors in percent, pass when E <= T):
  metric NAME measured X reference Y error E tolerance T pass|fail
A quantity that has no reference to compare with (a case whose reference is not public) is
reported as a measured line instead, listed apart in the summary:
  measured NAME X UNIT
"""
import argparse
import csv
import math
import os
import subprocess
import sys
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[2]
METRIC_FIELDS = ("name", "measured", "reference", "error", "tolerance", "status")


def parse_args(case_dir, description):
    """`run [--quick] [--out DIR]`; the output directory is created (default <case>/out)."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("--quick", action="store_true", help="coarse version that fits in CI")
    parser.add_argument("--out", type=Path, default=Path(case_dir) / "out",
                        help="directory for plots and CSV (default: <case>/out)")
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    return args


def build_dir():
    """The CMake build directory: $RYUSHI_BUILD_DIR, else <repo root>/build."""
    return Path(os.environ.get("RYUSHI_BUILD_DIR", REPO_ROOT / "build"))


def find_driver(case, target):
    """Path of the driver `target` of validation case `case`; exits 2 with advice if missing."""
    path = build_dir() / "validation" / case / target
    if not os.access(path, os.X_OK):
        sys.exit(f"validation/{case}: driver '{target}' not found at {path}.\n"
                 f"Build it: cmake --build {build_dir()} --target {target}\n"
                 "(or point RYUSHI_BUILD_DIR at the build directory that has it)")
    return path


def run_driver(path, *args):
    """Run a driver and return its stdout; exits 2 with its stderr if it fails."""
    cmd = [str(path), *map(str, args)]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        sys.exit(f"driver failed (exit {proc.returncode}): {' '.join(cmd)}\n{proc.stderr}")
    return proc.stdout


def relative_error_percent(measured, reference):
    """|measured - reference| / |reference| in percent (absolute if the reference is 0)."""
    diff = abs(measured - reference)
    return 100.0 * (diff / abs(reference) if reference != 0 else diff)


def fmt(x):
    return f"{x:.10g}"


class Report:
    """Collects the metrics of one case run."""

    def __init__(self, out_dir):
        self.out_dir = Path(out_dir)
        self.metrics = []
        self.measured = []

    def add(self, name, measured, reference, tolerance_percent):
        """A metric compared by relative error; returns True if it passes."""
        if " " in name:
            raise ValueError(f"metric name '{name}' has a space")
        error = relative_error_percent(measured, reference)
        ok = math.isfinite(error) and error <= tolerance_percent
        self.metrics.append(dict(name=name, measured=measured, reference=reference, error=error,
                                 tolerance=tolerance_percent, status="pass" if ok else "fail"))
        return ok

    def measure(self, name, value, unit):
        """A quantity without a reference (no tolerance, no pass or fail)."""
        if " " in name or " " in unit:
            raise ValueError(f"measured name '{name}' or unit '{unit}' has a space")
        self.measured.append((name, value, unit))

    def finish(self):
        """Print the metric and measured lines, write metrics.csv; the exit status (1 if any
        metric fails, or if the case reported nothing)."""
        for name, value, unit in self.measured:
            print(f"measured {name} {fmt(value)} {unit}")
        for m in self.metrics:
            print(metric_line(m))
        write_csv(self.out_dir / "metrics.csv", METRIC_FIELDS,
                  [[m[k] for k in METRIC_FIELDS] for m in self.metrics])
        failed = [m["name"] for m in self.metrics if m["status"] != "pass"]
        if failed:
            print(f"FAILED: {', '.join(failed)}", file=sys.stderr)
        return 1 if failed or not (self.metrics or self.measured) else 0


def metric_line(m):
    return (f"metric {m['name']} measured {fmt(m['measured'])} reference {fmt(m['reference'])} "
            f"error {fmt(m['error'])} tolerance {fmt(m['tolerance'])} {m['status']}")


def parse_metric_line(line):
    """The metric of a line `metric NAME measured X ... pass|fail`, or None for other lines."""
    w = line.split()
    if (len(w) != 11 or w[0] != "metric" or w[2] != "measured" or w[4] != "reference"
            or w[6] != "error" or w[8] != "tolerance" or w[10] not in ("pass", "fail")):
        return None
    return dict(name=w[1], measured=float(w[3]), reference=float(w[5]), error=float(w[7]),
                tolerance=float(w[9]), status=w[10])


def parse_measured_line(line):
    """(name, value, unit) of a line `measured NAME X UNIT`, or None for other lines."""
    w = line.split()
    if len(w) != 4 or w[0] != "measured":
        return None
    try:
        return w[1], float(w[2]), w[3]
    except ValueError:
        return None


def write_csv(path, header, rows):
    with open(path, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(header)
        writer.writerows(rows)


def read_reference_csv(path):
    """Rows of a reference CSV as dicts; lines starting with '#' are comments (the citation)."""
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def observed_order(h, e):
    """Order p of e ~ h^p from the two finest resolutions (h sorted decreasing)."""
    return math.log(e[-2] / e[-1]) / math.log(h[-2] / h[-1])


def loglog_plot(path, title, xlabel, ylabel, series, slope=None):
    """series: list of (label, x, y). slope: draw a reference line of that slope."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 5))
    for label, x, y in series:
        ax.loglog(x, y, "o-", label=label, markersize=4)
    if slope is not None and series:
        x0 = min(min(s[1]) for s in series)
        x1 = max(max(s[1]) for s in series)
        y0 = min(s[2][-1] for s in series) / 2
        ax.loglog([x0, x1], [y0, y0 * (x1 / x0) ** slope], "k--", label=f"slope {slope}")
    ax.set_title(title)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
