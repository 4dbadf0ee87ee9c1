#include "ryushi/case/memory_estimate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "ryushi/structure/static_solid_scheme.hpp"

namespace ryushi::cases {
namespace {

/// Neighbours within re (in units of l0) of a particle with a full neighbourhood.
double neighbours(int dim, double re_over_l0) {
  return dim == 2 ? std::numbers::pi * re_over_l0 * re_over_l0
                  : 4.0 / 3.0 * std::numbers::pi * re_over_l0 * re_over_l0 * re_over_l0;
}

bool runs(const io::CaseSpec& spec, const std::string& solver) {
  return std::find(spec.simulation.solvers.begin(), spec.simulation.solvers.end(), solver) !=
         spec.simulation.solvers.end();
}

bool direct(const std::string& type) { return type == "sparse_lu" || type == "umfpack"; }

}  // namespace

double MemoryBudget::bytes(double particles) const {
  double fill = 0;
  if (direct_bytes_per_particle > 0)
    fill = direct_fill_at_reference * std::pow(std::max(particles, 1.0) / direct_fill_reference, direct_fill_exponent);
  return particles * (bytes_per_particle + fill * direct_bytes_per_particle);
}

double MemoryBudget::max_particles() const {
  if (!(limit_bytes > 0) || bytes(max_particles_total) <= limit_bytes) return max_particles_total;
  double lo = 0, hi = max_particles_total;  // bytes() grows with the count
  for (int k = 0; k < 100 && hi - lo > 1; ++k) {
    const double mid = std::floor((lo + hi) / 2);
    (bytes(mid) <= limit_bytes ? lo : hi) = mid;
  }
  return lo;
}

double machine_memory_bytes() {
  double total = 0;
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  double kib = 0;
  std::string unit;
  while (meminfo >> key >> kib >> unit)
    if (key == "MemTotal:") {
      total = kib * 1024;
      break;
    }
  std::ifstream cgroup("/sys/fs/cgroup/memory.max");
  std::string limit;
  if (cgroup >> limit && limit != "max") {
    try {
      const double bytes = std::stod(limit);
      if (bytes > 0 && (total == 0 || bytes < total)) total = bytes;
    } catch (const std::exception&) {
    }
  }
  return total;
}

MemoryBudget memory_budget(const io::CaseSpec& spec) {
  const int dim = spec.simulation.dimension;
  const auto& m = spec.mps;
  const double search = neighbours(dim, std::max({m.re_number_density, m.re_gradient, m.re_laplacian}));
  const double laplacian = neighbours(dim, m.re_laplacian);
  double bytes = 8.0 * (dim + 3) + 2 * 4 * search;  // base fields, neighbour lists
  double direct_matrix = 0;
  if (runs(spec, "mps_fluid")) bytes += 8.0 * (2 * dim + 4) + 3 * 12 * (laplacian + 1);
  if (runs(spec, "static_solid")) {
    const double block = dim == 2 ? 4 : 7;
    const std::string type = spec.settings<structure::StaticSolidSettings>("static_solid").solver.type;
    const double matrix = 12 * (laplacian + 1) * block * block;
    bytes += 8.0 * (dim == 2 ? 16 : 28) + 13 * laplacian + (direct(type) ? 1 : 3) * matrix;
    if (direct(type)) direct_matrix = matrix;
  }
  MemoryBudget b;
  b.bytes_per_particle = bytes;
  if (direct_matrix > 0) {
    b.direct_bytes_per_particle = direct_matrix;
    b.direct_fill_reference = dim == 2 ? 16000 : 1573;
    b.direct_fill_at_reference = dim == 2 ? 15 : 5.4;
    b.direct_fill_exponent = dim == 2 ? 0.66 : 1.0;
  }
  if (spec.simulation.max_memory_gb) {
    b.limit_bytes = *spec.simulation.max_memory_gb * 1e9;
    b.limit_source = fmt::format("simulation.max_memory = {:g} GB", *spec.simulation.max_memory_gb);
  } else {
    b.limit_bytes = machine_memory_bytes();
    b.limit_source = fmt::format("the machine's memory, {:.3g} GB (simulation.max_memory sets another limit)",
                                 b.limit_bytes / 1e9);
  }
  return b;
}

}  // namespace ryushi::cases
