#pragma once
// ParticleBatch<dim>: particles made by a generator or read from a file, appended to a store in
// one step (so a generator that throws leaves the store unchanged), and the GenerationReport
// that says what was added.
#include <array>
#include <limits>
#include <string>
#include <optional>
#include <vector>

#include "ryushi/core/error.hpp"
#include "ryushi/core/kind.hpp"
#include "ryushi/core/particle_store.hpp"

namespace ryushi::geometry {

/// A batch grew past its limit (ParticleBatch::limit): the case makes more particles than its
/// memory allows; the body generator adds which body and key.
class ParticleLimitError : public InputError {
 public:
  using InputError::InputError;
};

template <int dim>
struct ParticleBatch {
  std::vector<Vec<dim>> positions;
  std::vector<Kind> kinds;
  std::vector<Real> spacings;  ///< field::Spacing of each particle (l0 of its arrangement)
  /// field::BoundaryNormal and field::BoundaryPlace of each particle; empty when the
  /// arrangement does not know its boundary (a lattice, a CSV file).
  std::vector<Vec<dim>> normals;
  std::vector<std::uint8_t> places;
  std::size_t limit = std::numeric_limits<std::size_t>::max();  ///< the most particles it may hold
  std::size_t size() const { return positions.size(); }
  void push_back(const Vec<dim>& x, Kind k, Real spacing) {
    if (positions.size() >= limit) throw ParticleLimitError("more than " + std::to_string(limit) + " particles");
    positions.push_back(x);
    kinds.push_back(k);
    spacings.push_back(spacing);
  }
  /// A particle of an arrangement that knows its boundary (field::BoundaryNormal, BoundaryPlace).
  void push_back(const Vec<dim>& x, Kind k, Real spacing, const Vec<dim>& normal, std::uint8_t place) {
    push_back(x, k, spacing);
    normals.push_back(normal);
    places.push_back(place);
  }
  bool knows_boundary() const { return !places.empty(); }
};

/// What one body added to a store: particles [first, first + total()).
struct GenerationReport {
  std::array<Index, kind_count> counts{};
  Index first = 0;
  /// The body's particle spacing; for a line, the spacing actually used (adjusted so that the
  /// row fits the segment exactly). CSV bodies: the default for rows without a spacing column.
  Real spacing = 0;
  Index count(Kind k) const { return counts[static_cast<std::size_t>(k)]; }
  Index total() const {
    Index n = 0;
    for (Index c : counts) n += c;
    return n;
  }
};

/// Append `batch` as local particles of body `body_id`. Always writes field::Spacing (added to
/// the store if absent); field::BoundaryNormal and BoundaryPlace when the batch knows its
/// boundary or the store has them (unknown for a batch that does not); writes field::Velocity = `velocity` when given (added if absent).
template <int dim>
GenerationReport append_batch(const ParticleBatch<dim>& batch, int body_id,
                              const std::optional<Vec<dim>>& velocity, ParticleStore<dim>& store) {
  GenerationReport report;
  report.first = store.local_count();
  if (store.halo_count() != 0) throw Error("geometry: cannot add particles while the store has a halo");
  const Index n = static_cast<Index>(batch.size());
  store.template add<field::Spacing>();
  if (velocity) store.template add<field::Velocity>();
  store.resize(report.first + n);
  auto& x = store.template get<field::Position>();
  auto& kind = store.template get<field::ParticleKind>();
  auto& body = store.template get<field::Body>();
  auto& spacing = store.template get<field::Spacing>();
  for (Index p = 0; p < n; ++p) {
    const Index i = report.first + p;
    x[i] = batch.positions[static_cast<std::size_t>(p)];
    kind[i] = batch.kinds[static_cast<std::size_t>(p)];
    body[i] = body_id;
    spacing[i] = batch.spacings[static_cast<std::size_t>(p)];
    ++report.counts[static_cast<std::size_t>(kind[i])];
  }
  if (batch.knows_boundary() || store.template has<field::BoundaryPlace>()) {
    auto& normal = store.template add<field::BoundaryNormal>();
    auto& place = store.template add<field::BoundaryPlace>();
    for (Index p = 0; p < n; ++p) {
      const auto k = static_cast<std::size_t>(p);
      normal[report.first + p] = batch.knows_boundary() ? batch.normals[k] : Vec<dim>::Zero();
      place[report.first + p] = batch.knows_boundary() ? batch.places[k] : field::boundary_place::unknown;
    }
  }
  if (velocity) {
    auto& v = store.template get<field::Velocity>();
    for (Index p = 0; p < n; ++p) v[report.first + p] = *velocity;
  }
  return report;
}

}  // namespace ryushi::geometry
