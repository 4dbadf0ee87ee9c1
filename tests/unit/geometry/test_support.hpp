#pragma once
// Helpers shared by the geometry tests.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <string>

#include "ryushi/core/error.hpp"
#include "ryushi/core/particle_store.hpp"
#include "ryushi/io/case_spec.hpp"

namespace ryushi::geometry::test {

/// The message of the InputError `f` throws (fails the test if it throws nothing else).
template <class F>
std::string input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError thrown";
  return {};
}

inline io::BodySpec body(const std::string& name, Kind kind, io::ShapeSpec shape) {
  io::BodySpec b;
  b.name = name;
  b.kind = kind;
  b.shape = std::move(shape);
  b.source = {"case.toml", 7, "bodies." + name};
  return b;
}

/// Lattice index of a coordinate on the lattice l0 (k + offset), checking it is on it.
inline long lattice_index(Real x, Real l0, Real offset) {
  const Real k = x / l0 - offset;
  const long r = std::lround(k);
  EXPECT_NEAR(k, static_cast<Real>(r), 1e-9) << "x = " << x << " is off the lattice";
  return r;
}

/// Lattice indices of every local particle; fails on duplicates.
template <int dim>
std::set<std::array<long, dim>> lattice_set(const ParticleStore<dim>& s, Real l0, Real offset, Index from = 0,
                                            Index to = -1) {
  std::set<std::array<long, dim>> out;
  if (to < 0) to = s.local_count();
  const auto& x = s.template get<field::Position>();
  for (Index i = from; i < to; ++i) {
    std::array<long, dim> k;
    for (int a = 0; a < dim; ++a) k[static_cast<std::size_t>(a)] = lattice_index(x[i][a], l0, offset);
    EXPECT_TRUE(out.insert(k).second) << "duplicate particle " << i;
  }
  return out;
}

}  // namespace ryushi::geometry::test
