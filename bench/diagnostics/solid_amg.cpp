// Diagnostic (not built by CMake): BoomerAMG on the static-solid system (cantilever as
// bench_solid.cpp), calling hypre directly; the measurements are in bench/solid_3d_amg.md.
//   solid_amg DIM DEPTH RE SURFACE(traction|springs) [eig] [full] [sweep] [springs] [row] [fullsolve] [alpha=X]
//   env ONLY="label1|label2" picks sweep configurations; SYMONLY=1 / SYMBLOCKS=1 with eig: symmetric part only.
// Build (from the repository root, into /tmp/solid_amg_obj):
//   mkdir -p /tmp/solid_amg_obj; for f in structure/solid_system structure/solid_elimination operators/local_fit
//     neighbors/bond_list neighbors/neighbor_search neighbors/spatial_order neighbors/cell_grid
//     kernels/lattice_constants linsolve/sparse_matrix; do g++ -std=c++20 -O2 -fopenmp -Isrc -I/usr/include/eigen3
//     -c src/ryushi/$f.cpp -o /tmp/solid_amg_obj/$(basename $f).o; done
//   g++ -std=c++20 -O2 -fopenmp -Isrc -I/usr/include/eigen3 -I/usr/include/hypre
//     -I/usr/lib/x86_64-linux-gnu/openmpi/include -I/usr/lib/x86_64-linux-gnu/openmpi/include/openmpi
//     bench/diagnostics/solid_amg.cpp /tmp/solid_amg_obj/*.o -o /tmp/solid_amg -lHYPRE -lmpi -lfmt
#include <fmt/format.h>

#include <Eigen/Dense>
#include <Eigen/SparseLU>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#define OMPI_SKIP_MPICXX 1
#include <HYPRE.h>
#include <HYPRE_parcsr_ls.h>
#include <mpi.h>

#include "ryushi/kernels/lattice_constants.hpp"
#include "ryushi/structure/elastic_constants.hpp"
#include "ryushi/structure/solid_elimination.hpp"
#include "ryushi/structure/solid_system.hpp"
#include "../cantilever_lattice.hpp"

using namespace ryushi;
using SpMat = structure::SparseMatrix;
using Vector = structure::DenseVector;

struct Hyp {
  HYPRE_IJMatrix ij = nullptr;
  HYPRE_ParCSRMatrix par = nullptr;
};
Hyp make_matrix(const SpMat& A) {
  Hyp h;
  const int n = (int)A.rows();
  HYPRE_IJMatrixCreate(MPI_COMM_SELF, 0, n - 1, 0, n - 1, &h.ij);
  HYPRE_IJMatrixSetObjectType(h.ij, HYPRE_PARCSR);
  std::vector<int> sizes(n), rows(n);
  for (int i = 0; i < n; ++i) sizes[i] = A.outerIndexPtr()[i + 1] - A.outerIndexPtr()[i], rows[i] = i;
  HYPRE_IJMatrixSetRowSizes(h.ij, sizes.data());
  HYPRE_IJMatrixInitialize(h.ij);
  HYPRE_IJMatrixSetValues(h.ij, n, sizes.data(), rows.data(), A.innerIndexPtr(), A.valuePtr());
  HYPRE_IJMatrixAssemble(h.ij);
  HYPRE_IJMatrixGetObject(h.ij, (void**)&h.par);
  return h;
}
struct HVec {
  HYPRE_IJVector ij = nullptr;
  HYPRE_ParVector par = nullptr;
};
HVec make_vector(const Vector& v) {
  HVec h;
  const int n = (int)v.size();
  HYPRE_IJVectorCreate(MPI_COMM_SELF, 0, n - 1, &h.ij);
  HYPRE_IJVectorSetObjectType(h.ij, HYPRE_PARCSR);
  HYPRE_IJVectorInitialize(h.ij);
  std::vector<int> idx(n);
  for (int i = 0; i < n; ++i) idx[i] = i;
  HYPRE_IJVectorSetValues(h.ij, n, idx.data(), v.data());
  HYPRE_IJVectorAssemble(h.ij);
  HYPRE_IJVectorGetObject(h.ij, (void**)&h.par);
  return h;
}
Vector get_vector(const HVec& h, int n) {
  Vector v(n);
  std::vector<int> idx(n);
  for (int i = 0; i < n; ++i) idx[i] = i;
  HYPRE_IJVectorGetValues(h.ij, n, idx.data(), v.data());
  return v;
}

struct AmgCfg {
  std::string krylov = "gmres";  // none | gmres | fgmres | bicgstab
  int kdim = 50;
  int num_functions = 3;
  int nodal = 0;
  int relax = 6;
  int sweeps = 1;
  double strong = 0.5;
  int coarsen = 10, interp = 6, pmax = 4;
  bool precond_sym = false;  // AMG built on (A + A^T)/2
  int max_iter = 1000;
  int agg = 0;
  int max_levels = 25;
  int smooth_type = -1;  // complex smoother on the finest smooth_levels levels
  int smooth_levels = 1, ilu_type = 0, ilu_level = 0, domain_type = 2, sweeps_c = 1;
  const SpMat* pre = nullptr;  // AMG built on this matrix instead of A
  std::string label;
};

HYPRE_Solver g_amg;
HYPRE_ParCSRMatrix g_pre;
HYPRE_Int pre_solve(HYPRE_Solver, HYPRE_ParCSRMatrix, HYPRE_ParVector b, HYPRE_ParVector x) {
  return HYPRE_BoomerAMGSolve(g_amg, g_pre, b, x);
}
HYPRE_Int pre_setup(HYPRE_Solver, HYPRE_ParCSRMatrix, HYPRE_ParVector, HYPRE_ParVector) { return 0; }

void run_amg(const SpMat& A, const Vector& b, const AmgCfg& c) {
  const int n = (int)A.rows();
  Hyp hA = make_matrix(A);
  SpMat S;
  Hyp hS;
  if (c.precond_sym) {
    SpMat At = A.transpose();
    S = 0.5 * (A + At);
    hS = make_matrix(S);
  }
  bool other = c.precond_sym || c.pre;
  if (c.pre) hS = make_matrix(*c.pre);
  HVec hb = make_vector(b), hx = make_vector(Vector::Zero(n));
  HYPRE_Solver amg;
  HYPRE_BoomerAMGCreate(&amg);
  HYPRE_BoomerAMGSetPrintLevel(amg, 0);
  HYPRE_BoomerAMGSetCoarsenType(amg, c.coarsen);
  HYPRE_BoomerAMGSetInterpType(amg, c.interp);
  HYPRE_BoomerAMGSetPMaxElmts(amg, c.pmax);
  HYPRE_BoomerAMGSetStrongThreshold(amg, c.strong);
  HYPRE_BoomerAMGSetRelaxType(amg, c.relax);
  HYPRE_BoomerAMGSetNumSweeps(amg, c.sweeps);
  HYPRE_BoomerAMGSetAggNumLevels(amg, c.agg);
  HYPRE_BoomerAMGSetMaxLevels(amg, c.max_levels);
  if (c.smooth_type >= 0) {
    HYPRE_BoomerAMGSetSmoothType(amg, c.smooth_type);
    HYPRE_BoomerAMGSetSmoothNumLevels(amg, c.smooth_levels);
    HYPRE_BoomerAMGSetSmoothNumSweeps(amg, c.sweeps_c);
    if (c.smooth_type == 5) { HYPRE_BoomerAMGSetILUType(amg, c.ilu_type); HYPRE_BoomerAMGSetILULevel(amg, c.ilu_level); }
    if (c.smooth_type == 6) { HYPRE_BoomerAMGSetDomainType(amg, c.domain_type); HYPRE_BoomerAMGSetSchwarzUseNonSymm(amg, 1); }
  }
  if (c.num_functions > 1) {
    HYPRE_BoomerAMGSetNumFunctions(amg, c.num_functions);
    if (c.nodal) HYPRE_BoomerAMGSetNodal(amg, c.nodal);
  }
  if (c.krylov == "spectrum") {
    // error propagator E = I - B A of one V-cycle B (dense), its eigenvalues
    HYPRE_BoomerAMGSetMaxIter(amg, 1);
    HYPRE_BoomerAMGSetTol(amg, 0.0);
    HYPRE_BoomerAMGSetup(amg, hA.par, hb.par, hx.par);
    Eigen::MatrixXd E(n, n);
    for (int j = 0; j < n; ++j) {
      Vector ej = Vector::Zero(n);
      ej[j] = 1;
      Vector aj = A * ej;
      HVec hr = make_vector(aj), hz = make_vector(Vector::Zero(n));
      HYPRE_BoomerAMGSolve(amg, hA.par, hr.par, hz.par);
      E.col(j) = ej - get_vector(hz, n);
      HYPRE_IJVectorDestroy(hr.ij);
      HYPRE_IJVectorDestroy(hz.ij);
    }
    HYPRE_ClearAllErrors();
    Eigen::EigenSolver<Eigen::MatrixXd> es(E, false);
    std::vector<double> mags;
    for (int i = 0; i < n; ++i) mags.push_back(std::abs(es.eigenvalues()[i]));
    std::sort(mags.rbegin(), mags.rend());
    int over1 = 0, over09 = 0;
    for (double m : mags) over1 += m > 1, over09 += m > 0.9;
    fmt::print("  {:<48} V-cycle E=I-BA: |lambda|>1: {}, >0.9: {}, largest {:.3g} {:.3g} {:.3g} {:.3g} {:.3g}, 20th {:.3g}\n",
               c.label, over1, over09, mags[0], mags[1], mags[2], mags[3], mags[4], mags[std::min(n - 1, 19)]);
    std::fflush(stdout);
    HYPRE_BoomerAMGDestroy(amg);
    HYPRE_IJMatrixDestroy(hA.ij);
    HYPRE_IJVectorDestroy(hb.ij);
    HYPRE_IJVectorDestroy(hx.ij);
    return;
  }
  const auto t0 = std::chrono::steady_clock::now();
  int its = 0;
  double res_h = 0;
  if (c.krylov == "none") {
    HYPRE_BoomerAMGSetMaxIter(amg, c.max_iter);
    HYPRE_BoomerAMGSetTol(amg, 1e-8);
    HYPRE_BoomerAMGSetup(amg, other ? hS.par : hA.par, hb.par, hx.par);
    HYPRE_BoomerAMGSolve(amg, hA.par, hb.par, hx.par);
    HYPRE_BoomerAMGGetNumIterations(amg, &its);
    HYPRE_BoomerAMGGetFinalRelativeResidualNorm(amg, &res_h);
  } else {
    HYPRE_BoomerAMGSetMaxIter(amg, 1);
    HYPRE_BoomerAMGSetTol(amg, 0.0);
    HYPRE_Solver kr;
    g_amg = amg;
    g_pre = other ? hS.par : hA.par;
    if (other) HYPRE_BoomerAMGSetup(amg, hS.par, hb.par, hx.par);
    auto ps = other ? pre_solve : HYPRE_BoomerAMGSolve;
    auto pu = other ? pre_setup : HYPRE_BoomerAMGSetup;
    if (c.krylov == "gmres") {
      HYPRE_ParCSRGMRESCreate(MPI_COMM_SELF, &kr);
      HYPRE_ParCSRGMRESSetKDim(kr, c.kdim);
      HYPRE_ParCSRGMRESSetTol(kr, 1e-8);
      HYPRE_ParCSRGMRESSetMaxIter(kr, c.max_iter);
      HYPRE_ParCSRGMRESSetPrecond(kr, ps, pu, amg);
      HYPRE_ParCSRGMRESSetup(kr, hA.par, hb.par, hx.par);
      HYPRE_ParCSRGMRESSolve(kr, hA.par, hb.par, hx.par);
      HYPRE_ParCSRGMRESGetNumIterations(kr, &its);
      HYPRE_ParCSRGMRESGetFinalRelativeResidualNorm(kr, &res_h);
      HYPRE_ParCSRGMRESDestroy(kr);
    } else if (c.krylov == "fgmres") {
      HYPRE_ParCSRFlexGMRESCreate(MPI_COMM_SELF, &kr);
      HYPRE_ParCSRFlexGMRESSetKDim(kr, c.kdim);
      HYPRE_ParCSRFlexGMRESSetTol(kr, 1e-8);
      HYPRE_ParCSRFlexGMRESSetMaxIter(kr, c.max_iter);
      HYPRE_ParCSRFlexGMRESSetPrecond(kr, ps, pu, amg);
      HYPRE_ParCSRFlexGMRESSetup(kr, hA.par, hb.par, hx.par);
      HYPRE_ParCSRFlexGMRESSolve(kr, hA.par, hb.par, hx.par);
      HYPRE_ParCSRFlexGMRESGetNumIterations(kr, &its);
      HYPRE_ParCSRFlexGMRESGetFinalRelativeResidualNorm(kr, &res_h);
      HYPRE_ParCSRFlexGMRESDestroy(kr);
    } else {
      HYPRE_ParCSRBiCGSTABCreate(MPI_COMM_SELF, &kr);
      HYPRE_ParCSRBiCGSTABSetTol(kr, 1e-8);
      HYPRE_ParCSRBiCGSTABSetMaxIter(kr, c.max_iter);
      HYPRE_ParCSRBiCGSTABSetPrecond(kr, ps, pu, amg);
      HYPRE_ParCSRBiCGSTABSetup(kr, hA.par, hb.par, hx.par);
      HYPRE_ParCSRBiCGSTABSolve(kr, hA.par, hb.par, hx.par);
      HYPRE_ParCSRBiCGSTABGetNumIterations(kr, &its);
      HYPRE_ParCSRBiCGSTABGetFinalRelativeResidualNorm(kr, &res_h);
      HYPRE_ParCSRBiCGSTABDestroy(kr);
    }
  }
  HYPRE_ClearAllErrors();
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  Vector x = get_vector(hx, n);
  const double res = (b - A * x).norm() / b.norm();
  fmt::print("  {:<48} its {:5d} res {:9.2e} (hypre {:9.2e}) rho {:6.3f} {:.2f}s\n", c.label, its, res,
             res_h, its > 0 ? std::pow(res, 1.0 / its) : 0.0, secs);
  std::fflush(stdout);
  HYPRE_BoomerAMGDestroy(amg);
  HYPRE_IJMatrixDestroy(hA.ij);
  if (hS.ij) HYPRE_IJMatrixDestroy(hS.ij);
  HYPRE_IJVectorDestroy(hb.ij);
  HYPRE_IJVectorDestroy(hx.ij);
}

template <int dim>
void analyse(const SpMat& K, const std::vector<structure::SolidRow>& kinds, int bs, const char* name, bool eig) {
  const int n = (int)K.rows();
  // row statistics per kind: positive off-diagonals, diagonal dominance, asymmetry
  SpMat Kt = K.transpose();
  SpMat Asym = K - SpMat(Kt);
  const char* kn[] = {"pair", "fit", "traction"};
  for (int kind = 0; kind < 3; ++kind) {
    int rows = 0, pos_rows = 0;
    double pos_frac = 0, max_off_over_diag = 0, asym = 0, rownorm = 0, min_diag = 1e300, dd = 0;
    for (int r = 0; r < n; ++r) {
      if ((int)kinds[r / bs] != kind) continue;
      double diag = 0, offabs = 0, pos = 0, maxoff = 0;
      for (SpMat::InnerIterator it(K, r); it; ++it) {
        if (it.col() == r) diag = it.value();
        else {
          offabs += std::abs(it.value());
          if (it.value() > 0) pos += it.value();
          maxoff = std::max(maxoff, std::abs(it.value()));
        }
      }
      if (diag == 1 && offabs == 0) continue;  // prescribed
      ++rows;
      if (pos > 0) ++pos_rows;
      pos_frac += pos / std::max(offabs, 1e-300);
      max_off_over_diag = std::max(max_off_over_diag, maxoff / diag);
      min_diag = std::min(min_diag, diag);
      dd = std::max(dd, offabs / diag);
      double a = 0, rn = 0;
      for (SpMat::InnerIterator it(Asym, r); it; ++it) a += it.value() * it.value();
      for (SpMat::InnerIterator it(K, r); it; ++it) rn += it.value() * it.value();
      asym += std::sqrt(a), rownorm += std::sqrt(rn);
    }
    if (rows == 0) continue;
    fmt::print("  {} {:<8}: rows {:5d}, with positive off-diag {:5d}, mean pos/|off| {:.3f}, max |off|/diag {:.3f}, "
               "max sum|off|/diag {:.2f}, min diag {:.3g}, |A-A^T|row/|A|row {:.3f}\n",
               name, kn[kind], rows, pos_rows, pos_frac / rows, max_off_over_diag, dd, min_diag, asym / rownorm);
  }
  if (!eig) return;
  Eigen::MatrixXd D = Eigen::MatrixXd(K);
  const auto t0 = std::chrono::steady_clock::now();
  if (std::getenv("SYMBLOCKS")) {
    const char* kn2[] = {"pair", "fit", "traction"};
    for (int kind = 0; kind < 3; ++kind) {
      std::vector<int> idx;
      for (int r = 0; r < n; ++r) {
        bool prescribed = K.row(r).nonZeros() == 1;
        if ((int)kinds[r / bs] == kind && !prescribed) idx.push_back(r);
      }
      if (idx.empty()) continue;
      Eigen::MatrixXd B(idx.size(), idx.size());
      for (std::size_t a = 0; a < idx.size(); ++a)
        for (std::size_t b = 0; b < idx.size(); ++b) B(a, b) = 0.5 * (D(idx[a], idx[b]) + D(idx[b], idx[a]));
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> sb(B, Eigen::EigenvaluesOnly);
      int neg = 0;
      for (int i = 0; i < (int)idx.size(); ++i) neg += sb.eigenvalues()[i] < 0;
      fmt::print("  sym part restricted to {} rows/cols ({}): negative {}, min {:.4g}\n", kn2[kind], idx.size(), neg, sb.eigenvalues()[0]);
    }
  }
  if (std::getenv("SYMONLY")) {
    Eigen::MatrixXd Sd = 0.5 * (D + D.transpose());
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ss(Sd, Eigen::EigenvaluesOnly);
    auto se = ss.eigenvalues();
    int sneg = 0;
    for (int i = 0; i < n; ++i) sneg += se[i] < 0;
    fmt::print("  {} eig((A+A^T)/2): negative {}, min {:.4g}, 2nd {:.4g}, 3rd {:.4g}, max {:.4g}\n", name, sneg, se[0],
               se[1], se[2], se[n - 1]);
    return;
  }
  Eigen::EigenSolver<Eigen::MatrixXd> es(D, false);
  auto ev = es.eigenvalues();
  int neg = 0, small = 0;
  double minre = 1e300, maxre = -1e300, maxabs = 0, maxim = 0;
  std::complex<double> at_min;
  for (int i = 0; i < n; ++i) {
    if (ev[i].real() < minre) minre = ev[i].real(), at_min = ev[i];
    maxre = std::max(maxre, ev[i].real());
    maxabs = std::max(maxabs, std::abs(ev[i]));
    maxim = std::max(maxim, std::abs(ev[i].imag()));
    if (ev[i].real() < 0) ++neg;
  }
  for (int i = 0; i < n; ++i)
    if (std::abs(ev[i]) < 1e-6 * maxabs) ++small;
  fmt::print("  {} eig(A): n {}, Re<0: {}, min Re {:.4g} (at {:.4g}{:+.4g}i), max Re {:.4g}, max |Im| {:.4g}, "
             "|l|<1e-6 max: {} ({:.1f}s)\n",
             name, n, neg, minre, at_min.real(), at_min.imag(), maxre, maxim, small,
             std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  // list the most negative few
  std::vector<std::complex<double>> v(ev.data(), ev.data() + n);
  std::sort(v.begin(), v.end(), [](auto a, auto b) { return a.real() < b.real(); });
  fmt::print("  smallest Re:");
  for (int i = 0; i < std::min(n, 8); ++i) fmt::print(" {:.3g}{:+.3g}i", v[i].real(), v[i].imag());
  fmt::print("\n");
  Eigen::MatrixXd Sd = 0.5 * (D + D.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ss(Sd, Eigen::EigenvaluesOnly);
  auto se = ss.eigenvalues();
  int sneg = 0;
  for (int i = 0; i < n; ++i) sneg += se[i] < 0;
  fmt::print("  {} eig((A+A^T)/2): negative {}, min {:.4g}, 2nd {:.4g}, 3rd {:.4g}, max {:.4g}\n", name, sneg, se[0],
             se[1], se[2], se[n - 1]);
  std::fflush(stdout);
}

void write_csr(const SpMat& A, const Vector& b, const std::string& path) {
  FILE* f = std::fopen(path.c_str(), "wb");
  const long n = A.rows(), nnz = A.nonZeros();
  std::fwrite(&n, 8, 1, f);
  std::fwrite(&nnz, 8, 1, f);
  std::fwrite(A.outerIndexPtr(), 4, n + 1, f);
  std::fwrite(A.innerIndexPtr(), 4, nnz, f);
  std::fwrite(A.valuePtr(), 8, nnz, f);
  std::fwrite(b.data(), 8, n, f);
  std::fclose(f);
}

template <int dim>
int run(int d, double re, bool traction, const std::vector<std::string>& flags) {
  auto has = [&](const char* s) { return std::find(flags.begin(), flags.end(), s) != flags.end(); };
  const int nx = 4 * d, clamp = 3;
  const auto x = bench::cantilever_lattice<dim>(d, clamp);
  const auto n = x.size();
  const auto bonds = neighbors::BondList<dim>::from_positions(x, re);
  const auto c = structure::elastic_constants<dim>(2e5, 0.3, false);
  auto in = structure::homogeneous_solid_input<dim>(x, bonds, c.mu, c.lambda, re,
                                                    kernels::lattice_constants<dim>(re, 1).n0);
  in.surface = traction ? structure::SurfaceTreatment::traction : structure::SurfaceTreatment::springs;
  if (traction) {
    in.traction_normal.assign(n, Vec<dim>::Zero());
    in.traction.assign(n, Vec<dim>::Zero());
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (x[i][0] < 0) in.fixed[i] = (1u << dim) - 1;
    if (x[i][0] > nx - 1.5) {
      if (!traction) in.body_force[i][1] = -1.0;
      else in.traction_normal[i] = Vec<dim>::Unit(0), in.traction[i][1] = -1.0;
    }
  }
  const auto sys = structure::assemble_solid_system<dim>(in);
  auto e = structure::eliminate_rotation_divergence<dim>(sys);
  double alpha = 1;
  for (auto& f : flags)
    if (f.rfind("alpha=", 0) == 0) alpha = std::atof(f.c_str() + 6);
  if (alpha != 1) {
    for (int r = 0; r < e.matrix.rows(); ++r) {
      if (sys.row_kind[r / dim] != structure::SolidRow::traction) continue;
      bool prescribed = false;
      for (SpMat::InnerIterator it(e.matrix, r); it; ++it) prescribed = prescribed || (it.col() == r && it.value() == 1 && e.matrix.row(r).nonZeros() == 1);
      if (prescribed) continue;
      for (SpMat::InnerIterator it(e.matrix, r); it; ++it) it.valueRef() *= alpha;
      e.rhs[r] *= alpha;
    }
    fmt::print("  traction rows scaled by {}\n", alpha);
  }
  int kc[3] = {0, 0, 0};
  for (auto k : sys.row_kind) kc[(int)k]++;
  fmt::print("{}D d={} re={} {}: particles {}, u unknowns {}, nnz {}; rows pair {} fit {} traction {}\n", dim, d, re,
             traction ? "traction" : "springs", n, e.matrix.rows(), e.matrix.nonZeros(), kc[0], kc[1], kc[2]);
  if (has("row")) {
    // the K rows of a particle mid top face (y = d-1) and of the particle below it
    for (int depth = 0; depth < 3; ++depth) {
    Index pi = -1;
    for (std::size_t i = 0; i < n; ++i) {
      bool ok = std::abs(x[i][0] - 2 * d) < 0.1 && std::abs(x[i][1] - (d - 1 - depth)) < 0.1;
      if constexpr (dim == 3) ok = ok && std::abs(x[i][2] - d / 2) < 0.1;
      if (ok) pi = (Index)i;
    }
    for (int a = 0; a < dim; ++a) {
      const int r = pi * dim + a;
      fmt::print("row particle {} depth {} comp {} kind {}:\n", pi, depth, a, (int)sys.row_kind[pi]);
      for (SpMat::InnerIterator it(e.matrix, r); it; ++it) {
        if (std::abs(it.value()) < 1e-3 * 0 + 1e-12) continue;
        const int j = it.col() / dim, b = it.col() % dim;
        const Vec<dim> off = x[j] - x[pi];
        if (std::abs(it.value()) > 0.05) fmt::print("   d=({}) u{} {:+.3f}\n", fmt::join(off, ","), b, it.value());
      }
    }
    }
  }
  if (has("dump")) write_csr(e.matrix, e.rhs, fmt::format("K_{}d_{}_{}.bin", dim, d, re));
  analyse<dim>(e.matrix, sys.row_kind, dim, "K", has("eig"));
  if (has("full")) {
    // un-eliminated: the momentum rows only matter; analyse as block 7
    std::vector<structure::SolidRow> kinds = sys.row_kind;
    analyse<dim>(sys.matrix, kinds, structure::SolidBlock<dim>::size, "A(uRD)", has("eig"));
  }
  SpMat Ks;
  const SpMat* springs = nullptr;
  if (traction && has("springs")) {
    auto in2 = in;
    in2.surface = structure::SurfaceTreatment::springs;
    Ks = structure::eliminate_rotation_divergence<dim>(structure::assemble_solid_system<dim>(in2)).matrix;
    springs = &Ks;
  }
  // preconditioner matrices: positive off-diagonals lumped onto the diagonal (row sums kept)
  auto lumped = [&](bool traction_only, bool abs_all) {
    SpMat P = e.matrix;
    for (int r = 0; r < P.rows(); ++r) {
      if (traction_only && sys.row_kind[r / dim] != structure::SolidRow::traction) continue;
      double add = 0;
      Real* diag = nullptr;
      for (SpMat::InnerIterator it(P, r); it; ++it) {
        if (it.col() == r) diag = &it.valueRef();
        else if (it.value() > 0 || abs_all) { add += it.value() > 0 ? it.value() : 0; if (it.value() > 0) it.valueRef() = 0; }
      }
      if (diag) *diag += add;
    }
    return P;
  };
  SpMat P1 = lumped(true, false), P2 = lumped(false, false);
  if (has("sweep")) {
    const Vector& b = e.rhs;
    std::vector<AmgCfg> cfgs;
    auto add = [&](AmgCfg cfg) { cfgs.push_back(cfg); };
    AmgCfg base;
    base.num_functions = dim;
    base.strong = dim == 3 ? 0.5 : 0.25;
    base.nodal = dim == 2 ? 4 : 0;
    base.label = "gmres(50) as ryushi";
    add(base);
    { auto q = base; q.krylov = "none"; q.max_iter = 200; q.label = "AMG alone (V-cycle as solver)"; add(q); }
    { auto q = base; q.krylov = "none"; q.max_iter = 200; q.nodal = 0; q.num_functions = 1; q.label = "AMG alone scalar"; add(q); }
    { auto q = base; q.krylov = "none"; q.max_iter = 200; q.nodal = 4; q.label = "AMG alone nodal 4"; add(q); }
    { auto q = base; q.krylov = "none"; q.max_iter = 200; q.relax = 18; q.label = "AMG alone l1-Jacobi"; add(q); }
    { auto q = base; q.krylov = "none"; q.max_iter = 200; q.relax = 16; q.label = "AMG alone Chebyshev"; add(q); }
    { auto q = base; q.krylov = "none"; q.max_iter = 200; q.relax = 3; q.label = "AMG alone hGS fwd"; add(q); }
    { auto q = base; q.krylov = "none"; q.max_iter = 200; q.sweeps = 4; q.label = "AMG alone 4 sweeps"; add(q); }
    { auto q = base; q.krylov = "none"; q.max_iter = 200; q.max_levels = 1; q.label = "smoother alone (1 level, hsGS)"; add(q); }
    { auto q = base; q.krylov = "none"; q.max_iter = 200; q.max_levels = 1; q.relax = 18; q.label = "smoother alone l1-Jacobi"; add(q); }
    { auto q = base; q.krylov = "none"; q.max_iter = 200; q.max_levels = 2; q.label = "2 levels"; add(q); }
    { auto q = base; q.nodal = 0; q.num_functions = 1; q.label = "gmres scalar AMG"; add(q); }
    { auto q = base; q.nodal = 4; q.label = "gmres nodal 4"; add(q); }
    { auto q = base; q.nodal = 1; q.label = "gmres nodal 1 (Frobenius)"; add(q); }
    { auto q = base; q.strong = 0.25; q.label = "gmres strong 0.25"; add(q); }
    { auto q = base; q.strong = 0.8; q.label = "gmres strong 0.8"; add(q); }
    { auto q = base; q.relax = 18; q.label = "gmres l1-Jacobi"; add(q); }
    { auto q = base; q.relax = 16; q.label = "gmres Chebyshev"; add(q); }
    { auto q = base; q.relax = 3; q.label = "gmres hGS fwd"; add(q); }
    { auto q = base; q.relax = 4; q.label = "gmres hGS bwd"; add(q); }
    { auto q = base; q.relax = 8; q.label = "gmres l1 sym GS"; add(q); }
    { auto q = base; q.sweeps = 3; q.label = "gmres 3 sweeps"; add(q); }
    { auto q = base; q.kdim = 300; q.label = "gmres(300)"; add(q); }
    { auto q = base; q.krylov = "fgmres"; q.label = "fgmres(50)"; add(q); }
    { auto q = base; q.krylov = "bicgstab"; q.label = "bicgstab"; add(q); }
    { auto q = base; q.precond_sym = true; q.label = "gmres, AMG on (A+A^T)/2"; add(q); }
    { auto q = base; q.precond_sym = true; q.krylov = "none"; q.label = "AMG((A+A^T)/2) as solver on A"; add(q); }
    { auto q = base; q.coarsen = 6; q.interp = 0; q.pmax = 0; q.label = "gmres Falgout + classical interp"; add(q); }
    { auto q = base; q.max_levels = 1; q.label = "gmres, smoother only (1 level)"; add(q); }
    const char* only = std::getenv("ONLY");
    { auto q = base; q.smooth_type = 5; q.label = "gmres ILU(0) smoother lvl0"; add(q); }
    { auto q = base; q.smooth_type = 5; q.ilu_level = 1; q.label = "gmres ILU(1) smoother lvl0"; add(q); }
    { auto q = base; q.smooth_type = 5; q.smooth_levels = 25; q.label = "gmres ILU(0) smoother all levels"; add(q); }
    { auto q = base; q.smooth_type = 5; q.krylov = "none"; q.max_iter = 200; q.label = "AMG alone ILU(0) smoother lvl0"; add(q); }
    { auto q = base; q.smooth_type = 6; q.domain_type = 1; q.label = "gmres Schwarz node domains lvl0"; add(q); }
    { auto q = base; q.smooth_type = 6; q.domain_type = 2; q.label = "gmres Schwarz agglomerate lvl0"; add(q); }
    { auto q = base; q.smooth_type = 9; q.label = "gmres Euclid smoother lvl0"; add(q); }
    { auto q = base; q.smooth_type = 5; q.ilu_type = 1; q.label = "gmres ILUT smoother lvl0"; add(q); }
    if (springs) { auto q = base; q.pre = springs; q.label = "gmres on K, AMG on K_springs"; add(q); }
    { auto q = base; q.pre = &P1; q.label = "gmres, AMG on K lumped(traction rows)"; add(q); }
    { auto q = base; q.pre = &P2; q.label = "gmres, AMG on K lumped(all rows)"; add(q); }
    { auto q = base; q.pre = &P1; q.nodal = 4; q.label = "gmres, AMG on K lumped(traction), nodal"; add(q); }
    { auto q = base; q.pre = &P1; q.krylov = "none"; q.max_iter = 200; q.label = "AMG(K lumped traction) as solver on K"; add(q); }
    { auto q = base; q.krylov = "spectrum"; q.label = "spectrum: AMG as ryushi"; add(q); }
    { auto q = base; q.krylov = "spectrum"; q.max_levels = 1; q.label = "spectrum: smoother hsGS only"; add(q); }
    const bool fullsolve = has("fullsolve");
    for (auto& cfg : cfgs) {
      if (fullsolve) cfg.num_functions = structure::SolidBlock<dim>::size;
      if (fullsolve && cfg.pre) continue;
    }
    for (auto& cfg : cfgs)
      if (!only || [&] {
            std::string o = only;
            for (std::size_t p0 = 0;;) {
              const auto p1 = o.find('|', p0);
              if (cfg.label.find(o.substr(p0, p1 - p0)) != std::string::npos) return true;
              if (p1 == std::string::npos) return false;
              p0 = p1 + 1;
            }
          }())
        run_amg(fullsolve ? sys.matrix : e.matrix, fullsolve ? sys.rhs : b, cfg);
  }
  return 0;
}

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  HYPRE_Init();
  const int dim = std::atoi(argv[1]), d = std::atoi(argv[2]);
  const double re = std::atof(argv[3]);
  const bool traction = std::string(argv[4]) == "traction";
  std::vector<std::string> flags(argv + 5, argv + argc);
  int rc = dim == 3 ? run<3>(d, re, traction, flags) : run<2>(d, re, traction, flags);
  HYPRE_Finalize();
  MPI_Finalize();
  return rc;
}
