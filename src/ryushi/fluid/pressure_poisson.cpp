#include "ryushi/fluid/pressure_poisson.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "ryushi/core/error.hpp"
#include "ryushi/core/parallel.hpp"
#include "ryushi/fluid/pressure_carriers.hpp"
#include "ryushi/kernels/weight.hpp"

namespace ryushi::fluid {
namespace {

/// What the loops over the pressure neighbours read, looked up once per pass.
template <int dim>
struct PressureLinks {
  explicit PressureLinks(const scheme::Context<dim>& ctx)
      : carrier(pressure_carriers(ctx.particles)),
        x(ctx.particles.template get<field::Position>()),
        neighbors(ctx.neighbors),
        re(ctx.laplacian.re) {}
  const std::vector<std::uint8_t>& carrier;
  const std::vector<Vec<dim>>& x;
  const neighbors::NeighborList& neighbors;
  Real re;
};

/// f(j, w_ij) for each neighbour j with a pressure and w_ij > 0 at the Laplacian radius.
template <int dim, class F>
void for_each_pressure_neighbor(const PressureLinks<dim>& links, Index i, F&& f) {
  const auto k = static_cast<std::size_t>(i);
  for (const Index j : links.neighbors.of(i)) {
    const auto l = static_cast<std::size_t>(j);
    if (!links.carrier[l]) continue;
    const Real w = kernels::weight((links.x[l] - links.x[k]).norm(), links.re);
    if (w > 0) f(j, w);
  }
}

/// f(j) for each neighbour j with a pressure within the Laplacian radius (w_ij > 0), without
/// computing w (the connectivity of the pressure unknowns).
template <int dim, class F>
void for_each_pressure_link(const PressureLinks<dim>& links, Index i, F&& f) {
  const Real re2 = links.re * links.re;
  const auto k = static_cast<std::size_t>(i);
  for (const Index j : links.neighbors.of(i)) {
    const auto l = static_cast<std::size_t>(j);
    if (!links.carrier[l]) continue;
    const Real r2 = (links.x[l] - links.x[k]).squaredNorm();
    if (r2 < re2 && r2 > 0) f(j);
  }
}

/// Roles: surface / unknown by number density (and, with the neighbour-count criterion, the
/// fluid particles mark_free_surface flagged), then (alpha = 0) the unknowns without a path to
/// a surface particle become isolated. Breadth-first from the unknowns next to the surface.
template <int dim>
void classify(const scheme::Context<dim>& ctx, const MpsFluidParams<dim>& params, PressureSystem& sys) {
  const PressureLinks<dim> links(ctx);
  const Index n = ctx.particles.local_count();
  const auto& kind = ctx.particles.template get<field::ParticleKind>();
  const auto& carrier = pressure_carriers(ctx.particles);
  const auto& nd = ctx.particles.template get<field::NumberDensity>();
  const Real threshold = params.beta * ctx.number_density.lattice.n0;
  const bool by_count = params.surface_neighbor_beta > 0;
  if (by_count && !ctx.particles.template has<field::FreeSurface>())
    throw DomainError("assemble_pressure_system: the neighbour-count surface criterion needs the free-surface "
                      "field (mark_free_surface first)");
  const auto* flagged = by_count ? &ctx.particles.template get<field::FreeSurface>() : nullptr;
  sys.role.resize(static_cast<std::size_t>(n));
  parallel_for(n, [&](Index i) {
    const auto k = static_cast<std::size_t>(i);
    const bool surface = nd[k] < threshold || (flagged && kind[k] == Kind::fluid && (*flagged)[k] != 0);
    sys.role[k] = !carrier[k]               ? PressureRole::none
                  : surface              ? PressureRole::surface
                                         : PressureRole::unknown;
  });
  if (params.compressibility > 0) return;
  std::vector<std::uint8_t>& reached = sys.reached;
  reached.resize(static_cast<std::size_t>(n));
  parallel_for(n, [&](Index i) {
    const auto k = static_cast<std::size_t>(i);
    bool next_to_surface = false;
    if (sys.role[k] == PressureRole::unknown)
      for_each_pressure_link<dim>(links, i, [&](Index j) {
        next_to_surface = next_to_surface || j >= n || sys.role[static_cast<std::size_t>(j)] == PressureRole::surface;
      });
    reached[k] = next_to_surface ? 1 : 0;
  });
  std::vector<Index>& queue = sys.queue;
  queue.clear();
  for (Index i = 0; i < n; ++i)
    if (reached[static_cast<std::size_t>(i)]) queue.push_back(i);
  for (std::size_t q = 0; q < queue.size(); ++q)
    for_each_pressure_link<dim>(links, queue[q], [&](Index j) {
      const auto l = static_cast<std::size_t>(j);
      if (j < n && sys.role[l] == PressureRole::unknown && !reached[l]) {
        reached[l] = 1;
        queue.push_back(j);
      }
    });
  for (Index i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (sys.role[k] == PressureRole::unknown && !reached[k]) sys.role[k] = PressureRole::isolated;
  }
}

}  // namespace

template <int dim>
PressureSystem assemble_pressure_system(const scheme::Context<dim>& ctx, const MpsFluidParams<dim>& params,
                                        Real dt, std::span<const Real> b) {
  PressureSystem sys;
  assemble_pressure_system<dim>(ctx, params, dt, b, sys);
  return sys;
}

template <int dim>
void assemble_pressure_system(const scheme::Context<dim>& ctx, const MpsFluidParams<dim>& params, Real dt,
                              std::span<const Real> b, PressureSystem& sys) {
  const Index n = ctx.particles.local_count();
  classify<dim>(ctx, params, sys);
  sys.row.assign(static_cast<std::size_t>(n), -1);
  sys.particle_of.clear();
  sys.surface_count = 0;
  sys.isolated_count = 0;
  const bool fixed_rows = keeps_every_pressure_row(params.solver);
  for (Index i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (sys.role[k] == PressureRole::surface) ++sys.surface_count;
    if (sys.role[k] == PressureRole::isolated) ++sys.isolated_count;
    if (sys.role[k] == PressureRole::none || (!fixed_rows && sys.role[k] != PressureRole::unknown)) continue;
    sys.row[k] = static_cast<Index>(sys.particle_of.size());
    sys.particle_of.push_back(i);
  }
  const auto rows = static_cast<Index>(sys.particle_of.size());
  const PressureLinks<dim> links(ctx);
  const Real c = 2 * Real(dim) / (ctx.laplacian.lattice.lambda0 * ctx.laplacian.lattice.n0);
  const Real diagonal_shift = params.compressibility * params.density / (dt * dt);
  const Real full_diagonal = c * ctx.laplacian.lattice.n0 + diagonal_shift;
  auto is_unknown = [&](Index j) { return j < n && sys.role[static_cast<std::size_t>(j)] == PressureRole::unknown; };
  auto unknown_row = [&](Index r) {
    return sys.role[static_cast<std::size_t>(sys.particle_of[static_cast<std::size_t>(r)])] == PressureRole::unknown;
  };

  // Pass 1: row lengths (the diagonal plus the unknown neighbours); pass 2: entries in column
  // order (rows follow particle order and neighbour lists are sorted, so columns ascend).
  std::vector<int>& length = sys.length;
  length.assign(static_cast<std::size_t>(rows), 0);
  parallel_for(rows, [&](Index r) {
    int count = 1;
    if (unknown_row(r))
      for_each_pressure_neighbor<dim>(links, sys.particle_of[static_cast<std::size_t>(r)],
                                    [&](Index j, Real) { count += is_unknown(j) ? 1 : 0; });
    length[static_cast<std::size_t>(r)] = count;
  });
  sys.matrix.resize(rows, rows);
  std::int64_t nnz = 0;
  for (const int l : length) nnz += l;
  sys.matrix.resizeNonZeros(static_cast<Eigen::Index>(nnz));
  int* outer = sys.matrix.outerIndexPtr();
  int* inner = sys.matrix.innerIndexPtr();
  Real* value = sys.matrix.valuePtr();
  outer[0] = 0;
  for (Index r = 0; r < rows; ++r) outer[r + 1] = outer[r] + length[static_cast<std::size_t>(r)];
  sys.rhs.resize(rows);
  parallel_for(rows, [&](Index r) {
    const Index i = sys.particle_of[static_cast<std::size_t>(r)];
    int at = outer[r];
    int diag_at = -1;
    Real diag = diagonal_shift;
    const bool unknown = unknown_row(r);
    for_each_pressure_neighbor<dim>(links, i, [&](Index j, Real w) {
      if (diag_at < 0 && j > i && unknown) diag_at = at++;
      diag += c * w;
      if (!unknown || !is_unknown(j)) return;
      inner[at] = sys.row[static_cast<std::size_t>(j)];
      value[at] = -c * w;
      ++at;
    });
    if (diag_at < 0) diag_at = at++;
    inner[diag_at] = r;
    // A Dirichlet row (fixed_rows only): d_i P_i = 0, d_i = c n0 + alpha rho/dt^2, the diagonal
    // of a particle with a full neighbourhood: about what it will have if it becomes an unknown
    // while an older AMG hierarchy (built with this row) is still in use.
    value[diag_at] = unknown ? diag : full_diagonal;
    sys.rhs[r] = unknown ? b[static_cast<std::size_t>(i)] : 0;
  });
}

template <int dim>
linsolve::SolveReport solve_pressure(scheme::Context<dim>& ctx, const MpsFluidParams<dim>& params,
                                     PressureSystem& sys, linsolve::LinearSolver& solver,
                                     const std::string& when) {
  auto& p = ctx.particles.template get<field::Pressure>();
  const Index n = ctx.particles.local_count();
  const auto rows = static_cast<Index>(sys.particle_of.size());
  linsolve::SolveReport report;
  report.converged = true;
  linsolve::Vector& solution = sys.solution;
  solution.resize(rows);
  if (rows > 0) {
    for (Index r = 0; r < rows; ++r) {
      const auto k = static_cast<std::size_t>(sys.particle_of[static_cast<std::size_t>(r)]);
      solution[r] = sys.role[k] == PressureRole::unknown ? p[k] : 0;
    }
    const std::string system = fmt::format("{} at {} ({} unknowns)", params.solver.system_name, when, rows);
    // The same rows (the same particles, by id, in the same order) as the last solve: the
    // solver may keep its preconditioner (SolverParams::amg_setup_reuse).
    const auto& id = ctx.particles.template get<field::Id>();
    bool same_rows = sys.row_ids.size() == static_cast<std::size_t>(rows);
    sys.row_ids.resize(static_cast<std::size_t>(rows));
    for (std::size_t r = 0; r < sys.row_ids.size(); ++r) {
      const std::int64_t row_id = id[static_cast<std::size_t>(sys.particle_of[r])];
      same_rows = same_rows && sys.row_ids[r] == row_id;
      sys.row_ids[r] = row_id;
    }
    try {
      if (same_rows) solver.update_operator(sys.matrix);
      else solver.set_operator(sys.matrix);
      report = solver.solve(sys.rhs, solution);
    } catch (const SolverError& e) {
      throw SolverError(fmt::format("{}: {}", system, e.what()));
    }
    linsolve::require_converged(report, system);
  }
  parallel_for(n, [&](Index i) {
    const auto k = static_cast<std::size_t>(i);
    const Index r = sys.row[k];
    Real value = r >= 0 && sys.role[k] == PressureRole::unknown ? solution[r] : 0;
    if (params.clamp_negative_pressure && value < 0) value = 0;
    p[k] = value;
  });
  return report;
}

template PressureSystem assemble_pressure_system<2>(const scheme::Context<2>&, const MpsFluidParams<2>&, Real,
                                                    std::span<const Real>);
template PressureSystem assemble_pressure_system<3>(const scheme::Context<3>&, const MpsFluidParams<3>&, Real,
                                                    std::span<const Real>);
template void assemble_pressure_system<2>(const scheme::Context<2>&, const MpsFluidParams<2>&, Real,
                                          std::span<const Real>, PressureSystem&);
template void assemble_pressure_system<3>(const scheme::Context<3>&, const MpsFluidParams<3>&, Real,
                                          std::span<const Real>, PressureSystem&);
template linsolve::SolveReport solve_pressure<2>(scheme::Context<2>&, const MpsFluidParams<2>&, PressureSystem&,
                                                 linsolve::LinearSolver&, const std::string&);
template linsolve::SolveReport solve_pressure<3>(scheme::Context<3>&, const MpsFluidParams<3>&, PressureSystem&,
                                                 linsolve::LinearSolver&, const std::string&);

}  // namespace ryushi::fluid
