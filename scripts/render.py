#!/usr/bin/env python3
"""Render a ryushi snapshot as a PNG: the particles, coloured by one field.

    /usr/bin/python3 scripts/render.py out/dam/snapshots/dam_000040.vtu -f pressure -o dam.png
    /usr/bin/python3 scripts/render.py out/dam/dam.pvd --time 0.2 -f velocity --component magnitude
    /usr/bin/python3 scripts/render.py out/box3d/box3d.pvd --plane xz -f kind

Input: a .vtu written by ryushi (io/vtu_writer) or a .pvd collection (its last snapshot, or the
one nearest --time). Colours: `kind` is categorical (fluid, wall, dummy, solid, thin_wall) with
a legend; any other field gets a colour bar; vector fields show their magnitude unless
--component picks one. 3D snapshots show the layer of particles nearest the middle (or
--slice-at) along the axis normal to --plane (default xz); --project draws all of them
projected, nearest on top. Markers are one particle spacing wide (the `spacing` field, else the median
nearest-neighbour distance). Needs numpy and matplotlib only; exits 1 with a one-line message
on a bad file or unknown field.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from vtu import VtuError, read_pvd, read_vtu  # noqa: E402

KIND_NAMES = ["fluid", "wall", "dummy", "solid", "thin_wall"]
KIND_COLOURS = ["#3b7dd8", "#555555", "#b8b8b8", "#d9822b", "#c0392b"]
PLANES = {"xy": (0, 1, 2, +1), "xz": (0, 2, 1, -1), "yz": (1, 2, 0, +1)}  # axes, depth axis, viewer side


class RenderError(Exception):
    pass


def parse_args(argv):
    p = argparse.ArgumentParser(description="Render a ryushi VTU snapshot (or the last of a PVD) as a PNG.")
    p.add_argument("input", help="snapshot .vtu or collection .pvd")
    p.add_argument("-f", "--field", help="field to colour by (default: kind)")
    p.add_argument("-o", "--output", help="PNG to write (default: the snapshot's name with .png)")
    p.add_argument("--component", default="magnitude", help="vector fields: 0, 1, 2 or magnitude (default)")
    p.add_argument("--size", type=float, default=8.0, help="figure width in inches (default 8; 150 dpi)")
    p.add_argument("--title", help="title (default: snapshot name, time, particle count)")
    p.add_argument("--time", type=float, help="with a .pvd: the snapshot nearest this time (default: last)")
    p.add_argument("--plane", choices=sorted(PLANES), help="3D: projection plane (default xz)")
    p.add_argument("--slice-at", type=float, default=None,
                   help="3D: draw the layer of particles nearest this coordinate along the axis normal to "
                        "--plane (default: the middle of the particles' extent)")
    p.add_argument("--project", action="store_true",
                   help="3D: draw every particle projected on --plane instead of one layer")
    p.add_argument("--dpi", type=int, default=150, help=argparse.SUPPRESS)
    return p.parse_args(argv)


def pick_snapshot(path: Path, time):
    if path.suffix.lower() == ".pvd":
        series = read_pvd(path)
        if not series:
            raise RenderError(f"{path}: the collection has no snapshots yet")
        if time is None:
            return series[-1][1]
        return min(series, key=lambda e: abs(e[0] - time))[1]
    if time is not None:
        raise RenderError("--time needs a .pvd collection")
    return path


def field_values(snap, name, component):
    if name not in snap.point_data:
        have = ", ".join(snap.point_data) or "none"
        raise RenderError(f"{snap.path}: unknown field '{name}' (fields: {have})")
    v = np.asarray(snap.point_data[name])
    if v.ndim == 1:
        return v.astype(float), name
    if component == "magnitude":
        return np.linalg.norm(v.astype(float), axis=1), f"|{name}|"
    try:
        c = int(component)
    except ValueError:
        raise RenderError(f"--component must be 0, 1, 2 or magnitude, not '{component}'") from None
    if not 0 <= c < v.shape[1]:
        raise RenderError(f"{snap.path}: field '{name}' has {v.shape[1]} components, no component {c}")
    return v[:, c].astype(float), f"{name}[{'xyz'[c] if v.shape[1] == 3 else c}]"


def particle_spacing(snap):
    """Spacing l0 for the marker size: the `spacing` field, else the median nearest-neighbour distance."""
    s = snap.point_data.get("spacing")
    if s is not None and s.size and np.all(np.isfinite(s)) and np.median(s) > 0:
        return float(np.median(s))
    x = snap.points
    n = x.shape[0]
    if n < 2:
        return 1.0
    rng = np.random.default_rng(0)
    sample = x[rng.choice(n, size=min(n, 200), replace=False)]
    nearest = np.full(sample.shape[0], np.inf)
    for start in range(0, n, 20000):
        d2 = ((sample[:, None, :] - x[None, start:start + 20000, :]) ** 2).sum(axis=2)
        d2[d2 == 0] = np.inf  # the particle itself
        nearest = np.minimum(nearest, d2.min(axis=1))
    nearest = np.sqrt(nearest[np.isfinite(nearest)])
    return float(np.median(nearest)) if nearest.size else 1.0


def render(args):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import BoundaryNorm, ListedColormap
    from matplotlib.lines import Line2D

    source = Path(args.input)
    vtu_path = pick_snapshot(source, args.time)
    snap = read_vtu(vtu_path)
    n = snap.points.shape[0]
    name = args.field or ("kind" if "kind" in snap.point_data else None)
    if name is not None:
        values, label = field_values(snap, name, args.component)
    else:
        values, label = np.zeros(n), None

    if snap.is_2d and args.plane is None:
        a, b, depth, side = PLANES["xy"]
    else:
        a, b, depth, side = PLANES[args.plane or "xz"]
    spacing = particle_spacing(snap)
    keep = np.arange(n)
    layer = None
    if not snap.is_2d and not args.project and n:
        # One layer of particles (half a spacing either side of the plane nearest --slice-at):
        # a projection would show only the walls in front of what is inside.
        d = snap.points[:, depth]
        target = args.slice_at if args.slice_at is not None else 0.5 * (d.min() + d.max())
        layer = d[np.argmin(np.abs(d - target))]
        keep = np.nonzero(np.abs(d - layer) <= 0.5 * spacing)[0]
    order = keep[np.argsort(side * snap.points[keep, depth], kind="stable")]  # nearest drawn last
    x, y, values = snap.points[order, a], snap.points[order, b], values[order]
    if n:
        lo = np.array([x.min(), y.min()]) - spacing
        hi = np.array([x.max(), y.max()]) + spacing
    else:
        lo, hi = np.array([0.0, 0.0]), np.array([1.0, 1.0])
    extent = np.maximum(hi - lo, 1e-300)
    width = args.size
    height = float(np.clip(width * extent[1] / extent[0] * 0.9 + 0.8, 0.35 * width, 1.4 * width))
    fig, ax = plt.subplots(figsize=(width, height), dpi=args.dpi, layout="constrained")

    if name == "kind":
        codes = np.rint(values).astype(int)
        cmap = ListedColormap(KIND_COLOURS)
        sc = ax.scatter(x, y, c=np.clip(codes, 0, 4), cmap=cmap, norm=BoundaryNorm(np.arange(-0.5, 5.5), 5),
                        s=1, marker="o", linewidths=0)
        present = sorted(set(codes.tolist()))
        handles = [Line2D([], [], ls="", marker="o", ms=8, color=KIND_COLOURS[min(max(k, 0), 4)],
                          label=KIND_NAMES[k] if 0 <= k < 5 else f"kind {k}") for k in present]
        ax.legend(handles=handles, title="kind", loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)
    elif name is not None:
        sc = ax.scatter(x, y, c=values, cmap="viridis", s=1, marker="o", linewidths=0)
        fig.colorbar(sc, ax=ax, label=label, shrink=0.9)
    else:
        sc = ax.scatter(x, y, color=KIND_COLOURS[0], s=1, marker="o", linewidths=0)

    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel(f"{'xyz'[a]} [m]")
    ax.set_ylabel(f"{'xyz'[b]} [m]")
    if args.title is not None:
        title = args.title
    else:
        t = snap.time
        title = f"{vtu_path.stem}   t = {t:.6g} s" if t is not None else vtu_path.stem
        if snap.is_2d:
            title += f"   ({n} particles)"
        elif layer is None:
            title += f"   ({n} particles, projected on {'xyz'[a]}{'xyz'[b]})"
        else:
            title += f"\n{len(order)} of {n} particles: layer {'xyz'[depth]} = {layer:.4g} m"
    ax.set_title(title)

    # Marker diameter: 0.95 particle spacing (a hairline gap shows the arrangement), in points,
    # from the axes' final size on the page.
    fig.canvas.draw()
    box = ax.get_window_extent()
    points_per_unit = min(box.width / extent[0], box.height / extent[1]) * 72.0 / fig.dpi
    diameter = max(0.95 * spacing * points_per_unit, 0.3)
    sc.set_sizes([diameter ** 2])

    out = Path(args.output) if args.output else vtu_path.with_suffix(".png")
    try:
        fig.savefig(out)
    except OSError as e:
        raise RenderError(f"cannot write {out}: {e.strerror}") from None
    plt.close(fig)
    return out


def main(argv=None):
    args = parse_args(argv)
    try:
        out = render(args)
    except (VtuError, RenderError) as e:
        print(f"render.py: error: {e}", file=sys.stderr)
        return 1
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
