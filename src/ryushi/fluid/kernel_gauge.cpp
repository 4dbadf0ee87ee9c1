#include "ryushi/fluid/kernel_gauge.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ryushi/kernels/wendland.hpp"

namespace ryushi::fluid {
namespace {

Real kernel_sum(const std::vector<GaugeParticle>& near, Real radius, Real z) {
  Real sum = 0;
  const Real r2 = radius * radius;
  for (const auto& p : near) {
    const Real dz = p.height - z;
    const Real d2 = p.horizontal2 + dz * dz;
    if (d2 < r2) sum += kernels::wendland_c2(std::sqrt(d2) / radius);
  }
  return sum;
}

}  // namespace

double kernel_surface_height(const std::vector<GaugeParticle>& near, Real radius, Real step) {
  if (near.empty()) return std::numeric_limits<double>::quiet_NaN();
  Real top = -std::numeric_limits<Real>::infinity();
  Real bottom = std::numeric_limits<Real>::infinity();
  for (const auto& p : near) {
    top = std::max(top, p.height);
    bottom = std::min(bottom, p.height);
  }
  // S on the grid z_k = top + R - k step, down to the lowest particle.
  std::vector<Real> z, s;
  for (Real zk = top + radius; zk >= bottom - 1e-12 * radius; zk -= step) {
    z.push_back(zk);
    s.push_back(kernel_sum(near, radius, zk));
  }
  Real inside = 0, largest = 0;
  int count = 0;
  for (std::size_t k = 0; k < z.size(); ++k) {
    largest = std::max(largest, s[k]);
    if (z[k] >= bottom + radius && z[k] <= top - radius) {
      inside += s[k];
      ++count;
    }
  }
  const Real half = 0.5 * (count > 0 ? inside / count : largest);
  // The first grid point from above at or past the half level (there is one: the mean of a
  // subset of the samples is at most their largest); S(z_0) = 0 < half.
  std::size_t k = 1;
  while (k < s.size() && s[k] < half) ++k;
  if (k >= s.size()) return std::numeric_limits<double>::quiet_NaN();  // unreachable: S_ref > 0
  Real above = z[k - 1], below = z[k];
  for (int it = 0; it < 50 && above - below > 1e-9 * step; ++it) {
    const Real mid = 0.5 * (above + below);
    (kernel_sum(near, radius, mid) < half ? above : below) = mid;
  }
  return 0.5 * (above + below);
}

}  // namespace ryushi::fluid
