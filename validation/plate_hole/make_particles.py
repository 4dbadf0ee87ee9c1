#!/usr/bin/python3
"""Particle arrangements of the quarter plate with a circular hole (references.md 2.3).

Quarter plate [0, L]^2 minus the disc r < a (hole centre at the origin), unit thickness.

lattice   the square lattice of spacing h = a / n_hole (points at (i h, j h), L / h and a / h
          integers) with r >= a: particles lie exactly on x = 0, y = 0, x = L, y = L and at
          (0, a), (a, 0); the hole boundary is the lattice's staircase (its particles lie at
          a <= r < a + h, off the circle).
uniform   the same lattice, boundary-conforming at the hole: a ring of m + 1 particles ON the
          circle, m = round(a pi / (2 h)) (arc spacing a pi / (2m) ~ h, equal angles, the end
          points (a, 0) and (0, a) on the symmetry lines), and the lattice points with
          r < a + h/2 (closer than half a spacing to the ring, or inside the hole) removed.
          The outer edges and the symmetry lines as for `lattice`. Spacing column h.
refined   a mapped O-grid, boundary-conforming, particles concentrated at the hole:
            P(k, j) = (1 - f_k) C_in(t_j) + f_k C_out(t_j),   t_j = j / M, j = 0..M,
          C_in(t) = a (cos(t pi/2), sin(t pi/2)) the hole arc (equal angles),
          C_out(t) the outer edges (L, 0) -> (L, L) -> (0, L) by arc length (s = 2 L t),
          f_k = (q^k - 1) / (q^K - 1), k = 0..K: ring spacing growing geometrically by q.
          K and q are chosen so that the first ring spacing equals the hole's arc spacing
          a pi / (2M) and the last one the outer edge spacing 2L / M (square cells at both
          ends): q^(K-1) = (2L/M) / (a pi/(2M)), (L - a)(q - 1)/(q^K - 1) = a pi/(2M), K
          rounded and q re-solved. Neighbour spacing ratio = q (<= 1.2 for M >= 12).
          Ring 0 lies on the hole, j = 0 on y = 0, j = M on x = 0, ring K on the outer edges.
          Each particle's spacing is the square root of its cell area |dP/dk x dP/dj|
          (central differences in the indices, one-sided at the ends), so sum of spacing^2
          over the interior approximates the plate area.

CSV columns: x, y, kind, body, spacing (geometry/particle_csv.hpp).

Usage: make_particles.py uniform|lattice|refined N OUT.csv [--radius a] [--half-width L]
       N = a / h (uniform, lattice) or M, the angular divisions of the hole quarter (refined).
The script prints the particle count, the spacing range, the neighbour spacing ratio, the
smallest pair distance and the fewest bonds of a particle at re = 3 spacing (pair radii).
"""
import argparse
import math
import sys

import numpy as np


def lattice(a, L, n_hole):
    """(x, y, spacing) of the lattice h = a / n_hole minus the hole (a staircase)."""
    h = a / n_hole
    n = round(L / h)
    if abs(n * h - L) > 1e-12 * L:
        raise ValueError(f"L = {L} is not a multiple of h = a / {n_hole}")
    i, j = np.meshgrid(np.arange(n + 1), np.arange(n + 1), indexing="ij")
    x, y = (i * h).ravel(), (j * h).ravel()
    keep = x * x + y * y >= a * a * (1 - 1e-12)
    x, y = x[keep], y[keep]
    return x, y, np.full(x.shape, h)


# Lattice points closer than RING_GAP h to the circle (radially) are removed in `uniform`.
RING_GAP = 0.5


def hole_ring(a, h):
    """(x, y) of the m + 1 particles on the quarter circle r = a, m = round(a pi / (2 h)),
    equal angles, the end points exactly on y = 0 and x = 0."""
    m = max(1, round(a * math.pi / (2 * h)))
    t = np.arange(m + 1) * (math.pi / 2) / m
    x, y = a * np.cos(t), a * np.sin(t)
    x[-1], y[0] = 0.0, 0.0
    return x, y


def uniform(a, L, n_hole):
    """(x, y, spacing) of the boundary-conforming uniform arrangement: the lattice h = a / n_hole
    without the points at r < a + RING_GAP h, plus the ring on the circle (hole_ring)."""
    h = a / n_hole
    x, y, _ = lattice(a, L, n_hole)
    keep = np.hypot(x, y) >= (a + RING_GAP * h) * (1 - 1e-12)
    xr, yr = hole_ring(a, h)
    x, y = np.concatenate([xr, x[keep]]), np.concatenate([yr, y[keep]])
    return x, y, np.full(x.shape, h)


def ring_ratio(a, L, M):
    """(K, q) of the refined arrangement (see the module docstring)."""
    inner, outer = a * math.pi / (2 * M), 2 * L / M
    q0 = None
    # q from (q r - 1)/(q - 1) = (L - a)/inner with r = q^(K-1) = outer/inner.
    r, s = outer / inner, (L - a) / inner
    q0 = (s - 1) / (s - r)
    K = max(2, round(math.log(r) / math.log(q0)) + 1)
    # Re-solve q for integer K: (L - a)(q - 1)/(q^K - 1) = inner, by bisection on q in (1, 2].
    lo, hi = 1 + 1e-12, 2.0
    for _ in range(200):
        mid = (lo + hi) / 2
        if (L - a) * (mid - 1) / (mid ** K - 1) > inner:
            lo = mid
        else:
            hi = mid
    return K, (lo + hi) / 2


def outer_curve(t, L):
    s = 2 * L * t
    return np.where(s <= L, L, 2 * L - s), np.where(s <= L, s, L)


def refined(a, L, M):
    """(x, y, spacing) of the O-grid with M angular divisions; also (K, q)."""
    if M % 2:
        raise ValueError("M must be even (a particle at the outer corner)")
    K, q = ring_ratio(a, L, M)
    t = np.arange(M + 1) / M
    f = (q ** np.arange(K + 1) - 1) / (q ** K - 1)
    xin, yin = a * np.cos(t * math.pi / 2), a * np.sin(t * math.pi / 2)
    xin[-1], yin[0] = 0.0, 0.0  # exactly on the symmetry lines
    xout, yout = outer_curve(t, L)
    X = (1 - f)[:, None] * xin[None, :] + f[:, None] * xout[None, :]
    Y = (1 - f)[:, None] * yin[None, :] + f[:, None] * yout[None, :]
    # Cell area from the index derivatives (np.gradient: central inside, one-sided at the ends).
    xk, xj = np.gradient(X)
    yk, yj = np.gradient(Y)
    area = np.abs(xk * yj - xj * yk)
    return X.ravel(), Y.ravel(), np.sqrt(area).ravel(), K, q


def mirror(x, y, spacing):
    """The full plate [-L, L]^2 from a quarter arrangement: its images in x = 0 and y = 0
    (particles on the axes kept once)."""
    xs, ys, ss = [x], [y], [spacing]
    for sx, sy in ((-1, 1), (1, -1), (-1, -1)):
        keep = ((x > 0) if sx < 0 else np.ones_like(x, bool)) & ((y > 0) if sy < 0 else np.ones_like(y, bool))
        xs.append(sx * x[keep]); ys.append(sy * y[keep]); ss.append(spacing[keep])
    return np.concatenate(xs), np.concatenate(ys), np.concatenate(ss)


def neighbour_ratio(x, y, spacing, radius_factor=1.5):
    """Largest spacing_j / spacing_i over pairs closer than radius_factor * max(spacing)."""
    p = np.column_stack([x, y])
    worst = 1.0
    for i in range(len(x)):
        d = np.linalg.norm(p - p[i], axis=1)
        near = (d > 0) & (d < radius_factor * spacing[i])
        if near.any():
            worst = max(worst, float(np.max(spacing[near] / spacing[i])))
    return worst


def pair_checks(x, y, spacing, re=3.0):
    """(smallest pair distance / spacing_i, fewest bonds of a particle) with the pair radius
    re_ij = re (spacing_i + spacing_j) / 2 (docs/non-uniform-spacing.md)."""
    p = np.column_stack([x, y])
    closest, fewest = math.inf, len(x)
    for i in range(len(x)):
        d = np.linalg.norm(p - p[i], axis=1)
        d[i] = math.inf
        closest = min(closest, float(d.min() / spacing[i]))
        fewest = min(fewest, int(np.count_nonzero(d < re * (spacing + spacing[i]) / 2)))
    return closest, fewest


def write_csv(path, x, y, spacing, comment):
    with open(path, "w") as f:
        for line in comment.splitlines():
            f.write(f"# {line}\n")
        f.write("x,y,kind,body,spacing\n")
        for xi, yi, si in zip(x, y, spacing):
            f.write(f"{xi!r},{yi!r},solid,0,{si!r}\n")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("arrangement", choices=["uniform", "lattice", "refined"])
    p.add_argument("n", type=int, help="a / h (uniform, lattice) or M, angular divisions (refined)")
    p.add_argument("out")
    p.add_argument("--radius", type=float, default=1.0)
    p.add_argument("--half-width", type=float, default=5.0)
    args = p.parse_args()
    a, L = args.radius, args.half_width
    if args.arrangement == "uniform":
        x, y, s = uniform(a, L, args.n)
        what = (f"uniform h = a/{args.n}, conforming: {len(hole_ring(a, a / args.n)[0])} particles on the "
                f"hole, lattice points at r < a + {RING_GAP} h removed")
    elif args.arrangement == "lattice":
        x, y, s = lattice(a, L, args.n)
        what = f"uniform lattice h = a/{args.n}, staircase hole"
    else:
        x, y, s, K, q = refined(a, L, args.n)
        what = f"refined O-grid M = {args.n}, K = {K} rings, ratio q = {q:.4f}"
    comment = (f"Quarter plate with a hole, a = {a}, L = {L}: {what}, {len(x)} particles.\n"
               f"Generated by validation/plate_hole/make_particles.py {args.arrangement} {args.n}")
    write_csv(args.out, x, y, s, comment)
    closest, fewest = pair_checks(x, y, s)
    print(f"{args.out}: {what}, {len(x)} particles, spacing {s.min():.4g} .. {s.max():.4g}, "
          f"neighbour spacing ratio <= {neighbour_ratio(x, y, s):.3f}, smallest pair distance "
          f"{closest:.3f} spacing, fewest bonds (re = 3) {fewest}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
