#pragma once
// How many particles a case may make before it needs more memory than it may use: the limit
// (simulation.max_memory, GB, else the machine's memory: /proc/meminfo's MemTotal, or the
// cgroup's memory.max where lower) over an estimate of the bytes one particle costs the case's
// solvers:
//   store      its fields (position, kind, body, id, spacing; the fluid's velocity, pressure,
//              number density, flags; the solid's displacement, rotation, divergence, strain,
//              stress, deformed position), 8 bytes a component;
//   neighbours 4 bytes an entry, N(re) = pi re^2 / l0^2 (2D) or 4/3 pi re^3 / l0^3 (3D) entries
//              at the search radius, twice (the list and the one being built);
//   fluid      the pressure matrix, N(re_laplacian) + 1 entries of 12 bytes, three times (the
//              matrix and its preconditioner);
//   solid      its bonds (13 bytes each) and its u-R-D matrix, (N + 1) blocks of 4 x 4 (2D) or
//              7 x 7 (3D) entries of 12 bytes, three times with an iterative solver; with a
//              direct one (sparse_lu, umfpack) the matrix once plus its LU factors, whose fill
//              per particle grows with the count n: F = 15 (n / 16000)^0.66 matrices in 2D,
//              5.4 (n / 1573)^1 in 3D (fitted to the peaks measured with sparse_lu, re = 4 l0
//              in 2D and 3 l0 in 3D: 147 kB a particle at 16k and 369 kB at 64k particles in
//              2D, 363 kB at 1573 in 3D).
// Measured peaks against the estimate (this machine): 3D fluid 9.9 / 9.5 kB a particle at 64k
// / 125k particles (estimate 12); 2D solid with bicgstab_ilut 41 kB at 16k (estimate 31). It
// refuses a case that would run the machine out of memory before any of that memory is taken,
// naming the key that drives it.
#include <string>

#include "ryushi/io/case_spec.hpp"

namespace ryushi::cases {

struct MemoryBudget {
  double limit_bytes = 0;
  std::string limit_source;       ///< "simulation.max_memory = 8 GB" or "the machine's memory (24 GB)"
  double bytes_per_particle = 0;       ///< what grows linearly with the count
  double direct_bytes_per_particle = 0;  ///< a direct solver's matrix, filled F(n) times
  double direct_fill_reference = 1, direct_fill_at_reference = 0, direct_fill_exponent = 0;
  /// The estimate for `particles` particles.
  double bytes(double particles) const;
  /// The most particles the case may make within limit_bytes, and at most
  /// max_particles_total (particle indices are 32-bit).
  double max_particles() const;
};

inline constexpr double max_particles_total = 1.0e9;

/// The machine's memory in bytes (MemTotal, or the cgroup's limit where lower); 0 if unknown.
double machine_memory_bytes();

MemoryBudget memory_budget(const io::CaseSpec& spec);

}  // namespace ryushi::cases
