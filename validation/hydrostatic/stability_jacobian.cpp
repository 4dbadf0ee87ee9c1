// Diagnostic (not built by CMake): the Jacobian of one mps_fluid step about the state after
// `settle` steps of water at rest (10 x 10 particles, 2 wall + 2 dummy layers, l0 = 0.01 m),
// by finite differences of positions and velocities; prints the 6 largest |eigenvalues| and
// where their modes live. |lambda| > 1 = a growing mode. Build against a Release build dir B:
//   c++ -std=c++20 -O2 -fopenmp -DFMT_SHARED -DTOML_HEADER_ONLY=0 -DTOML_SHARED_LIB=1 -I tests -I src
//     -isystem /usr/include/eigen3 -I/usr/include/suitesparse validation/hydrostatic/stability_jacobian.cpp
//     B/libryushi.a -lfmt -ltomlplusplus -lumfpack -lcholmod -lamd -lHYPRE -lmpi -o /tmp/jac
//   /tmp/jac number_density 100 0.001      (source, settle steps, dt; ~1 s)
// Knobs (environment): NX, NY (water width and depth in l0; 10 x 10 by default),
// GRADIENT=minimum|corrected|minimum_corrected|surface_corrected|symmetric,
// LATTICE=square|hexagonal (the packing of fluid and walls, and of n0, lambda0),
// ROWS=n (water depth in rows), SETTLE=k (settled start: k steps with the fluid velocities zeroed after each, before the
// settle steps), SETTLE_N0=1 (then n0, lambda0 of each radius from that packing),
// HS=1|2 (higher-order source, + error compensation), POSC=c (x = x* + c dt u'), DS=d (dynamic
// stabilization below d l0, dynamic_stabilization.hpp), SHIFTING=a, GAMMA, SRELAX, VISC, COLL, BETA, G (gravity), REGRAD, RELAP (radii / l0), NOCLAMP=1; DUMP=1 prints the leading mode per particle; RUN=k prints the max speed every k
// steps of the settle run instead of the Jacobian.
#include <cstdio>
#include <Eigen/Eigenvalues>
#include "ryushi/scheme/context.hpp"
#include "unit/fluid/fluid_test_support.hpp"
#include "ryushi/fluid/collision.hpp"
#include "ryushi/fluid/dynamic_stabilization.hpp"
#include "ryushi/fluid/explicit_step.hpp"
#include "ryushi/fluid/free_surface.hpp"
#include "ryushi/fluid/pressure_gradient.hpp"
#include "ryushi/fluid/pressure_poisson.hpp"
#include "ryushi/fluid/pressure_source.hpp"
#include "ryushi/fluid/shifting.hpp"
#include "ryushi/geometry/lattice.hpp"
#include "ryushi/linsolve/solver_registry.hpp"
#include "ryushi/operators/number_density.hpp"
using namespace ryushi; using namespace ryushi::fluid;
// The tank as the case file lays it out (geometry::for_each_lattice_point, layers by the
// max-norm distance to the cavity [0, W] x [0, Ytop]: wall <= 2 l0, dummy <= 4 l0), fluid in
// [0, nx l0] x [0, H], H = ny l0 (square) or ny_hex rows a sqrt(3)/2 (hexagonal, LATTICE=hexagonal;
// ny_hex = round(ny l0 / row spacing) = 11 for ny = 10). n0, lambda0 of the same packing.
scheme::Context<2> tank(int nx, int ny, Real l0, int top, kernels::Packing packing) {
  ParticleStore<2> store;
  const auto lattice = kernels::packing_lattice<2>(packing, l0);
  const Real W = nx * l0, row = lattice.step[1];
  Real H = packing == kernels::Packing::square ? ny * l0 : std::round(ny * l0 / row) * row;
  if (const char* r = getenv("ROWS")) H = atoi(r) * row;  // water depth in rows
  const Real Ytop = (ny + top) * l0, tol = 1e-9 * l0;
  geometry::for_each_lattice_point<2>(Vec<2>(-5 * l0, -5 * l0), Vec<2>(W + 5 * l0, Ytop), lattice, Vec<2>(0.5, 0.5), [&](const Vec<2>& x) {
    if (x.y() > Ytop + tol) return;
    if (x.x() >= -tol && x.x() <= W + tol && x.y() >= -tol) {
      if (x.y() <= H + tol) store.add_particle(x, Kind::fluid, 0);
      return;
    }
    const Real d = std::max({-x.x(), x.x() - W, -x.y()});
    if (d <= 2 * l0 + tol) store.add_particle(x, Kind::wall, 0);
    else if (d <= 4 * l0 + tol) store.add_particle(x, Kind::dummy, 0);
  });
  store.add<field::Velocity>(); store.add<field::Pressure>(); store.add<field::NumberDensity>();
  auto radius = [&](Real r) { return scheme::Radius{r * l0, kernels::lattice_constants<2>(r, l0, packing)}; };
  neighbors::DomainBox<2> box; box.min = Vec<2>(-10 * l0, -10 * l0); box.max = Vec<2>((nx + 10) * l0, (ny + top + 10) * l0);
  scheme::Context<2> ctx(std::move(store), neighbors::NeighborSearch<2>(box, 4.0 * l0), l0, radius(2.1), radius(getenv("REGRAD") ? atof(getenv("REGRAD")) : 2.1), radius(getenv("RELAP") ? atof(getenv("RELAP")) : 4.0));
  ctx.update_neighbors();
  return ctx;
}
struct Stepper {
  MpsFluidParams<2> params; std::unique_ptr<PressureSource<2>> source; std::unique_ptr<linsolve::LinearSolver> solver;
  void step(scheme::Context<2>& ctx, Real dt) {
    ctx.update_neighbors(); predict<2>(ctx, params, dt); collide<2>(ctx, params, dt); ctx.update_neighbors();
    auto& n = ctx.particles.get<field::NumberDensity>();
    operators::number_density<2>(ctx.positions(), ctx.neighbors, ctx.number_density.re, std::span<Real>(n.data(), n.size()));
    mark_free_surface<2>(ctx.particles, FreeSurfaceParams{ctx.number_density.lattice.n0, params.beta, 0, ctx.number_density.lattice.neighbours},
                         ctx.neighbors, ctx.number_density.re);
    std::vector<Real> b(ctx.particles.local_count(), 0.0); source->compute(ctx, params, dt, b);
    if (getenv("HS")) higher_order_source(ctx, dt, b);
    auto sys = assemble_pressure_system<2>(ctx, params, dt, b); solve_pressure<2>(ctx, params, sys, *solver, "s");
    auto& x = ctx.particles.get<field::Position>(); auto& u = ctx.particles.get<field::Velocity>();
    const auto x_star = x; const auto u_star = u;
    correct<2>(ctx, params, dt);
    if (const char* c = getenv("POSC"))  // x^{n+1} = x* + c dt u' (1 = the library's)
      for (size_t k = 0; k < x.size(); ++k) x[k] = x_star[k] + atof(c) * (x[k] - x_star[k]);
    stabilize_pairs<2>(ctx, params, dt);  // DS=d (params.dynamic_stabilization; 0 = off)
    shift_particles<2>(ctx, params);
  }
  // HS=1: Khayyer & Gotoh 2009 higher-order source b_i = -rho/(n0 dt) sum_j re/r^3 (x_ij . u_ij) at the
  // number-density radius (replaces the source); HS=2: plus the error compensation of Khayyer &
  // Gotoh 2011 (ECS-like): + |dt/n0 Dn/Dt| rho/dt^2 (n* - n0)/n0 (each weighted by the other's size).
  void higher_order_source(scheme::Context<2>& ctx, Real dt, std::vector<Real>& b) {
    const auto& kind = ctx.particles.get<field::ParticleKind>(); const auto& u = ctx.particles.get<field::Velocity>();
    const auto& nd = ctx.particles.get<field::NumberDensity>(); const auto x = ctx.positions();
    const Real re = ctx.number_density.re, n0 = ctx.number_density.lattice.n0, rho = params.density;
    for (Index i = 0; i < ctx.particles.local_count(); ++i) {
      if (!has_pressure(kind[i])) { b[i] = 0; continue; }
      Real dndt = 0;  // Dn/Dt = -sum re/r^3 (x_ij . u_ij)
      for (const Index j : ctx.neighbors.of(i)) {
        if (j == i || !has_pressure(kind[j])) continue;
        const Vec<2> dx = x[j] - x[i]; const Real r = dx.norm();
        if (r >= re || r <= 0) continue;
        dndt -= re / (r * r * r) * dx.dot(u[j] - u[i]);
      }
      b[i] = rho / (n0 * dt) * dndt;
      if (atoi(getenv("HS")) == 2) b[i] += std::abs(dt / n0 * dndt) * rho / (dt * dt) * (nd[i] - n0) / n0
                                          + std::abs((nd[i] - n0) / n0) * rho / (n0 * dt) * dndt;
    }
  }
};
int main(int argc, char** argv) {
  const char* src = argc > 1 ? argv[1] : "number_density";
  int settle = argc > 2 ? atoi(argv[2]) : 100;
  double dt = argc > 3 ? atof(argv[3]) : 1e-3;
  const Real l0 = 0.01; const int nx = getenv("NX") ? atoi(getenv("NX")) : 10, ny = getenv("NY") ? atoi(getenv("NY")) : 10;  // tank width, water depth in l0
  const bool hex = getenv("LATTICE") && std::string(getenv("LATTICE")) == "hexagonal";
  auto ctx = tank(nx, ny, l0, 4, hex ? kernels::Packing::hexagonal : kernels::Packing::square);
  Stepper st{test::water(), make_pressure_source<2>(src), nullptr};
  st.params.gravity = Vec<2>(0, getenv("G") ? -atof(getenv("G")) : -9.81); st.params.solver.tolerance = 1e-13; st.params.pressure_source = src;
  st.params.clamp_negative_pressure = getenv("NOCLAMP") == nullptr;
  if (const char* g = getenv("GRADIENT")) {  // minimum | corrected | ...
    const auto* form = io::value_of(all_pressure_gradient_names(), g);
    if (!form) { std::fprintf(stderr, "unknown GRADIENT=%s\n", g); return 2; }
    st.params.pressure_gradient = *form;
  }
  if (const char* s = getenv("SHIFTING")) st.params.shifting = atof(s);      // coefficient
  if (const char* s = getenv("GAMMA")) st.params.relaxation = atof(s);       // mixed source
  if (const char* s = getenv("SRELAX")) st.params.source_relaxation = atof(s);
  if (const char* s = getenv("VISC")) st.params.viscosity = atof(s);
  if (const char* s = getenv("COLL")) st.params.collision_distance = atof(s);
  if (const char* s = getenv("BETA")) st.params.beta = atof(s);
  if (const char* s = getenv("DS")) st.params.dynamic_stabilization = atof(s);
  st.solver = linsolve::make_linear_solver(st.params.solver);
  const auto& kind0 = ctx.particles.get<field::ParticleKind>();
  if (const char* k = getenv("SETTLE")) {  // settled start: k steps with the velocities zeroed after each
    for (int s = 0; s < atoi(k); ++s) {
      st.step(ctx, dt);
      auto& u = ctx.particles.get<field::Velocity>();
      for (Index i = 0; i < ctx.particles.local_count(); ++i) if (kind0[i] == Kind::fluid) u[i].setZero();
    }
    if (getenv("SETTLE_N0")) {  // n0 (each radius) = mean n_i of the fluid particles deeper than re below the top
      const auto& x = ctx.particles.get<field::Position>();
      Real top = -1e9; for (Index i = 0; i < ctx.particles.local_count(); ++i) if (kind0[i] == Kind::fluid) top = std::max(top, x[i].y());
      for (scheme::Radius* r : {&ctx.number_density, &ctx.gradient, &ctx.laplacian}) {
        Real sum = 0, sum_r2 = 0; int c = 0;
        for (Index i = 0; i < ctx.particles.local_count(); ++i) {
          if (kind0[i] != Kind::fluid || x[i].y() > top - r->re) continue;
          for (Index j = 0; j < ctx.particles.local_count(); ++j) {
            const Real d = (x[i] - x[j]).norm();
            if (j == i || d >= r->re) continue;
            sum += r->re / d - 1; sum_r2 += d * d * (r->re / d - 1);
          }
          ++c;
        }
        std::printf("settled n0 at re %.3f: %.6f (lattice %.6f, %d particles), lambda0 %.4e (lattice %.4e)\n", r->re / l0, sum / c, r->lattice.n0, c, sum_r2 / sum, r->lattice.lambda0);
        r->lattice.n0 = sum / c; r->lattice.lambda0 = sum_r2 / sum;
      }
    }
  }
  for (int s = 0; s < settle; ++s) {
    st.step(ctx, dt);
    if (getenv("RUN") && (s + 1) % atoi(getenv("RUN")) == 0) {  // history only: max speed, mean |u_x|, mean |u_y|
      const auto& u = ctx.particles.get<field::Velocity>();
      double vmax = 0, ax = 0, ay = 0; int c = 0; Index at = 0;
      for (Index i = 0; i < ctx.particles.local_count(); ++i) if (kind0[i] == Kind::fluid) {
        if (u[i].norm() > vmax) { vmax = u[i].norm(); at = i; }
        ax += std::abs(u[i].x()); ay += std::abs(u[i].y()); ++c; }
      const auto& xr = ctx.particles.get<field::Position>()[at];
      std::printf("t %.3f  max speed %.3e  mean |u_x| %.3e  mean |u_y| %.3e  fastest at (%.4f, %.4f)\n", (s + 1) * dt, vmax, ax / c, ay / c, xr.x(), xr.y());
    }
  }
  if (getenv("RUN")) return 0;
  const auto& kind = ctx.particles.get<field::ParticleKind>();
  std::vector<Index> fl; for (Index i = 0; i < ctx.particles.local_count(); ++i) if (kind[i] == Kind::fluid) fl.push_back(i);
  const int m = 4 * fl.size();
  auto pack = [&](const scheme::Context<2>& c) { Eigen::VectorXd v(m); const auto& x = c.particles.get<field::Position>(); const auto& u = c.particles.get<field::Velocity>();
    for (size_t a = 0; a < fl.size(); ++a) { v[4*a] = x[fl[a]].x()/l0; v[4*a+1] = x[fl[a]].y()/l0; v[4*a+2] = u[fl[a]].x()*dt/l0; v[4*a+3] = u[fl[a]].y()*dt/l0; } return v; };
  auto& X = ctx.particles.get<field::Position>(); auto& U = ctx.particles.get<field::Velocity>(); auto& P = ctx.particles.get<field::Pressure>();
  const auto X0 = X; const auto U0 = U; const auto P0 = P;
  auto restore = [&] { X = X0; U = U0; P = P0; };
  st.step(ctx, dt); const Eigen::VectorXd f0 = pack(ctx); restore();
  Eigen::MatrixXd J(m, m); const double eps = 1e-7;
  for (int c = 0; c < m; ++c) {
    auto& p = ctx; auto& x = X; auto& u = U;
    const size_t a = c / 4; const int comp = c % 4;
    if (comp < 2) x[fl[a]][comp] += eps * l0; else u[fl[a]][comp - 2] += eps * l0 / dt;
    st.step(p, dt); J.col(c) = (pack(p) - f0) / eps; restore();
  }
  Eigen::EigenSolver<Eigen::MatrixXd> es(J);
  auto ev = es.eigenvalues();
  std::vector<int> order(m); for (int i = 0; i < m; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return std::abs(ev[a]) > std::abs(ev[b]); });
  const auto& x = ctx.particles.get<field::Position>();
  for (int q = 0; q < 6; ++q) {
    int e = order[q]; Eigen::VectorXcd v = es.eigenvectors().col(e);
    // localisation: particle with the largest amplitude and share of the top 5
    std::vector<std::pair<double,int>> amp; for (size_t a = 0; a < fl.size(); ++a) amp.push_back({v.segment(4*a,4).norm(), (int)a});
    std::sort(amp.rbegin(), amp.rend());
    std::printf("|lambda| %.5f (%.5f%+.5fi) top particles:", std::abs(ev[e]), ev[e].real(), ev[e].imag());
    for (int t = 0; t < 4; ++t) std::printf(" (%.3f,%.3f):%.2f", x[fl[amp[t].second]].x(), x[fl[amp[t].second]].y(), amp[t].first);
    std::printf("\n");
    if (q == 0 && getenv("DUMP"))  // the leading mode: (x, y) -> (dx, dy, du dt, dv dt) per particle, / l0
      for (size_t a = 0; a < fl.size(); ++a)
        std::printf("  %.4f %.4f  % .3f % .3f % .3f % .3f\n", x[fl[a]].x(), x[fl[a]].y(), v[4*a].real(), v[4*a+1].real(), v[4*a+2].real(), v[4*a+3].real());
  }
}
