#include "ryushi/case/particle_run.hpp"

#include <fmt/format.h>

#include <iostream>

#include "ryushi/case/probe_registry.hpp"
#include "ryushi/case/progress.hpp"
#include "ryushi/case/scheme_registry.hpp"
#include "ryushi/core/check_finite.hpp"
#include "ryushi/core/parallel.hpp"
#include "ryushi/geometry/region.hpp"
#include "ryushi/io/csv_series.hpp"
#include "ryushi/io/pvd_collection.hpp"
#include "ryushi/io/vtu_writer.hpp"

namespace ryushi::cases {
namespace {

template <int dim>
scheme::Radius make_radius(Real re_over_l0, Real l0, kernels::Packing packing) {
  return scheme::Radius{re_over_l0 * l0, kernels::lattice_constants<dim>(re_over_l0, l0, packing)};
}

/// The packing n0 and lambda0 are taken from: that of the fluid and solid bodies (walls follow
/// whatever they enclose); square when there are none. They must agree.
kernels::Packing reference_packing(const io::CaseSpec& spec) {
  const io::BodySpec* first = nullptr;
  for (const auto& b : spec.bodies) {
    if (b.kind != Kind::fluid && b.kind != Kind::solid) continue;
    if (!first) first = &b;
    else if (b.lattice != first->lattice)
      throw InputError(fmt::format(
          "{}: body '{}': lattice '{}' differs from the lattice '{}' of body '{}': the reference number "
          "density n0 comes from one packing, so all fluid and solid bodies must use the same",
          b.source.where(), b.name, kernels::to_string(b.lattice), kernels::to_string(first->lattice), first->name));
  }
  return first ? first->lattice : kernels::Packing::square;
}

template <int dim>
scheme::Context<dim> make_context(const io::CaseSpec& spec, ParticleStore<dim> particles) {
  const Real l0 = spec.simulation.particle_spacing;
  const auto& m = spec.mps;
  const kernels::Packing packing = reference_packing(spec);
  return scheme::Context<dim>(std::move(particles), neighbors::NeighborSearch<dim>(domain_box<dim>(spec), neighbor_radius(spec)),
                              l0, make_radius<dim>(m.re_number_density, l0, packing),
                              make_radius<dim>(m.re_gradient, l0, packing), make_radius<dim>(m.re_laplacian, l0, packing));
}

}  // namespace

template <int dim>
ParticleRun<dim>::ParticleRun(const io::CaseSpec& spec, const Registry& registry) : spec_(spec), ctx_([&] {
  auto setup = build_particles<dim>(spec);
  body_reports_ = std::move(setup.bodies);
  return make_context<dim>(spec, std::move(setup.particles));
}()) {
  scheme_ = make_scheme<dim>(spec_, registry);
  const auto ids = geometry::body_ids(spec_);
  const scheme::ProbeSetup setup{ids, ctx_.l0, spec_.simulation.gravity, &spec_};
  for (const auto& p : spec_.probes) probes_.push_back(make_probe<dim>(p, setup, registry));
}

template <int dim>
std::string ParticleRun<dim>::describe() const {
  std::string out;
  for (std::size_t b = 0; b < spec_.bodies.size(); ++b) {
    const auto& r = body_reports_[b];
    std::string counts;
    for (int k = 0; k < kind_count; ++k)
      if (r.counts[static_cast<std::size_t>(k)] > 0)
        counts += fmt::format("{}{} {}", counts.empty() ? "" : ", ", r.counts[static_cast<std::size_t>(k)],
                              to_string(static_cast<Kind>(k)));
    out += fmt::format("  body '{}': {} particles ({}), spacing {:.4g} m\n", spec_.bodies[b].name, r.total(),
                       counts, r.spacing);
  }
  return out;
}

template <int dim>
RunResult ParticleRun<dim>::run(const RunOptions& options) {
  namespace fs = std::filesystem;
  std::ostream& log = options.log ? *options.log : std::cerr;
  const auto& sim = spec_.simulation;
  const std::string name = sim.name.empty() ? "case" : sim.name;
  const fs::path out = options.output_dir;
  std::error_code ec;
  fs::create_directories(out / "snapshots", ec);
  if (ec) throw Error(fmt::format("cannot create output directory '{}': {}", out.string(), ec.message()));
  if (!spec_.probes.empty()) fs::create_directories(out / "probes", ec);

  RunResult result;
  result.pvd = out / (name + ".pvd");
  io::PvdCollection pvd(result.pvd);
  std::vector<io::CsvSeries> probe_files;
  for (const auto& p : probes_) {
    std::vector<std::string> columns = {"time"};
    for (auto& c : p->columns()) columns.push_back(std::move(c));
    probe_files.emplace_back(out / "probes" / (p->name() + ".csv"), std::move(columns));
  }
  // Probes sample with the snapshots unless output.probe_interval is given (0: every step).
  const bool probes_with_snapshots = !spec_.output.probe_interval.has_value();
  const Real probe_interval = spec_.output.probe_interval.value_or(0);
  auto sample_probes = [&] {
    for (std::size_t p = 0; p < probes_.size(); ++p) {
      std::vector<double> row = {ctx_.time};
      const auto values = probes_[p]->sample(ctx_);
      row.insert(row.end(), values.begin(), values.end());
      probe_files[p].append(row);
    }
  };

  int snapshot = 0;
  auto write_output = [&] {
    check_finite(ctx_.particles, fmt::format("at step {} (t = {:.6g} s)", ctx_.step, ctx_.time));
    const fs::path rel = fs::path("snapshots") / fmt::format("{}_{:06d}.vtu", name, snapshot++);
    io::write_vtu<dim>(out / rel, ctx_.particles, ctx_.time, spec_.output.fields);
    pvd.add(ctx_.time, rel);
    result.last_snapshot = out / rel;
    if (probes_with_snapshots) sample_probes();
  };

  ProgressLine progress(log, sim.end_time, options.progress && scheme_->transient(), options.terminal);
  scheme_->initialize(ctx_);
  write_output();
  if (!probes_with_snapshots) sample_probes();
  if (scheme_->transient()) {
    Real next_output = spec_.output.interval > 0 ? spec_.output.interval : sim.end_time;
    const Real eps = 1e-12 * std::max<Real>(1, sim.end_time);
    bool written = true;
    Real next_probe = probe_interval;
    bool probed = true;
    while (ctx_.time < sim.end_time - eps) {
      const Real dt = scheme_->step(ctx_);
      if (!(dt > 0)) throw SolverError(fmt::format("solver '{}' returned a non-positive time step {} at step {}",
                                                   spec_.solver_label(), dt, ctx_.step));
      ctx_.time += dt;
      ++ctx_.step;
      written = false;
      if (ctx_.time >= next_output - eps) {
        write_output();
        written = true;
        while (next_output <= ctx_.time + eps) next_output += spec_.output.interval > 0 ? spec_.output.interval : sim.end_time;
      }
      probed = false;
      if (!probes_with_snapshots && ctx_.time >= next_probe - eps) {
        sample_probes();
        probed = true;
        while (probe_interval > 0 && next_probe <= ctx_.time + eps) next_probe += probe_interval;
      }
      progress.update(ctx_.step, ctx_.time);
    }
    if (!written) write_output();
    if (!probes_with_snapshots && !probed) sample_probes();
    progress.finish(ctx_.step, ctx_.time);
  }

  auto& s = result.summary;
  s.case_file = spec_.file;
  s.case_name = name;
  s.version = RYUSHI_VERSION;
  s.wall_time_s = progress.elapsed();
  s.simulated_time = ctx_.time;
  s.steps = ctx_.step;
  s.particles = ctx_.particles.local_count();
  s.statistics = scheme_->statistics();
  s.info["solver"] = spec_.solver_label();
  s.info["dimension"] = std::to_string(dim);
  s.info["threads"] = std::to_string(num_threads());
  s.info["snapshots"] = std::to_string(snapshot);
  s.info["pvd"] = result.pvd.filename().string();
  for (std::size_t b = 0; b < spec_.bodies.size(); ++b)
    s.statistics["particles." + spec_.bodies[b].name] = body_reports_[b].total();
  result.summary_file = out / "summary.json";
  io::write_run_summary(result.summary_file, s);
  return result;
}

template class ParticleRun<2>;
template class ParticleRun<3>;

std::unique_ptr<Simulation> make_simulation(const io::CaseSpec& spec, const Registry& registry) {
  switch (spec.simulation.dimension) {
    case 2: return std::make_unique<ParticleRun<2>>(spec, registry);
    case 3: return std::make_unique<ParticleRun<3>>(spec, registry);
    default:
      throw InputError(fmt::format("{}: key 'simulation.dimension': must be 2 or 3, got {}", spec.file,
                                   spec.simulation.dimension));
  }
}

}  // namespace ryushi::cases
