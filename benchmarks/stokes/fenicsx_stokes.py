#!/usr/bin/python3
"""FEniCSx (DOLFINx) peer of TopoFEM's Stokes benchmark: deal.II step-56 manufactured solution.

2D on [-1,1]^2: u = (sin pi x, -pi y cos pi x),                        p = sin pi x cos pi y
3D on [0,1]^3:  u = (2 sin pi x, -pi y cos pi x, -pi z cos pi x),      p = sin pi x cos pi y sin pi z
viscosity eta = 1, f = -eta Laplace(u) + grad p, u = u_exact on the whole boundary, mean(p) = 0.

Taylor-Hood Q2/Q1 on an n x n (x n) quadrilateral/hexahedral mesh, n = 2^level.
Written against Debian 12's python3-dolfinx 0.5.2 (PETSc 3.18, hypre 2.26); run it with /usr/bin/python3.

Solvers (--solver):
  schur   (default) FGMRES, right preconditioned, with the block upper-triangular preconditioner
          [[A, B^T], [0, -M_p/eta]]^-1 via PCFIELDSPLIT (Schur, upper factorisation): one hypre
          BoomerAMG V-cycle on the velocity block, 5 Jacobi-preconditioned Chebyshev sweeps
          on the pressure mass matrix for the Schur complement. FGMRES(100), stopping when the
          true (unpreconditioned) residual is below rtol * ||b|| (default rtol 1e-12).
  minres  MINRES with the block-diagonal preconditioner diag(A, M_p/eta) (PCFIELDSPLIT additive),
          same AMG, Jacobi on M_p; rtol applies to the preconditioned residual norm.
  direct  MUMPS LU of the monolithic matrix (for checking the algebraic error on small levels).
Any PETSc option may be appended after the script's own options (e.g. -ksp_monitor, or
-fieldsplit_u_pc_type gamg) and overrides the defaults set here.

Velocity form (--form): 'sym' (default, as TopoFEM) a(u,v) = 2 eta (eps(u), eps(v));
'grad' a(u,v) = eta (grad u, grad v) (equivalent for this all-Dirichlet, divergence-free problem).
With --pc-form grad the AMG of the velocity block is built on the vector Laplacian even when
the operator uses the symmetric gradient (spectrally equivalent by Korn's inequality).

Assembled forms use quadrature degree --assembly-qdeg (default 4: 3 Gauss points per direction).
Errors are integrals of UFL expressions of x with quadrature degree --qdeg (default 8: 5 points
per direction); the pressure error is taken after subtracting the mean of p_h - p.
"""
import argparse
import csv
import os
import sys
import time

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("--dim", type=int, choices=(2, 3), default=2)
parser.add_argument("--levels", type=str, default=None,
                    help="comma list or range a-b of levels, n = 2^level (default 2D 2-9, 3D 1-5)")
parser.add_argument("--form", choices=("sym", "grad"), default="sym")
parser.add_argument("--pc-form", choices=("same", "grad"), default="same",
                    help="velocity form the AMG is built on (default: the operator's own)")
parser.add_argument("--solver", choices=("schur", "minres", "direct"), default="schur")
parser.add_argument("--velocity-pc", choices=("hypre", "gamg"), default="hypre")
parser.add_argument("--rtol", type=float, default=1e-12,
                    help="relative residual reduction (unpreconditioned for FGMRES); 1e-12 keeps the "
                         "algebraic error at ~1e-6 of the discretisation error")
parser.add_argument("--assembly-qdeg", type=int, default=4,
                    help="quadrature degree of all assembled forms; 4 = 3 Gauss points per direction, "
                         "TopoFEM's QGauss(degree+1) (exact for the bilinear forms on these affine meshes); "
                         "0 = UFL's estimate (7 for the velocity block on hexahedra, i.e. 4^3 points)")
parser.add_argument("--qdeg", type=int, default=8, help="quadrature degree of the error integrals (>= 5)")
parser.add_argument("--csv", type=str, default=None,
                    help="CSV file (default results/fenicsx_<dim>d.csv next to this script; '' = none)")
parser.add_argument("--no-warmup", action="store_true",
                    help="skip the untimed n=2 run that fills the JIT cache before the timed levels")
parser.add_argument("--max-time", type=float, default=None,
                    help="do not start a new level once this many seconds have elapsed")
args, petsc_argv = parser.parse_known_args()

import petsc4py  # noqa: E402

petsc4py.init([sys.argv[0]] + petsc_argv)
from petsc4py import PETSc  # noqa: E402
from mpi4py import MPI  # noqa: E402
import numpy as np  # noqa: E402
import ufl  # noqa: E402
import dolfinx  # noqa: E402
import dolfinx.fem.petsc  # noqa: E402
from dolfinx import fem, la, mesh  # noqa: E402
import logging  # noqa: E402
import warnings  # noqa: E402

# The JIT's build step (setuptools) logs INFO lines on the root logger and resets its level.
logging.getLogger().addFilter(lambda record: record.levelno >= logging.WARNING)
warnings.filterwarnings("ignore", message="Number of integration points per cell")  # the error forms

comm = MPI.COMM_WORLD
rank = comm.rank
dim = args.dim
eta = 1.0


def log(*a):
    if rank == 0:
        print(*a, flush=True)


def wall():
    comm.Barrier()
    return time.perf_counter()


def exact(x):
    """UFL exact velocity and pressure as expressions of the spatial coordinate x."""
    pi = ufl.pi
    if dim == 2:
        u = ufl.as_vector((ufl.sin(pi * x[0]), -pi * x[1] * ufl.cos(pi * x[0])))
        p = ufl.sin(pi * x[0]) * ufl.cos(pi * x[1])
    else:
        u = ufl.as_vector((2 * ufl.sin(pi * x[0]), -pi * x[1] * ufl.cos(pi * x[0]),
                           -pi * x[2] * ufl.cos(pi * x[0])))
        p = ufl.sin(pi * x[0]) * ufl.cos(pi * x[1]) * ufl.sin(pi * x[2])
    return u, p


def exact_velocity_numpy(x):
    s, c = np.sin(np.pi * x[0]), np.cos(np.pi * x[0])
    if dim == 2:
        return np.vstack((s, -np.pi * x[1] * c))
    return np.vstack((2 * s, -np.pi * x[1] * c, -np.pi * x[2] * c))


def eps(w):
    return ufl.sym(ufl.grad(w))


def velocity_form(kind, u, v, dxa):
    if kind == "sym":
        return 2 * eta * ufl.inner(eps(u), eps(v)) * dxa
    return eta * ufl.inner(ufl.grad(u), ufl.grad(v)) * dxa


def rigid_body_modes(V):
    """Near-nullspace of the elasticity-like velocity block, for GAMG."""
    imap, bs = V.dofmap.index_map, V.dofmap.index_map_bs
    nloc = imap.size_local
    x = V.tabulate_dof_coordinates()[:nloc]
    nmodes = 3 if dim == 2 else 6
    basis = [la.create_petsc_vector(imap, bs) for _ in range(nmodes)]
    arrs = [b.array.reshape(-1, bs) for b in basis]  # views into the local parts
    for a in arrs:
        a[:] = 0.0
    for k in range(dim):
        arrs[k][:, k] = 1.0
    if dim == 2:
        arrs[2][:, 0], arrs[2][:, 1] = -x[:, 1], x[:, 0]
    else:
        arrs[3][:, 0], arrs[3][:, 1] = -x[:, 1], x[:, 0]
        arrs[4][:, 0], arrs[4][:, 2] = x[:, 2], -x[:, 0]
        arrs[5][:, 2], arrs[5][:, 1] = x[:, 1], -x[:, 2]
    la.orthonormalize(basis)
    return PETSc.NullSpace().create(vectors=basis, comm=comm)


def set_default_options():
    """Default PETSc options; anything given on the command line wins."""
    opts = PETSc.Options()
    d = {}
    if args.solver in ("schur", "minres"):
        d["ksp_type"] = "fgmres" if args.solver == "schur" else "minres"
        d["ksp_rtol"] = args.rtol
        d["ksp_atol"] = 1e-50
        d["ksp_max_it"] = 1000
        d["pc_type"] = "fieldsplit"
        if args.solver == "schur":
            d["ksp_gmres_restart"] = 100  # as TopoFEM's SolverFGMRES
            d["pc_fieldsplit_type"] = "schur"
            d["pc_fieldsplit_schur_fact_type"] = "upper"
            d["pc_fieldsplit_schur_precondition"] = "a11"  # the (1,1) block of P: -M_p/eta
            # Take B, B^T (and A) from the operator, not from P (whose off-diagonal blocks are
            # empty): without these the 'upper' factorisation silently degrades to block diagonal.
            d["pc_fieldsplit_off_diag_use_amat"] = True
            d["pc_fieldsplit_diag_use_amat"] = True
            # Chebyshev(Jacobi) on M_p: a cheap, accurate inverse of the Q1 mass matrix.
            d["fieldsplit_p_ksp_type"] = "preonly"
            d["fieldsplit_p_pc_type"] = "ksp"
            d["fieldsplit_p_ksp_ksp_type"] = "chebyshev"
            d["fieldsplit_p_ksp_ksp_max_it"] = 5
            d["fieldsplit_p_ksp_ksp_chebyshev_eigenvalues"] = "0.25,2.25" if dim == 2 else "0.125,3.375"
            d["fieldsplit_p_ksp_ksp_norm_type"] = "none"
            d["fieldsplit_p_ksp_pc_type"] = "jacobi"
        else:
            d["pc_fieldsplit_type"] = "additive"
            d["fieldsplit_p_ksp_type"] = "preonly"
            d["fieldsplit_p_pc_type"] = "jacobi"
        d["fieldsplit_u_ksp_type"] = "preonly"
        if args.velocity_pc == "hypre":
            d["fieldsplit_u_pc_type"] = "hypre"
            d["fieldsplit_u_pc_hypre_type"] = "boomeramg"
            if dim == 3:
                d["fieldsplit_u_pc_hypre_boomeramg_strong_threshold"] = 0.5
                d["fieldsplit_u_pc_hypre_boomeramg_coarsen_type"] = "HMIS"
                d["fieldsplit_u_pc_hypre_boomeramg_interp_type"] = "ext+i"
                d["fieldsplit_u_pc_hypre_boomeramg_P_max"] = 4
                d["fieldsplit_u_pc_hypre_boomeramg_agg_nl"] = 1
        else:
            d["fieldsplit_u_pc_type"] = "gamg"
            d["fieldsplit_u_pc_gamg_threshold"] = 0.01 if dim == 2 else 0.02
            d["fieldsplit_u_mg_levels_ksp_type"] = "chebyshev"
            d["fieldsplit_u_mg_levels_pc_type"] = "jacobi"
            d["fieldsplit_u_mg_levels_ksp_max_it"] = 2
    else:
        d["ksp_type"] = "preonly"
        d["pc_type"] = "lu"
        d["pc_factor_mat_solver_type"] = "mumps"
        d["mat_mumps_icntl_24"] = 1  # null pivot detection: the constant pressure
        d["mat_mumps_icntl_25"] = 0
    for k, v in d.items():
        if not opts.hasName(k):
            opts.setValue(k, v)


def run_level(n):
    c0 = time.process_time()
    t0 = wall()
    # ---- mesh + setup (spaces, forms incl. JIT, boundary data, null space) -------------------
    if dim == 2:
        msh = mesh.create_rectangle(comm, [np.array([-1.0, -1.0]), np.array([1.0, 1.0])], [n, n],
                                    cell_type=mesh.CellType.quadrilateral)
    else:
        msh = mesh.create_box(comm, [np.array([0.0, 0.0, 0.0]), np.array([1.0, 1.0, 1.0])], [n, n, n],
                              cell_type=mesh.CellType.hexahedron)
    cell = msh.ufl_cell()
    V = fem.FunctionSpace(msh, ufl.VectorElement("Lagrange", cell, 2))
    Q = fem.FunctionSpace(msh, ufl.FiniteElement("Lagrange", cell, 1))
    u, v = ufl.TrialFunction(V), ufl.TestFunction(V)
    p, q = ufl.TrialFunction(Q), ufl.TestFunction(Q)
    x = ufl.SpatialCoordinate(msh)
    u_ex, p_ex = exact(x)
    f = -eta * ufl.div(ufl.grad(u_ex)) + ufl.grad(p_ex)
    dxa = ufl.dx(metadata={"quadrature_degree": args.assembly_qdeg}) if args.assembly_qdeg > 0 else ufl.dx

    a00 = velocity_form(args.form, u, v, dxa)
    a01 = -ufl.inner(p, ufl.div(v)) * dxa
    a10 = -ufl.inner(ufl.div(u), q) * dxa
    zero_q = fem.Constant(msh, PETSc.ScalarType(0.0))
    a = fem.form([[a00, a01], [a10, None]])
    L = fem.form([ufl.inner(f, v) * dxa, ufl.inner(zero_q, q) * dxa])
    if args.solver != "direct":
        sign = -1.0 if args.solver == "schur" else 1.0  # Schur complement -B A^-1 B^T ~ -M_p/eta
        a_mp = fem.form(sign / eta * ufl.inner(p, q) * dxa)
        a_pc00 = None if args.pc_form == "same" else fem.form(velocity_form("grad", u, v, dxa))

    tdim = msh.topology.dim
    msh.topology.create_connectivity(tdim - 1, tdim)
    bfacets = mesh.exterior_facet_indices(msh.topology)
    bdofs = fem.locate_dofs_topological(V, tdim - 1, bfacets)
    u_bc = fem.Function(V)
    u_bc.interpolate(exact_velocity_numpy)
    bcs = [fem.dirichletbc(u_bc, bdofs)]
    t1 = wall()

    # ---- assembly ----------------------------------------------------------------------------
    if args.solver != "direct":
        A = fem.petsc.assemble_matrix_nest(a, bcs=bcs)
        A.assemble()
        Mp = fem.petsc.assemble_matrix(a_mp)
        Mp.assemble()
        if a_pc00 is None:
            P00 = A.getNestSubMatrix(0, 0)
        else:
            P00 = fem.petsc.assemble_matrix(a_pc00, bcs=bcs)
            P00.assemble()
        if args.velocity_pc == "gamg":
            P00.setNearNullSpace(rigid_body_modes(V))
        P = PETSc.Mat().createNest([[P00, None], [None, Mp]], comm=comm)
        P.assemble()
        b = fem.petsc.assemble_vector_nest(L)
        fem.petsc.apply_lifting_nest(b, a, bcs=bcs)
        for b_sub in b.getNestSubVecs():
            b_sub.ghostUpdate(addv=PETSc.InsertMode.ADD, mode=PETSc.ScatterMode.REVERSE)
        fem.petsc.set_bc_nest(b, fem.bcs_by_block(fem.extract_function_spaces(L), bcs))
    else:
        A = fem.petsc.assemble_matrix_block(a, bcs=bcs)
        A.assemble()
        P = A
        b = fem.petsc.assemble_vector_block(L, a, bcs=bcs)
    t2 = wall()

    # ---- solve ---------------------------------------------------------------------------------
    # Constant-pressure null space (needed by the Krylov methods and by MUMPS's null pivot).
    if args.solver != "direct":
        nv = fem.petsc.create_vector_nest(L)
        nvs = nv.getNestSubVecs()
        nvs[0].set(0.0)
        nvs[1].set(1.0)
    else:
        nv = A.createVecRight()
        nv.set(0.0)
        nu_loc = V.dofmap.index_map.size_local * V.dofmap.index_map_bs
        nv.array[nu_loc:] = 1.0
    nv.normalize()
    nsp = PETSc.NullSpace().create(vectors=[nv], comm=comm)
    A.setNullSpace(nsp)
    nsp.remove(b)  # make b consistent (it is already, up to rounding)

    ksp = PETSc.KSP().create(comm)
    ksp.setOperators(A, P)
    pc = ksp.getPC()
    if args.solver != "direct":
        ksp.setType("fgmres")
        pc.setType("fieldsplit")
        isets = P.getNestISs()
        pc.setFieldSplitIS(("u", isets[0][0]), ("p", isets[0][1]))
    ksp.setFromOptions()
    u_h, p_h = fem.Function(V), fem.Function(Q)
    if args.solver != "direct":
        xsol = PETSc.Vec().createNest([u_h.vector, p_h.vector])
    else:
        xsol = A.createVecRight()
    ts0 = wall()
    # PC setup (AMG hierarchy, factorisation) timed on its own; not ksp.setUp(): that would make
    # the outer KSP's work vectors with MatCreateVecs, which gives unusable VecNests here.
    pc.setUp()
    if args.solver != "direct":
        for sub in pc.getFieldSplitSubKSP():  # fieldsplit sets its blocks up lazily otherwise
            sub.setUp()
    ts1 = wall()
    ksp.solve(b, xsol)
    t3 = wall()
    its = ksp.getIterationNumber()
    reason = ksp.getConvergedReason()
    if reason < 0:
        log(f"  WARNING: KSP diverged, reason {reason}")
    # true relative residual ||b - A x|| / ||b||
    r = b.duplicate()
    A.mult(xsol, r)
    r.axpy(-1.0, b)
    rel_res = r.norm() / b.norm()
    if args.solver == "direct":
        nu_loc = V.dofmap.index_map.size_local * V.dofmap.index_map_bs
        u_h.x.array[:nu_loc] = xsol.array_r[:nu_loc]
        p_h.x.array[:Q.dofmap.index_map.size_local] = xsol.array_r[nu_loc:]
    u_h.x.scatter_forward()
    p_h.x.scatter_forward()

    # ---- errors -------------------------------------------------------------------------------
    dxq = ufl.dx(metadata={"quadrature_degree": args.qdeg})

    def integral(expr):
        return comm.allreduce(fem.assemble_scalar(fem.form(expr * dxq)), op=MPI.SUM)

    vol = integral(fem.Constant(msh, PETSc.ScalarType(1.0)))
    # a Constant, not a float: a float literal would change the form's signature (and JIT-compile
    # a new kernel) on every level
    pmean = fem.Constant(msh, PETSc.ScalarType(integral(p_h - p_ex) / vol))
    eu = np.sqrt(integral(ufl.inner(u_h - u_ex, u_h - u_ex)))
    egu = np.sqrt(integral(ufl.inner(ufl.grad(u_h - u_ex), ufl.grad(u_h - u_ex))))
    ep = np.sqrt(integral((p_h - p_ex - pmean) ** 2))
    ediv = np.sqrt(integral(ufl.div(u_h) ** 2))
    t4 = wall()
    cpu = comm.allreduce(time.process_time() - c0, op=MPI.MAX)

    ncells = msh.topology.index_map(tdim).size_global
    ndofs_u = V.dofmap.index_map.size_global * V.dofmap.index_map_bs
    ndofs_p = Q.dofmap.index_map.size_global
    for obj in (ksp, A, P, b, xsol, r, nv):
        obj.destroy()
    return dict(n=n, cells=ncells, dofs=ndofs_u + ndofs_p, dofs_u=ndofs_u, dofs_p=ndofs_p,
                u_L2=eu, u_H1semi=egu, p_L2=ep, divu_L2=ediv, iterations=its, rel_residual=rel_res,
                t_setup=t1 - t0, t_assembly=t2 - t1, t_pcsetup=ts1 - ts0, t_solve=t3 - ts0,
                t_errors=t4 - t3, t_total=t3 - t0, t_wall_level=t4 - t0, cpu_level=cpu)


def main():
    if args.levels is None:
        levels = list(range(2, 10)) if dim == 2 else list(range(1, 6))
    elif "-" in args.levels:
        lo, hi = args.levels.split("-")
        levels = list(range(int(lo), int(hi) + 1))
    else:
        levels = [int(s) for s in args.levels.split(",")]
    set_default_options()
    csv_path = args.csv
    if csv_path is None:
        suffix = "" if comm.size == 1 else f"_np{comm.size}"
        csv_path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "results", f"fenicsx_{dim}d{suffix}.csv")
    log(f"# dolfinx {dolfinx.__version__}, PETSc {'.'.join(map(str, PETSc.Sys.getVersion()))}, "
        f"{comm.size} MPI process(es), dim {dim}, form {args.form}, pc-form {args.pc_form}, "
        f"solver {args.solver}, velocity pc {args.velocity_pc}, rtol {args.rtol:g}, error qdeg {args.qdeg}")
    if not args.no_warmup:
        run_level(2)  # fills the FFCx/cffi JIT cache so that no timed level pays for compilation
    cols = ["n", "cells", "dofs", "dofs_u", "dofs_p", "u_L2", "u_H1semi", "p_L2", "divu_L2",
            "iterations", "rel_residual", "t_setup", "t_assembly", "t_pcsetup", "t_solve", "t_errors",
            "t_total", "t_wall_level", "cpu_level"]
    rows = []
    log(f"{'n':>4} {'cells':>8} {'DoFs':>9} {'|e_u|L2':>10} {'rate':>5} {'|e_u|H1':>10} {'rate':>5} "
        f"{'|e_p|L2':>10} {'rate':>5} {'its':>4} {'setup':>7} {'assem':>7} {'solve':>7} {'total':>7}")
    t_start = time.perf_counter()
    for lev in levels:
        if args.max_time is not None and time.perf_counter() - t_start > args.max_time:
            log(f"# stopping before level {lev}: --max-time {args.max_time} s reached")
            break
        row = run_level(2 ** lev)
        row.update(nprocs=comm.size, form=args.form, solver=args.solver, velocity_pc=args.velocity_pc,
                   rtol=args.rtol)
        rate = {}
        for k in ("u_L2", "u_H1semi", "p_L2"):
            rate[k] = np.log2(rows[-1][k] / row[k]) if rows else float("nan")
        rows.append(row)
        log(f"{row['n']:>4} {row['cells']:>8} {row['dofs']:>9} {row['u_L2']:10.3e} {rate['u_L2']:5.2f} "
            f"{row['u_H1semi']:10.3e} {rate['u_H1semi']:5.2f} {row['p_L2']:10.3e} {rate['p_L2']:5.2f} "
            f"{row['iterations']:>4} {row['t_setup']:7.2f} {row['t_assembly']:7.2f} {row['t_solve']:7.2f} "
            f"{row['t_total']:7.2f}")
        if rank == 0 and csv_path:
            os.makedirs(os.path.dirname(os.path.abspath(csv_path)), exist_ok=True)
            allcols = cols + ["nprocs", "form", "solver", "velocity_pc", "rtol"]
            with open(csv_path, "w", newline="") as fh:  # rewritten after every level
                w = csv.DictWriter(fh, fieldnames=allcols)
                w.writeheader()
                for rr in rows:
                    w.writerow({k: (f"{rr[k]:.6e}" if isinstance(rr[k], float) else rr[k]) for k in allcols})
    log("# wall times in s (barriers around each phase); solve includes the PC setup (t_pcsetup in the CSV); "
        "total = setup + assembly + solve; error evaluation (t_errors) is not in total")


if __name__ == "__main__":
    main()
