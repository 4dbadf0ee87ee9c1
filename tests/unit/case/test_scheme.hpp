#pragma once
// Solver "drift", a scheme that lives in the tests: the whole of what adding a solver takes.
// Its file pair (this and test_scheme.cpp) holds the scheme, its settings with their defaults,
// the reader of its [drift] section, a boundary type of its own ("anchor") and its SchemeInfo;
// the one registry line is `registry.schemes.push_back(drift_scheme_info())`
// (registry_test.cpp). Its time step is at most time_step; each step moves every particle by
// velocity * dt, except those an "anchor" boundary selects.
#include <vector>

#include "ryushi/geometry/region.hpp"
#include "ryushi/scheme/scheme_info.hpp"

namespace ryushi::cases::test {

/// [drift]
struct DriftSettings {
  std::vector<Real> velocity;  ///< m/s; default zero
  Real time_step = 0.1;        ///< s, > 0
};

template <int dim>
class DriftScheme final : public scheme::TimeScheme<dim> {
 public:
  explicit DriftScheme(const io::CaseSpec& spec);
  void initialize(scheme::Context<dim>& ctx) override;
  /// Nothing to keep: its state is in the store.
  void resume(scheme::Context<dim>&, const scheme::SchemeState&) override {}
  bool transient() const override { return true; }
  Real stable_time_step(const scheme::Context<dim>&) const override { return dt_; }
  void step(scheme::Context<dim>& ctx, Real dt, scheme::Exchange<dim>& exchange) override;
  std::map<std::string, double> statistics() const override { return {{"anchored", double(anchored_)}}; }

 private:
  Vec<dim> velocity_ = Vec<dim>::Zero();
  Real dt_;
  std::vector<geometry::Region<dim>> anchors_;
  Index anchored_ = 0;
};

scheme::SchemeInfo drift_scheme_info();

}  // namespace ryushi::cases::test
