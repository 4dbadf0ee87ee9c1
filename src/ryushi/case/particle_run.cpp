#include "ryushi/case/particle_run.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <optional>
#include <iostream>
#include <cmath>
#include <limits>
#include <tuple>

#include "ryushi/case/checkpoint.hpp"
#include "ryushi/case/probe_registry.hpp"
#include "ryushi/case/progress.hpp"
#include "ryushi/case/scheme_registry.hpp"
#include "ryushi/core/check_finite.hpp"
#include "ryushi/core/interrupt.hpp"
#include "ryushi/core/parallel.hpp"
#include "ryushi/geometry/region.hpp"
#include "ryushi/io/csv_series.hpp"
#include "ryushi/io/output_folder.hpp"
#include "ryushi/io/pvd_collection.hpp"
#include "ryushi/io/vtu_writer.hpp"
#include "ryushi/neighbors/domain_box.hpp"
#include "ryushi/scheme/time_step.hpp"

namespace ryushi::cases {

template <int dim>
ParticleRun<dim>::ParticleRun(const io::CaseSpec& spec, const Registry& registry) : spec_(spec), ctx_([&] {
  auto setup = build_particles<dim>(spec);
  body_reports_ = std::move(setup.bodies);
  return make_context<dim>(spec, std::move(setup.particles));
}()) {
  initial_particles_ = ctx_.particles.local_count();
  schemes_ = make_schemes<dim>(spec_, registry);
  for (const auto& s : schemes_.schemes) transient_ = transient_ || s->transient();
  const auto ids = geometry::body_ids(spec_);
  const scheme::ProbeSetup setup{ids, ctx_.l0, spec_.simulation.gravity, &spec_};
  for (const auto& p : spec_.probes) probes_.push_back(make_probe<dim>(p, setup, registry));
}

template <int dim>
Real ParticleRun<dim>::stable_limit() const {
  Real limit = std::numeric_limits<Real>::infinity();
  for (const auto& s : schemes_.schemes)
    if (s->transient()) limit = std::min(limit, s->stable_time_step(ctx_));
  return limit;
}

template <int dim>
Real ParticleRun<dim>::next_time_step(Real limit) const {
  const auto& sim = spec_.simulation;
  return scheme::next_time_step(limit, sim.time_step, ctx_.time, sim.end_time, spec_.solver_label());
}

template <int dim>
std::map<std::string, double> ParticleRun<dim>::statistics() const {
  std::vector<std::pair<std::string, std::map<std::string, double>>> parts;
  for (std::size_t k = 0; k < schemes_.schemes.size(); ++k)
    parts.emplace_back(schemes_.names[k], schemes_.schemes[k]->statistics());
  for (const auto& c : schemes_.couplings) parts.emplace_back(spec_.coupling, c->statistics());
  std::map<std::string, int> count;
  for (const auto& [name, stats] : parts)
    for (const auto& [key, value] : stats) ++count[key];
  std::map<std::string, double> all;
  for (const auto& [name, stats] : parts)
    for (const auto& [key, value] : stats) all[count[key] > 1 ? name + "." + key : key] = value;
  return all;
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
void ParticleRun<dim>::check_output_fields() const {
  std::vector<std::string> have;
  for (const FieldArray* f : ctx_.particles.fields()) have.emplace_back(f->label());
  const auto exists = [&](const std::string& name) { return std::find(have.begin(), have.end(), name) != have.end(); };
  const auto& o = spec_.output;
  for (const auto& name : o.fields)
    if (!exists(name))
      throw InputError(fmt::format("{}: key 'output.fields': no field '{}' in this run (fields: {})", spec_.file, name,
                                   fmt::join(have, ", ")));
  if (!o.picture) return;
  if (!exists(o.picture_field))
    throw InputError(fmt::format("{}: key 'output.picture_field': no field '{}' in this run (fields: {})", spec_.file,
                                 o.picture_field, fmt::join(have, ", ")));
  if (!o.fields.empty() && std::find(o.fields.begin(), o.fields.end(), o.picture_field) == o.fields.end())
    throw InputError(fmt::format("{}: key 'output.picture_field': field '{}' is not among output.fields, so the "
                                 "snapshots do not hold it", spec_.file, o.picture_field));
}

template <int dim>
void ParticleRun<dim>::check_fixed_time_step() {
  const Real fixed = spec_.simulation.time_step;
  if (!(fixed > 0)) return;
  for (std::size_t k = 0; k < schemes_.schemes.size(); ++k) {
    const auto [estimate, why] = schemes_.schemes[k]->expected_stable_time_step(ctx_);
    if (fixed > estimate)
      warnings_.push_back(fmt::format("simulation.time_step = {:.4g} s exceeds the stable estimate {:.3g} s of {}: the "
                                      "run may blow up; a step of {:.3g} s or less is safer",
                                      fixed, estimate, why, estimate));
  }
}

template <int dim>
void ParticleRun<dim>::prepare() {
  if (prepared_) return;
  for (auto& s : schemes_.schemes) s->prepare(ctx_);
  for (auto& c : schemes_.couplings) c->prepare(ctx_);
  for (auto& p : probes_) {
    p->prepare(ctx_);
    for (auto& w : p->warnings()) warnings_.push_back(std::move(w));
  }
  check_output_fields();
  check_fixed_time_step();
  prepared_ = true;
}

template <int dim>
Real ParticleRun<dim>::blow_up_speed() const {
  if (spec_.simulation.max_speed) return *spec_.simulation.max_speed;
  Real scale = 0;
  for (const auto& s : schemes_.schemes) scale = std::max(scale, s->speed_scale(ctx_));
  if (ctx_.particles.template has<field::Velocity>()) {
    const auto& u = ctx_.particles.template get<field::Velocity>();
    scale = std::max(scale, parallel_max(ctx_.particles.local_count(), Real{0},
                                         [&](Index i) { return u[static_cast<std::size_t>(i)].norm(); }));
  }
  return scale > 0 ? blow_up_speed_factor * scale : std::numeric_limits<Real>::infinity();
}

template <int dim>
void ParticleRun<dim>::check_blow_up(Real limit, Real dt, Real dt0) const {
  const bool vanishing_allowed = std::any_of(schemes_.schemes.begin(), schemes_.schemes.end(),
                                             [](const auto& s) { return s->step_may_vanish(); });
  const bool too_short = !vanishing_allowed && std::isfinite(dt0) && dt < time_step_floor_fraction * dt0;
  if (!ctx_.particles.template has<field::Velocity>()) {
    if (too_short)
      throw NumericalError(fmt::format("step {} (t = {:.6g} s): the time step {:.3g} s fell below {:g} of the first "
                                       "one ({:.3g} s): the run has most likely blown up",
                                       ctx_.step, ctx_.time, dt, time_step_floor_fraction, dt0));
    return;
  }
  const auto& u = ctx_.particles.template get<field::Velocity>();
  const Index n = ctx_.particles.local_count();
  // The fastest particle (the first of equals, so the message does not depend on the threads).
  const Real fastest = parallel_max(n, Real{0}, [&](Index i) { return u[static_cast<std::size_t>(i)].norm(); });
  if (!too_short && !(fastest > limit)) return;
  Index k = 0;
  while (k < n && u[static_cast<std::size_t>(k)].norm() != fastest) ++k;
  if (k == n) k = 0;
  const auto i = static_cast<std::size_t>(k);
  const auto& body = spec_.bodies[static_cast<std::size_t>(ctx_.particles.template get<field::Body>()[i])];
  const std::string particle = fmt::format(
      "particle {} of body '{}' at {} moves at {:.3g} m/s", ctx_.particles.template get<field::Id>()[i], body.name,
      neighbors::format_point<dim>(ctx_.positions()[i]), fastest);
  if (too_short)
    throw NumericalError(fmt::format("step {} (t = {:.6g} s): the time step {:.3g} s fell below {:g} of the first "
                                     "one ({:.3g} s); {}: the run has most likely blown up",
                                     ctx_.step, ctx_.time, dt, time_step_floor_fraction, dt0, particle));
  throw NumericalError(fmt::format(
      "step {} (t = {:.6g} s): {}, faster than {:.3g} m/s ({}): the run has blown up; try a smaller "
      "simulation.time_step (or Courant number), or raise simulation.max_speed if such speeds are real",
      ctx_.step, ctx_.time, particle, limit,
      spec_.simulation.max_speed ? "simulation.max_speed"
                                 : fmt::format("{:g} times the case's speed scale", blow_up_speed_factor)));
}

template <int dim>
RunResult ParticleRun<dim>::run(const RunOptions& options) {
  prepare();
  namespace fs = std::filesystem;
  std::ostream& log = options.log ? *options.log : std::cerr;
  const auto& sim = spec_.simulation;
  const std::string name = sim.name.empty() ? "case" : sim.name;
  const fs::path out = options.output_dir;
  const bool restart = options.restart;
  RunCheckpoint resumed;
  if (restart) {
    resumed = read_checkpoint(out / checkpoint_file_name, case_fingerprint(spec_, initial_particles_));
    if (!transient_) throw InputError(fmt::format("{}: --restart: the case has no time march to go on with", spec_.file));
  } else {
    const io::ClearedOutput cleared = io::clear_earlier_output(out, name);
    if (cleared.total() > 0 && options.progress)
      log << fmt::format("ryushi: cleared the earlier output of '{}' from {}: {} snapshots, {} probe files, {} others\n",
                         name, out.string(), cleared.snapshots, cleared.probes, cleared.others);
  }
  std::error_code ec;
  fs::create_directories(out / "snapshots", ec);
  if (ec) throw Error(fmt::format("cannot create output directory '{}': {}", out.string(), ec.message()));
  if (!spec_.probes.empty()) fs::create_directories(out / "probes", ec);

  RunResult result;
  result.pvd = out / (name + ".pvd");
  io::PvdCollection pvd = restart ? io::PvdCollection(result.pvd, resumed.pvd) : io::PvdCollection(result.pvd);
  std::vector<io::CsvSeries> probe_files;
  for (const auto& p : probes_) {
    std::vector<std::string> columns = {"time"};
    for (auto& c : p->columns()) columns.push_back(std::move(c));
    const fs::path file = out / "probes" / (p->name() + ".csv");
    if (!restart) {
      probe_files.emplace_back(file, std::move(columns));
      continue;
    }
    const auto it = std::find_if(resumed.probes.begin(), resumed.probes.end(),
                                 [&](const auto& f) { return f.name == p->name(); });
    if (it == resumed.probes.end())
      throw InputError(fmt::format("{}: --restart: probe '{}' is not in the checkpoint", spec_.file, p->name()));
    probe_files.emplace_back(file, std::move(columns), it->rows, it->bytes);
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

  long snapshot = 0;
  auto write_output = [&] {
    check_finite(ctx_.particles, fmt::format("at step {} (t = {:.6g} s)", ctx_.step, ctx_.time));
    const fs::path rel = io::snapshot_relative_path(name, snapshot++);
    io::write_vtu<dim>(out / rel, ctx_.particles, ctx_.time, spec_.output.fields);
    pvd.add(ctx_.time, rel);
    result.last_snapshot = out / rel;
    if (probes_with_snapshots) sample_probes();
  };

  ProgressLine progress(log, sim.end_time, options.progress && transient_, options.terminal);
  std::vector<scheme::Coupling<dim>*> couplings;
  for (auto& c : schemes_.couplings) couplings.push_back(c.get());
  scheme::CouplingExchange<dim> exchange(couplings);
  if (options.progress)
    for (const auto& w : warnings_) log << "ryushi: warning: " << w << "\n";

  const Real output_interval = spec_.output.interval > 0 ? spec_.output.interval : sim.end_time;
  const Real checkpoint_interval = spec_.output.checkpoint_interval;
  RunLoop loop;
  if (restart) {
    loop = resume_from(resumed);
    snapshot = resumed.snapshot;
    if (!resumed.pvd.empty()) result.last_snapshot = out / resumed.pvd.back().file;
    const int removed = io::remove_later_snapshots(out, name, snapshot);
    if (options.progress)
      log << fmt::format("ryushi: restarted from {} at step {}, t = {:.6g} s{}\n", (out / checkpoint_file_name).string(),
                         ctx_.step, ctx_.time,
                         removed > 0 ? fmt::format(" ({} later snapshots of the stopped run removed)", removed) : "");
  } else {
    for (auto& sc : schemes_.schemes) sc->initialize(ctx_);
    for (auto& c : schemes_.couplings) c->initialize(ctx_);
    loop.speed_limit = blow_up_speed();
    loop.next_output = output_interval;
    loop.next_probe = probe_interval;
    loop.next_checkpoint = checkpoint_interval;
    write_output();
    if (!probes_with_snapshots) sample_probes();
  }
  const auto checkpoint = [&] {
    write_checkpoint(out / checkpoint_file_name, checkpoint_of(loop, snapshot, pvd, probe_files));
    ++result.checkpoints;
  };
  std::optional<scheme::RunEvent> loop_event;
  if (transient_) {
    const Real eps = 1e-12 * std::max<Real>(1, sim.end_time);
    while (ctx_.time < sim.end_time - eps) {
      const Real limit = sim.time_step > 0 ? sim.time_step : stable_limit();
      const Real dt = next_time_step(limit);
      for (auto& sc : schemes_.schemes) sc->step(ctx_, dt, exchange);
      ctx_.time += dt;
      ++ctx_.step;
      for (auto& sc : schemes_.schemes)
        if (!loop_event) loop_event = sc->event();
      if (loop_event) {
        ctx_.time = std::min(ctx_.time, loop_event->time);
        write_output();
        loop.written = true;
        break;
      }
      if (ctx_.step == 1) loop.first_limit = limit;
      check_blow_up(loop.speed_limit, limit, loop.first_limit);
      loop.written = false;
      if (ctx_.time >= loop.next_output - eps) {
        write_output();
        loop.written = true;
        while (loop.next_output <= ctx_.time + eps) loop.next_output += output_interval;
      }
      loop.probed = false;
      if (!probes_with_snapshots && ctx_.time >= loop.next_probe - eps) {
        sample_probes();
        loop.probed = true;
        while (probe_interval > 0 && loop.next_probe <= ctx_.time + eps) loop.next_probe += probe_interval;
      }
      std::string note;
      for (auto& sc : schemes_.schemes) {
        const std::string n = sc->progress_note();
        if (!n.empty()) note += (note.empty() ? "" : ", ") + n;
      }
      progress.update(ctx_.step, ctx_.time, note);
      if (interrupt_signal() != 0) {
        checkpoint();  // what the run needs to go on later (--restart)
        break;
      }
      if (checkpoint_interval > 0 && ctx_.time >= loop.next_checkpoint - eps && ctx_.time < sim.end_time - eps) {
        while (loop.next_checkpoint <= ctx_.time + eps) loop.next_checkpoint += checkpoint_interval;
        checkpoint();
        // A clean point: the schemes go on from what they saved, as a restarted run does.
        resume_schemes(state_of_schemes());
      }
    }
    if (!loop.written) write_output();
    if (!probes_with_snapshots && !loop.probed) sample_probes();
    progress.finish(ctx_.step, ctx_.time);
  }

  auto& s = result.summary;
  result.signal = interrupt_signal();
  if (result.signal != 0) {
    s.status = "interrupted";
    log << fmt::format("ryushi: interrupted (signal {}) at step {}, t = {:.6g} s of {:.6g} s; the output so far is "
                       "complete{}\n", result.signal, ctx_.step, ctx_.time, sim.end_time,
                       transient_ ? "; go on with: ryushi run CASE --restart " + out.string() : "");
  }
  if (loop_event) {
    s.status = loop_event->name;
    s.info["event"] = loop_event->message;
    log << fmt::format("ryushi: {} at step {}, t = {:.6g} s of {:.6g} s: {}; the output up to it is complete\n",
                       loop_event->name, ctx_.step, ctx_.time, sim.end_time, loop_event->message);
  }
  s.case_file = spec_.file;
  s.case_name = name;
  s.version = RYUSHI_VERSION;
  s.wall_time_s = progress.elapsed();
  s.simulated_time = ctx_.time;
  s.steps = ctx_.step;
  s.particles = ctx_.particles.local_count();
  s.statistics = statistics();
  s.info["solver"] = spec_.solver_label();
  s.info["dimension"] = std::to_string(dim);
  s.info["threads"] = std::to_string(num_threads());
  s.info["snapshots"] = std::to_string(snapshot);
  s.info["pvd"] = result.pvd.filename().string();
  if (restart) s.info["restarted_at"] = fmt::format("{}", resumed.time);
  for (std::size_t b = 0; b < spec_.bodies.size(); ++b)
    s.statistics["particles." + spec_.bodies[b].name] = body_reports_[b].total();
  result.summary_file = out / "summary.json";
  io::write_run_summary(result.summary_file, s);
  return result;
}

template <int dim>
std::pair<std::vector<std::pair<std::string, scheme::SchemeState>>,
          std::vector<std::pair<std::string, scheme::SchemeState>>>
ParticleRun<dim>::state_of_schemes() const {
  std::vector<std::pair<std::string, scheme::SchemeState>> schemes, couplings;
  for (std::size_t k = 0; k < schemes_.schemes.size(); ++k)
    schemes.emplace_back(schemes_.names[k], schemes_.schemes[k]->checkpoint_state());
  for (const auto& c : schemes_.couplings) couplings.emplace_back(spec_.coupling, c->checkpoint_state());
  return {schemes, couplings};
}

template <int dim>
void ParticleRun<dim>::resume_schemes(const std::pair<std::vector<std::pair<std::string, scheme::SchemeState>>,
                                                      std::vector<std::pair<std::string, scheme::SchemeState>>>& states) {
  const auto& [schemes, couplings] = states;
  if (schemes.size() != schemes_.schemes.size() || couplings.size() != schemes_.couplings.size())
    throw InputError(fmt::format("{}: --restart: the checkpoint has {} solvers and {} couplings, the case {} and {}",
                                 spec_.file, schemes.size(), couplings.size(), schemes_.schemes.size(),
                                 schemes_.couplings.size()));
  for (std::size_t k = 0; k < schemes.size(); ++k) schemes_.schemes[k]->resume(ctx_, schemes[k].second);
  for (std::size_t k = 0; k < couplings.size(); ++k) schemes_.couplings[k]->resume(ctx_, couplings[k].second);
}

template <int dim>
RunCheckpoint ParticleRun<dim>::checkpoint_of(const RunLoop& loop, long snapshot, const io::PvdCollection& pvd,
                                              const std::vector<io::CsvSeries>& probe_files) const {
  RunCheckpoint c;
  c.version = RYUSHI_VERSION;
  c.fingerprint = case_fingerprint(spec_, initial_particles_);
  c.time = ctx_.time;
  c.step = ctx_.step;
  c.snapshot = snapshot;
  c.loop = loop;
  c.pvd = pvd.entries();
  for (std::size_t p = 0; p < probes_.size(); ++p)
    c.probes.push_back({probes_[p]->name(), probe_files[p].rows(), probe_files[p].bytes()});
  c.local_count = ctx_.particles.local_count();
  c.next_id = ctx_.particles.next_id();
  c.fields = ctx_.particles.raw_fields();
  std::tie(c.schemes, c.couplings) = state_of_schemes();
  return c;
}

template <int dim>
RunLoop ParticleRun<dim>::resume_from(const RunCheckpoint& c) {
  try {
    ctx_.particles.restore_raw(c.local_count, c.next_id, c.fields);
  } catch (const Error& e) {
    throw InputError(fmt::format("{}: --restart: the checkpoint's particles do not fit this case: {}", spec_.file, e.what()));
  }
  ctx_.time = c.time;
  ctx_.step = c.step;
  resume_schemes({c.schemes, c.couplings});
  return c.loop;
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
