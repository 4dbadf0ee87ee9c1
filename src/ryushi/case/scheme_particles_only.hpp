#pragma once
// Solver "none": no time march. Builds the particles, then computes the MPS diagnostics that
// every later solver starts from: number density n_i (8) at re_number_density and the
// free-surface flag (n_i < beta n0, or the neighbour count; fluid/free_surface.hpp). Useful to check a geometry before a long run.
#include "ryushi/io/case_spec.hpp"
#include "ryushi/scheme/scheme_info.hpp"
#include "ryushi/scheme/time_scheme.hpp"

namespace ryushi::cases {

template <int dim>
class ParticlesOnlyScheme final : public scheme::TimeScheme<dim> {
 public:
  explicit ParticlesOnlyScheme(const io::CaseSpec& spec)
      : beta_(spec.mps.surface_threshold), neighbor_beta_(spec.mps.surface_neighbor_threshold) {}
  /// The fields it writes: number density, free surface.
  void prepare(scheme::Context<dim>& ctx) override;
  void initialize(scheme::Context<dim>& ctx) override;
  /// Nothing to keep: its state is in the store.
  void resume(scheme::Context<dim>&, const scheme::SchemeState&) override {}
  bool transient() const override { return false; }
  void step(scheme::Context<dim>&, Real, scheme::Exchange<dim>&) override {}
  std::map<std::string, double> statistics() const override { return stats_; }

 private:
  Real beta_;
  Real neighbor_beta_;
  std::map<std::string, double> stats_;
};

/// Solver "none": no section, no boundary types of its own.
scheme::SchemeInfo particles_only_scheme_info();

}  // namespace ryushi::cases
