#!/usr/bin/python3
"""The 3D benchmark cantilever of bench_solid, solved by an FE code with AMG-CG, for comparison.

A well-known FE code from Debian 12 (python3-dolfinx 0.5.2 over PETSc; never a build
dependency). The body of `bench_solid 3 N`: a beam 4d x d x d (spacing 1, so d elements across),
E = 2e5, nu = 0.3, clamped at x = 0, a traction (0, -1, 0) on the face x = 4d. P1 tetrahedra
(6 per cube of the box mesh), CG preconditioned by BoomerAMG (PETSc's hypre, nodal with the
three components as blocks) or GAMG with the rigid-body near-null space, relative residual
1e-8 as bench_solid. Prints one CSV line per run:

    /usr/bin/python3 bench/fe_cantilever_3d.py --depth 37 [--pc hypre|gamg] [--degree 1|2]

columns: depth,degree,nodes,dofs,pc,mesh_s,assembly_s,setup_s,solve_s,iterations,total_s,
tip_uy,peak_mib (tip_uy: the mean u_y over the tip face's nodes).
"""
import argparse
import resource
import time

import numpy as np
import ufl
from dolfinx import fem, mesh
import dolfinx.fem.petsc
from mpi4py import MPI
from petsc4py import PETSc

E, NU = 2e5, 0.3
MU = E / (2 * (1 + NU))
LAMBDA = E * NU / ((1 + NU) * (1 - 2 * NU))


def rigid_modes(V):
    """The six rigid-body modes as a PETSc near-null space (GAMG's aggregation needs them), and
    the Functions that own their vectors (kept alive by the caller)."""
    x = V.tabulate_dof_coordinates()
    n = x.shape[0]
    modes, owners = [], []
    for k in range(6):
        v = np.zeros((n, 3))
        if k < 3:
            v[:, k] = 1
        else:
            a, b = [(0, 1), (1, 2), (2, 0)][k - 3]
            v[:, a], v[:, b] = -x[:, b], x[:, a]
        vec = fem.Function(V)
        vec.x.array[:] = v.ravel()
        owners.append(vec)
        modes.append(vec.vector)
    dolfinx.la.orthonormalize(modes)
    return PETSc.NullSpace().create(vectors=modes), owners


def run(depth, pc, degree):
    t0 = time.perf_counter()
    L = 4 * depth
    domain = mesh.create_box(MPI.COMM_WORLD, [[0.0, 0.0, 0.0], [L, depth, depth]], [L, depth, depth],
                             mesh.CellType.tetrahedron)
    V = fem.VectorFunctionSpace(domain, ("CG", degree))
    fdim = domain.topology.dim - 1
    clamp = mesh.locate_entities_boundary(domain, fdim, lambda x: np.isclose(x[0], 0.0))
    tip = mesh.locate_entities_boundary(domain, fdim, lambda x: np.isclose(x[0], L))
    tags = mesh.meshtags(domain, fdim, tip, np.full(len(tip), 1, dtype=np.int32))
    bc = fem.dirichletbc(np.zeros(3, dtype=PETSc.ScalarType), fem.locate_dofs_topological(V, fdim, clamp), V)
    u, v = ufl.TrialFunction(V), ufl.TestFunction(V)
    eps = lambda w: ufl.sym(ufl.grad(w))
    a = fem.form(ufl.inner(2 * MU * eps(u) + LAMBDA * ufl.tr(eps(u)) * ufl.Identity(3), eps(v)) * ufl.dx)
    ds = ufl.Measure("ds", domain=domain, subdomain_data=tags)
    rhs = fem.form(ufl.dot(fem.Constant(domain, PETSc.ScalarType((0.0, -1.0, 0.0))), v) * ds(1))
    t1 = time.perf_counter()
    A = fem.petsc.assemble_matrix(a, bcs=[bc])
    A.assemble()
    b = fem.petsc.assemble_vector(rhs)
    fem.petsc.apply_lifting(b, [a], bcs=[[bc]])
    b.ghostUpdate(addv=PETSc.InsertMode.ADD, mode=PETSc.ScatterMode.REVERSE)
    fem.petsc.set_bc(b, [bc])
    A.setBlockSize(3)
    t2 = time.perf_counter()
    ksp = PETSc.KSP().create(domain.comm)
    ksp.setOperators(A)
    ksp.setType("cg")
    ksp.setTolerances(rtol=1e-8, max_it=2000)
    opts = PETSc.Options()
    if pc == "hypre":
        ksp.getPC().setType("hypre")
        opts["pc_hypre_type"] = "boomeramg"
        opts["pc_hypre_boomeramg_nodal_coarsen"] = 4
        opts["pc_hypre_boomeramg_vec_interp_variant"] = 2
        opts["pc_hypre_boomeramg_strong_threshold"] = 0.5
        opts["pc_hypre_boomeramg_coarsen_type"] = "HMIS"
        opts["pc_hypre_boomeramg_interp_type"] = "ext+i"
    else:
        null_space, owners = rigid_modes(V)
        A.setNearNullSpace(null_space)
        ksp.getPC().setType("gamg")
    ksp.setFromOptions()
    uh = fem.Function(V)
    ksp.setUp()
    t3 = time.perf_counter()
    ksp.solve(b, uh.vector)
    t4 = time.perf_counter()
    reason = ksp.getConvergedReason()
    if reason <= 0:
        raise SystemExit(f"fe_cantilever_3d: CG did not converge (reason {reason})")
    x = V.tabulate_dof_coordinates()
    on_tip = np.isclose(x[:, 0], L)
    tip_uy = float(uh.x.array.reshape(-1, 3)[on_tip, 1].mean())
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    nodes = x.shape[0]
    print(f"{depth},{degree},{nodes},{3 * nodes},{pc},{t1 - t0:.3f},{t2 - t1:.3f},{t3 - t2:.3f},{t4 - t3:.3f},"
          f"{ksp.getIterationNumber()},{t4 - t0:.3f},{tip_uy:.6e},{peak:.0f}", flush=True)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--depth", type=int, required=True)
    p.add_argument("--pc", choices=["hypre", "gamg"], default="hypre")
    p.add_argument("--degree", type=int, choices=[1, 2], default=1)
    args = p.parse_args()
    run(args.depth, args.pc, args.degree)


if __name__ == "__main__":
    main()
