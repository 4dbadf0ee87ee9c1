#!/usr/bin/python3
"""3D elasticity reference for the square cantilever of `run`: triquadratic (27-node, Q2) hexahedral
finite elements, an independent code (numpy + scipy only, nothing of ryushi).

  fem_reference.py [--levels 2 4 6 8]   writes reference_fem_cantilever.csv beside itself

Beam: x in [0, L], y, z in [0, b]; u = 0 on the whole face x = 0 (fully clamped: no warping, no
Poisson contraction there); uniform shear traction t_y = P / b^2 on x = L; the other faces free.
Mesh: (5 m) x m x m elements for L = 5 b (m = elements across the section), consistent nodal loads,
3 x 3 x 3 Gauss points (exact for the uniform mesh). Reports v at the centroid of the tip face
(x = L, y = z = b/2) and v along the axis; the tip deflection is extrapolated in m (Richardson, order
from the three finest meshes).
"""
import argparse
import itertools
from pathlib import Path

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

E, NU, P, B, L = 3.0e7, 0.3, 1000.0, 1.0, 5.0


def shape_1d(s):
    return np.array([s * (s - 1) / 2, 1 - s * s, s * (s + 1) / 2]), np.array([s - 0.5, -2 * s, s + 0.5])


def element_stiffness(h):
    lam = NU * E / ((1 + NU) * (1 - 2 * NU))
    mu = E / (2 * (1 + NU))
    d = np.zeros((6, 6))
    d[:3, :3] = lam
    d[np.arange(3), np.arange(3)] += 2 * mu
    d[3:, 3:] = mu * np.eye(3)
    g, w = np.polynomial.legendre.leggauss(3)
    ke = np.zeros((81, 81))
    for (a, wa), (b_, wb), (c, wc) in itertools.product(zip(g, w), repeat=3):
        na, da = shape_1d(a)
        nb, db = shape_1d(b_)
        nc, dc = shape_1d(c)
        bm = np.zeros((6, 81))
        for k, (i, j, l) in enumerate(itertools.product(range(3), repeat=3)):
            gx = da[i] * nb[j] * nc[l] * 2 / h[0]
            gy = na[i] * db[j] * nc[l] * 2 / h[1]
            gz = na[i] * nb[j] * dc[l] * 2 / h[2]
            bm[:, 3 * k:3 * k + 3] = [[gx, 0, 0], [0, gy, 0], [0, 0, gz], [gy, gx, 0], [0, gz, gy], [gz, 0, gx]]
        ke += bm.T @ d @ bm * wa * wb * wc * h[0] * h[1] * h[2] / 8
    return ke


def solve(m):
    ne = np.array([5 * m, m, m])
    h = np.array([L, B, B]) / ne
    nn = 2 * ne + 1
    node = np.arange(np.prod(nn)).reshape(nn)
    ke = element_stiffness(h)
    local = np.array(list(itertools.product(range(3), repeat=3)))
    elems = np.array(list(itertools.product(*(range(k) for k in ne))))
    conn = node[2 * elems[:, None, 0] + local[None, :, 0], 2 * elems[:, None, 1] + local[None, :, 1],
                2 * elems[:, None, 2] + local[None, :, 2]]
    dofs = (3 * conn[:, :, None] + np.arange(3)).reshape(len(elems), 81)
    rows = np.repeat(dofs, 81, axis=1).ravel()
    cols = np.tile(dofs, (1, 81)).ravel()
    k = sp.csr_matrix((np.tile(ke.ravel(), len(elems)), (rows, cols)), shape=(3 * nn.prod(),) * 2)
    f = np.zeros(3 * nn.prod())
    w1 = np.zeros(nn[1])
    for e in range(ne[1]):
        w1[2 * e:2 * e + 3] += np.array([1, 4, 1]) / 6 * h[1]
    tip = node[-1]
    f[3 * tip + 1] = P / B ** 2 * np.outer(w1, w1)
    free = np.ones(3 * nn.prod(), bool)
    free[(3 * node[0].ravel()[:, None] + np.arange(3)).ravel()] = False
    u = np.zeros_like(f)
    u[free] = spla.spsolve(k[free][:, free].tocsc(), f[free])
    v = u[1::3].reshape(nn)
    xs = np.linspace(0, L, nn[0])
    return v[-1, m, m], xs, v[:, m, m], int(free.sum())


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--levels", type=int, nargs="+", default=[2, 4, 6, 8])
    args = parser.parse_args()
    out = Path(__file__).resolve().parent / "reference_fem_cantilever.csv"
    results = []
    for m in args.levels:
        tip, xs, axis, ndof = solve(m)
        results.append((m, ndof, tip))
        print(f"Q2 mesh {5 * m} x {m} x {m}: {ndof} dofs, v_tip(centroid) = {tip:.10e}")
    (m1, _, v1), (m2, _, v2), (m3, _, v3) = results[-3:]
    order = np.log(abs(v2 - v1) / abs(v3 - v2)) / np.log(m3 / m2) if len(results) >= 3 else 2.0
    extrap = v3 + (v3 - v2) / ((m3 / m2) ** order - 1)
    print(f"observed order {order:.3f}, extrapolated v_tip = {extrap:.10e}")
    with open(out, "w") as f:
        f.write("# 3D elasticity reference, square cantilever b = 1, L = 5, E = 3e7, nu = 0.3, P = 1000,\n"
                "# u = 0 on x = 0, uniform shear traction P/b^2 on x = L. Triquadratic (Q2, 27-node) FEM,\n"
                "# validation/solid_3d/fem_reference.py (independent of ryushi). Last row: Richardson\n"
                f"# extrapolation from the three finest meshes (observed order {order:.3f}).\n")
        f.write("elements_across,dofs,v_tip_centroid\n")
        for m, ndof, tip in results:
            f.write(f"{m},{ndof},{tip:.12e}\n")
        f.write(f"inf,inf,{extrap:.12e}\n")
    with open(out.with_name("reference_fem_axis.csv"), "w") as f:
        f.write(f"# v(x) on the axis y = z = b/2 of the finest Q2 mesh ({5 * m3} x {m3} x {m3}) of\n"
                "# validation/solid_3d/fem_reference.py (see reference_fem_cantilever.csv)\n")
        f.write("x,v_axis\n")
        np.savetxt(f, np.c_[xs, axis], fmt="%.12e", delimiter=",")


if __name__ == "__main__":
    main()
