#include "support/model_problems.hpp"

#include <cmath>
#include <numbers>
#include <vector>

namespace ryushi::linsolve {
namespace {

using Triplet = Eigen::Triplet<Real, int>;

SparseMatrix from_triplets(int n, const std::vector<Triplet>& t) {
  SparseMatrix A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  A.makeCompressed();
  return A;
}

}  // namespace

SparseMatrix poisson_2d(int n) {
  const Real h = 1.0 / (n + 1), s = 1 / (h * h);
  std::vector<Triplet> t;
  t.reserve(5 * static_cast<std::size_t>(n) * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int k = i + n * j;
      t.emplace_back(k, k, 4 * s);
      if (i > 0) t.emplace_back(k, k - 1, -s);
      if (i < n - 1) t.emplace_back(k, k + 1, -s);
      if (j > 0) t.emplace_back(k, k - n, -s);
      if (j < n - 1) t.emplace_back(k, k + n, -s);
    }
  return from_triplets(n * n, t);
}

Real poisson_2d_min_eigenvalue(int n) {
  const Real h = 1.0 / (n + 1), sn = std::sin(std::numbers::pi * h / 2);
  return 8 / (h * h) * sn * sn;
}

SparseMatrix neumann_poisson_2d(int n) {
  std::vector<Triplet> t;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int k = i + n * j;
      const auto link = [&](bool inside, int other) {
        if (!inside) return;
        t.emplace_back(k, k, 1.0);
        t.emplace_back(k, other, -1.0);
      };
      link(i > 0, k - 1);
      link(i < n - 1, k + 1);
      link(j > 0, k - n);
      link(j < n - 1, k + n);
    }
  return from_triplets(n * n, t);
}

SparseMatrix convection_diffusion_2d(int n, Real a, Real b) {
  const Real h = 1.0 / (n + 1), s = 1 / (h * h), c = 1 / (2 * h);
  std::vector<Triplet> t;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int k = i + n * j;
      t.emplace_back(k, k, 4 * s);
      if (i > 0) t.emplace_back(k, k - 1, -s - a * c);
      if (i < n - 1) t.emplace_back(k, k + 1, -s + a * c);
      if (j > 0) t.emplace_back(k, k - n, -s - b * c);
      if (j < n - 1) t.emplace_back(k, k + n, -s + b * c);
    }
  return from_triplets(n * n, t);
}

SparseMatrix urd_block_2d(int nx, int ny, Real mu, Real lambda) {
  enum { U = 0, V = 1, R = 2, D = 3 };
  std::vector<Triplet> t;
  const auto node = [&](int i, int j) { return i + nx * j; };
  const auto inside = [&](int i, int j) { return i >= 0 && i < nx && j >= 0 && j < ny; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int k = node(i, j);
      const auto row = [&](int c) { return 4 * k + c; };
      // Laplacian of u and v.
      for (int c : {U, V}) {
        t.emplace_back(row(c), row(c), -8 * mu);
        const int di[4] = {-1, 1, 0, 0}, dj[4] = {0, 0, -1, 1};
        for (int e = 0; e < 4; ++e)
          if (inside(i + di[e], j + dj[e]))
            t.emplace_back(row(c), 4 * node(i + di[e], j + dj[e]) + c, 2 * mu);
      }
      // Central differences: d/dx phi ~ (phi_i+1 - phi_i-1)/2.
      const auto dx = [&](int r, int c, Real f) {
        if (inside(i + 1, j)) t.emplace_back(r, 4 * node(i + 1, j) + c, f / 2);
        if (inside(i - 1, j)) t.emplace_back(r, 4 * node(i - 1, j) + c, -f / 2);
      };
      const auto dy = [&](int r, int c, Real f) {
        if (inside(i, j + 1)) t.emplace_back(r, 4 * node(i, j + 1) + c, f / 2);
        if (inside(i, j - 1)) t.emplace_back(r, 4 * node(i, j - 1) + c, -f / 2);
      };
      dy(row(U), R, mu);
      dx(row(U), D, lambda);
      dx(row(V), R, -mu);
      dy(row(V), D, lambda);
      t.emplace_back(row(R), row(R), 1.0);
      dx(row(R), V, -1.0);
      dy(row(R), U, 1.0);
      t.emplace_back(row(D), row(D), 1.0);
      dx(row(D), U, -1.0);
      dy(row(D), V, -1.0);
    }
  return from_triplets(4 * nx * ny, t);
}

SparseMatrix urd_mps_cantilever_2d(int nx, int ny, Real mu, Real lambda, int clamped_columns) {
  enum { U = 0, V = 1, R = 2, D = 3 };
  constexpr int d = 2;
  const Real re = 2.1;
  const auto weight = [&](Real r) { return re / r - 1; };
  std::vector<Eigen::Vector2i> offsets;
  Real n0 = 0;
  for (int oy = -2; oy <= 2; ++oy)
    for (int ox = -2; ox <= 2; ++ox) {
      const Real r = std::hypot(ox, oy);
      if ((ox != 0 || oy != 0) && r < re) {
        offsets.emplace_back(ox, oy);
        n0 += weight(r);
      }
    }
  std::vector<Triplet> t;
  t.reserve(static_cast<std::size_t>(nx) * ny * 4 * 40);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int k = i + nx * j;
      const auto col = [](int node, int c) { return 4 * node + c; };
      if (i < clamped_columns) {
        for (int c : {U, V, R, D}) t.emplace_back(col(k, c), col(k, c), 1.0);
        continue;
      }
      Real ni = 0;
      for (const auto& o : offsets)
        if (i + o.x() >= 0 && i + o.x() < nx && j + o.y() >= 0 && j + o.y() < ny)
          ni += weight(std::hypot(o.x(), o.y()));
      t.emplace_back(col(k, R), col(k, R), 1.0);
      t.emplace_back(col(k, D), col(k, D), 1.0);
      for (const auto& o : offsets) {
        const int ii = i + o.x(), jj = j + o.y();
        if (ii < 0 || ii >= nx || jj < 0 || jj >= ny) continue;
        const int m = ii + nx * jj;
        const Real r = std::hypot(o.x(), o.y()), w = weight(r);
        const Eigen::Vector2d tv(o.x() / r, o.y() / r), sv(-tv.y(), tv.x());
        // (10): R_i - d/n_i sum ((u_j - u_i).s)/r w = 0, D_i likewise with t.
        const Real fr = d / ni * w / r;
        for (int c : {U, V}) {
          t.emplace_back(col(k, R), col(m, c), -fr * sv[c]);
          t.emplace_back(col(k, R), col(k, c), fr * sv[c]);
          t.emplace_back(col(k, D), col(m, c), -fr * tv[c]);
          t.emplace_back(col(k, D), col(k, c), fr * tv[c]);
        }
        // (11): sum [2 mu (u_j - u_i)/r^2 - mu (R_i+R_j)/2 s_c / r
        //            + lambda (D_i+D_j)/2 t_c / r] 2d/n0 w = -f_c
        const Real fm = 2.0 * d / n0 * w;
        for (int c : {U, V}) {
          t.emplace_back(col(k, c), col(m, c), fm * 2 * mu / (r * r));
          t.emplace_back(col(k, c), col(k, c), -fm * 2 * mu / (r * r));
          for (int node : {k, m}) {
            t.emplace_back(col(k, c), col(node, R), -fm * mu * sv[c] / (2 * r));
            t.emplace_back(col(k, c), col(node, D), fm * lambda * tv[c] / (2 * r));
          }
        }
      }
    }
  return from_triplets(4 * nx * ny, t);
}

Vector urd_mps_gravity_2d(int nx, int ny, Real g, int clamped_columns) {
  Vector b = Vector::Zero(4 * nx * ny);
  for (int j = 0; j < ny; ++j)
    for (int i = clamped_columns; i < nx; ++i) b[4 * (i + nx * j) + 1] = g;  // -f_y = g for f = (0, -g)
  return b;
}

}  // namespace ryushi::linsolve
