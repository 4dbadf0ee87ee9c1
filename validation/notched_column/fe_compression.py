#!/usr/bin/python3
"""Plane-strain FE reference of the column compressed by 30 % (validation/notched_column).

A well-known FE code from Debian 12 (python3-dolfinx 0.5.2: `apt-get install python3-dolfinx`),
never a build dependency; run by hand, the table it writes is committed:

    /usr/bin/python3 validation/notched_column/fe_compression.py --out validation/notched_column/fe_compression.csv

The column 20 mm x 40 mm without its notches (compressed to 30 % the notches close, and neither
code has contact), the material of column.toml: E = 200 GPa, nu = 0.3, sigma_Y = 200 MPa,
H = 1 GPa, viscosity 1e7 Pa s. Base clamped, the top a rigid platen moved down 12 mm over
1 s in 100 steps. Updated Lagrangian, as ryushi's: P1 triangles on a crossed mesh (free of
volumetric locking), the stress per cell kept between steps, the step's strain increment on the
moved mesh, the viscoplastic return of the seed's (17) (d alpha = (q_trial - sigma_Y - H alpha) /
(3 mu + H/2 + eta/dt)), Newton with the return's consistent tangent (UFL differentiates it), the
stress turned by the Hughes-Winget rotation, then the mesh moved. The force is the sum of the
internal forces at the platen's nodes (N per m of thickness).
"""
import argparse

import numpy as np
import ufl
import dolfinx.fem.petsc
from dolfinx import fem, mesh
from dolfinx.fem.petsc import NonlinearProblem
from dolfinx.nls.petsc import NewtonSolver
from mpi4py import MPI
from petsc4py import PETSc

E, NU, SIGMA_Y, H, ETA = 200e9, 0.3, 200e6, 1e9, 1e7
WIDTH, HEIGHT, PLATEN, STEPS, END = 0.02, 0.04, 0.012, 100, 1.0
MU = E / (2 * (1 + NU))
LAMBDA = E * NU / ((1 + NU) * (1 - 2 * NU))


def run(cells: int):
    domain = mesh.create_rectangle(MPI.COMM_WORLD, [[0.0, 0.0], [WIDTH, HEIGHT]],
                                   [cells, 2 * cells], mesh.CellType.triangle,
                                   diagonal=mesh.DiagonalType.crossed)
    V = fem.VectorFunctionSpace(domain, ("CG", 1))
    S = fem.TensorFunctionSpace(domain, ("DG", 0), shape=(3, 3))
    Q = fem.FunctionSpace(domain, ("DG", 0))
    du, v = fem.Function(V), ufl.TestFunction(V)
    sigma_old, alpha_old = fem.Function(S), fem.Function(Q)
    dt = END / STEPS

    def strain3(w):
        g = ufl.grad(w)
        return ufl.as_matrix([[g[0, 0], 0.5 * (g[0, 1] + g[1, 0]), 0],
                              [0.5 * (g[0, 1] + g[1, 0]), g[1, 1], 0], [0, 0, 0]])

    de = strain3(du)
    trial = sigma_old + LAMBDA * ufl.tr(de) * ufl.Identity(3) + 2 * MU * de
    s = ufl.dev(trial)
    q = ufl.sqrt(1.5 * ufl.inner(s, s) + 1e-6)
    over = q - SIGMA_Y - H * alpha_old
    d_alpha = ufl.conditional(ufl.gt(over, 0), over / (3 * MU + H / 2 + ETA / dt), 0)
    sigma = trial - 3 * MU * d_alpha * s / q
    dx = ufl.dx(metadata={"quadrature_degree": 1})
    residual = ufl.inner(ufl.as_matrix([[sigma[0, 0], sigma[0, 1]], [sigma[1, 0], sigma[1, 1]]]),
                         ufl.sym(ufl.grad(v))) * dx

    fdim = domain.topology.dim - 1
    bottom = mesh.locate_entities_boundary(domain, fdim, lambda x: np.isclose(x[1], 0))
    top = mesh.locate_entities_boundary(domain, fdim, lambda x: np.isclose(x[1], HEIGHT))
    bottom_dofs = fem.locate_dofs_topological(V, fdim, bottom)
    top_dofs = fem.locate_dofs_topological(V, fdim, top)
    zero = fem.Function(V)
    push = fem.Function(V)
    push.interpolate(lambda x: np.vstack([np.zeros(x.shape[1]), -PLATEN / STEPS * np.ones(x.shape[1])]))
    bcs = [fem.dirichletbc(zero, bottom_dofs), fem.dirichletbc(push, top_dofs)]
    problem = NonlinearProblem(residual, du, bcs)
    newton = NewtonSolver(MPI.COMM_WORLD, problem)
    newton.rtol, newton.atol, newton.max_it = 1e-10, 1e-12, 50
    newton.convergence_criterion = "incremental"
    ksp = newton.krylov_solver
    ksp.setType(PETSc.KSP.Type.PREONLY)
    ksp.getPC().setType(PETSc.PC.Type.LU)

    sigma_expr = fem.Expression(sigma, S.element.interpolation_points())
    alpha_expr = fem.Expression(alpha_old + d_alpha, Q.element.interpolation_points())
    G = fem.TensorFunctionSpace(domain, ("DG", 0))
    grad_fun = fem.Function(G)
    grad_expr = fem.Expression(ufl.grad(du), G.element.interpolation_points())
    force_form = fem.form(residual)
    # P1 dofs onto geometry nodes (same cell-local order).
    node_of_dof = np.zeros(V.dofmap.index_map.size_local + V.dofmap.index_map.num_ghosts, dtype=np.int64)
    geometry = domain.geometry.dofmap
    for c in range(domain.topology.index_map(2).size_local):
        node_of_dof[V.dofmap.cell_dofs(c)] = geometry.links(c)
    top_y = np.array([d for d in top_dofs])  # block dofs of the platen nodes
    rows = [(0.0, 0.0)]
    for step in range(1, STEPS + 1):
        du.x.array[:] = 0
        its, converged = newton.solve(du)
        if not converged:
            raise SystemExit(f"fe_compression: step {step} did not converge")
        new_sigma = fem.Function(S)
        new_sigma.interpolate(sigma_expr)
        new_alpha = fem.Function(Q)
        new_alpha.interpolate(alpha_expr)
        # The force on the platen, from the converged stress on the configuration of the step.
        f = fem.petsc.assemble_vector(force_form)
        f.ghostUpdate(addv=PETSc.InsertMode.ADD, mode=PETSc.ScatterMode.REVERSE)
        force = -sum(f.getValues([2 * d + 1 for d in top_y]))
        # Hughes-Winget: the stress turns with the material; then the mesh moves.
        grad_fun.interpolate(grad_expr)
        g = grad_fun.x.array.reshape(-1, 2, 2)
        sig = new_sigma.x.array.reshape(-1, 3, 3)
        for k in range(len(g)):
            w = np.zeros((3, 3))
            w[:2, :2] = 0.5 * (g[k] - g[k].T)
            rot = np.linalg.solve(np.eye(3) - 0.5 * w, np.eye(3) + 0.5 * w)
            sig[k] = rot @ sig[k] @ rot.T
        sigma_old.x.array[:] = sig.reshape(-1)
        alpha_old.x.array[:] = new_alpha.x.array
        shift = du.x.array.reshape(-1, 2)
        domain.geometry.x[node_of_dof, :2] += shift
        rows.append((PLATEN * step / STEPS, force))
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cells", type=int, nargs="+", default=[20, 40],
                        help="cells across the width (twice that along the height), one run each")
    parser.add_argument("--out", default=None, help="CSV to write (default: print)")
    args = parser.parse_args()
    text = "cells,platen_m,force_n_per_m\n"
    for cells in args.cells:
        text += "".join(f"{cells},{d:.6g},{f:.8g}\n" for d, f in run(cells))
    if args.out:
        with open(args.out, "w") as fh:
            fh.write("# validation/notched_column/fe_compression.py: dolfinx 0.5.2 (Debian 12), P1 triangles on "
                     "crossed squares, plane strain, updated Lagrangian, the viscoplastic return of (17)\n")
            fh.write(text)
    else:
        print(text, end="")


if __name__ == "__main__":
    main()
