// Driver of the validation case `operators`: the MPS lattice constants and the error of the MPS
// operators for a smooth field on a lattice. Prints CSV on stdout for validation/operators/run.
//
//   operators_driver constants DIM RE_OVER_L0
//     -> n0,lambda0,neighbours                       (l0 = 1)
//   operators_driver convergence DIM RE_OVER_L0 N
//     -> l0,samples,laplacian,laplacian_solid,gradient
//
// The convergence run puts N^DIM particles at x = (k + 1/2) l0, l0 = L/N, L = 1, as the local
// particles, surrounded by ceil(re/l0) layers of halo lattice so every local neighbourhood is
// complete. The field is f = sin(k x + a) cos(k y + b) [cos(k z + c)], k = 2 pi / L; the
// errors are relative RMS over the local particles: sqrt(sum |op - exact|^2 / sum |exact|^2).
#include <cmath>
#include <cstdio>
#include <exception>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "ryushi/core/error.hpp"
#include "ryushi/kernels/lattice_constants.hpp"
#include "ryushi/neighbors/neighbor_search.hpp"
#include "ryushi/operators/gradient.hpp"
#include "ryushi/operators/laplacian.hpp"

namespace {

using namespace ryushi;

constexpr Real wave = 2 * std::numbers::pi;  // k, for L = 1
constexpr Real phase[3] = {0.3, -0.7, 1.1};

template <int dim>
Real field(const Vec<dim>& x) {
  Real f = std::sin(wave * x[0] + phase[0]);
  for (int a = 1; a < dim; ++a) f *= std::cos(wave * x[a] + phase[a]);
  return f;
}

template <int dim>
Vec<dim> field_gradient(const Vec<dim>& x) {
  Vec<dim> g;
  for (int a = 0; a < dim; ++a) {
    Real p = 1;
    for (int b = 0; b < dim; ++b) {
      const Real s = wave * x[b] + phase[b];
      if (b == 0) p *= a == 0 ? wave * std::cos(s) : std::sin(s);
      else p *= a == b ? -wave * std::sin(s) : std::cos(s);
    }
    g[a] = p;
  }
  return g;
}

template <int dim>
void constants(Real re_over_l0) {
  const auto c = kernels::lattice_constants<dim>(re_over_l0);
  fmt::print("{:.17g},{:.17g},{}\n", c.n0, c.lambda0, c.neighbours);
}

template <int dim>
void convergence(Real re_over_l0, int n) {
  const Real l0 = 1.0 / n;
  const Real re = re_over_l0 * l0;
  const int m = static_cast<int>(std::ceil(re_over_l0));
  const int side = n + 2 * m;
  // Local particles first (cells [0, n)^dim), then the halo layers around them.
  std::vector<Vec<dim>> local, halo;
  const long total = dim == 2 ? long(side) * side : long(side) * side * side;
  for (long p = 0; p < total; ++p) {
    Vec<dim> x;
    bool inside = true;
    long rest = p;
    for (int a = 0; a < dim; ++a) {
      const int k = static_cast<int>(rest % side) - m;
      rest /= side;
      x[a] = (k + 0.5) * l0;
      inside = inside && k >= 0 && k < n;
    }
    (inside ? local : halo).push_back(x);
  }
  const auto n_local = static_cast<Index>(local.size());
  std::vector<Vec<dim>> x = std::move(local);
  x.insert(x.end(), halo.begin(), halo.end());

  neighbors::DomainBox<dim> box;
  box.min = Vec<dim>::Constant(-(m + 1) * l0);
  box.max = Vec<dim>::Constant(1 + (m + 1) * l0);
  neighbors::NeighborList nl;
  neighbors::NeighborSearch<dim>(box, re).build(x, n_local, nl);

  const auto c = kernels::lattice_constants<dim>(re_over_l0, l0);
  std::vector<Real> f(x.size()), lap(n_local), lap_solid(n_local);
  std::vector<Vec<dim>> grad(n_local);
  for (std::size_t i = 0; i < x.size(); ++i) f[i] = field<dim>(x[i]);
  operators::laplacian<dim>(x, f, nl, re, c.n0, c.lambda0, lap);
  operators::laplacian_solid<dim>(x, f, nl, re, c.n0, lap_solid);
  operators::gradient<dim>(x, f, nl, re, c.n0, grad);

  Real e_lap = 0, e_solid = 0, e_grad = 0, norm_lap = 0, norm_grad = 0;
  for (Index i = 0; i < n_local; ++i) {
    const Real exact_lap = -dim * wave * wave * f[i];
    const Vec<dim> exact_grad = field_gradient<dim>(x[i]);
    e_lap += std::pow(lap[i] - exact_lap, 2);
    e_solid += std::pow(lap_solid[i] - exact_lap, 2);
    e_grad += (grad[i] - exact_grad).squaredNorm();
    norm_lap += exact_lap * exact_lap;
    norm_grad += exact_grad.squaredNorm();
  }
  fmt::print("{:.17g},{},{:.17g},{:.17g},{:.17g}\n", l0, n_local, std::sqrt(e_lap / norm_lap),
             std::sqrt(e_solid / norm_lap), std::sqrt(e_grad / norm_grad));
}

int usage() {
  std::fputs(
      "usage: operators_driver constants DIM RE_OVER_L0\n"
      "       operators_driver convergence DIM RE_OVER_L0 N\n",
      stderr);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc < 4) return usage();
    const std::string what = argv[1];
    const int dim = std::stoi(argv[2]);
    const Real re_over_l0 = std::stod(argv[3]);
    if (dim != 2 && dim != 3) return usage();
    if (what == "constants" && argc == 4) {
      dim == 2 ? constants<2>(re_over_l0) : constants<3>(re_over_l0);
    } else if (what == "convergence" && argc == 5) {
      const int n = std::stoi(argv[4]);
      if (n < 1) return usage();
      dim == 2 ? convergence<2>(re_over_l0, n) : convergence<3>(re_over_l0, n);
    } else {
      return usage();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "operators_driver: %s\n", e.what());
    return 1;
  }
  return 0;
}
