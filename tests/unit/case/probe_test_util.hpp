#pragma once
// Helpers of the probe tests: hand-built probe specs and contexts.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "ryushi/scheme/probe.hpp"
#include "ryushi/kernels/lattice_constants.hpp"

namespace ryushi::cases::test {

inline io::ProbeSpec probe_spec(const std::string& type, std::vector<Kind> kinds,
                                std::map<std::string, std::vector<Real>> values = {}) {
  io::ProbeSpec s;
  s.name = "p";
  s.type = type;
  s.region.kinds = std::move(kinds);
  s.values = std::move(values);
  s.source = {"case.toml", 7, "probes.p"};
  return s;
}

template <int dim>
scheme::Context<dim> context(ParticleStore<dim> s, Real l0, Real re_over_l0 = 2.1) {
  neighbors::DomainBox<dim> box{Vec<dim>::Constant(-1), Vec<dim>::Constant(2)};
  const scheme::Radius r{re_over_l0 * l0, kernels::lattice_constants<dim>(re_over_l0, l0)};
  return scheme::Context<dim>(std::move(s), neighbors::NeighborSearch<dim>(box, r.re), l0, r, r, r);
}

inline std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

inline const scheme::ProbeSetup setup2{{}, 0.1, {0.0, -9.81}};

}  // namespace ryushi::cases::test
