#pragma once
// SchemeInfo: everything a solver registers, beside its code, in one value: its name, its case
// section with the reader that turns it into validated settings (defaults written once, in the
// settings struct), the boundary types it acts on, its docs entry and its factories. Adding a
// solver is its file pair (the scheme and a `scheme::SchemeInfo NAME_scheme_info()`) plus one
// line in case/scheme_registry.cpp (tests/unit/case/test_scheme.cpp shows one).
#include <functional>
#include <memory>
#include <string>

#include "ryushi/io/case_schema.hpp"
#include "ryushi/io/case_spec.hpp"
#include "ryushi/scheme/exchange.hpp"
#include "ryushi/scheme/probe.hpp"
#include "ryushi/scheme/time_scheme.hpp"

namespace ryushi::scheme {

template <int dim>
using SchemeFactory = std::function<std::unique_ptr<TimeScheme<dim>>(const io::CaseSpec&)>;

struct SchemeInfo {
  io::SolverSchema schema;  ///< name, section, reader, boundary types
  std::string summary;      ///< one line: what it solves
  SchemeFactory<2> make_2d;
  SchemeFactory<3> make_3d;
};

/// make_2d / make_3d for a scheme template S<dim> constructed from the case.
template <template <int> class S>
SchemeInfo scheme_info(io::SolverSchema schema, std::string summary) {
  return {std::move(schema), std::move(summary),
          [](const io::CaseSpec& spec) -> std::unique_ptr<TimeScheme<2>> { return std::make_unique<S<2>>(spec); },
          [](const io::CaseSpec& spec) -> std::unique_ptr<TimeScheme<3>> { return std::make_unique<S<3>>(spec); }};
}

template <int dim>
using CouplingFactory = std::function<std::unique_ptr<Coupling<dim>>(const io::CaseSpec&)>;

/// A coupling of several solvers (exchange.hpp), registered in case/scheme_registry.cpp.
struct CouplingInfo {
  io::CouplingSchema schema;  ///< name, the solvers it joins in stepping order, section, reader
  std::string summary;
  CouplingFactory<2> make_2d;
  CouplingFactory<3> make_3d;
};

/// make_2d / make_3d for a coupling template C<dim> constructed from the case.
template <template <int> class C>
CouplingInfo coupling_info(io::CouplingSchema schema, std::string summary) {
  return {std::move(schema), std::move(summary),
          [](const io::CaseSpec& spec) -> std::unique_ptr<Coupling<2>> { return std::make_unique<C<2>>(spec); },
          [](const io::CaseSpec& spec) -> std::unique_ptr<Coupling<3>> { return std::make_unique<C<3>>(spec); }};
}

template <int dim>
using ProbeFactory = std::function<std::unique_ptr<Probe<dim>>(const io::ProbeSpec&, const ProbeSetup&)>;

/// A probe type: its keys and factories, registered in case/probe_registry.cpp.
struct ProbeInfo {
  io::TypeSchema schema;
  ProbeFactory<2> make_2d;
  ProbeFactory<3> make_3d;
};

/// make_2d / make_3d for a probe template P<dim> constructed from (spec, setup).
template <template <int> class P>
ProbeInfo probe_info(io::TypeSchema schema) {
  return {std::move(schema),
          [](const io::ProbeSpec& s, const ProbeSetup& setup) -> std::unique_ptr<Probe<2>> {
            return std::make_unique<P<2>>(s, setup);
          },
          [](const io::ProbeSpec& s, const ProbeSetup& setup) -> std::unique_ptr<Probe<3>> {
            return std::make_unique<P<3>>(s, setup);
          }};
}

}  // namespace ryushi::scheme
