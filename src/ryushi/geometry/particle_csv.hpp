#pragma once
// Particles from (and to) a CSV file, for arrangements generated elsewhere.
//
// Format: '#' lines and blank lines are skipped; the first other line is a header naming the
// columns, in any order:
//   x, y[, z]   position (m); z exactly in 3D cases (a z column in 2D is a dimension error)
//   kind        fluid | wall | dummy | solid | thin_wall; a fluid, solid or thin_wall row takes the
//               body's material and must be of the body's kind; wall and dummy rows fit any body
//   body        optional integer; checked to be an integer, otherwise ignored: the body whose
//               csv_file names the file owns all its rows (body id = that body's index)
//   spacing     optional, > 0 (m): the particle's l0 in field::Spacing; default: the body's
// Every error names the file and line: "particles.csv:17: expected 5 columns, got 4".
#include <optional>
#include <string>

#include "ryushi/core/particle_store.hpp"
#include "ryushi/geometry/particle_batch.hpp"

namespace ryushi::geometry {

/// Whether a row of kind `row` fits a body of kind `body`: the same kind, or a wall or dummy
/// row (they take no material).
bool kind_fits_body(Kind row, Kind body);

/// Read every row of `path`; rows without a spacing column get `default_spacing`.
/// Throws InputError "PATH:LINE: ..." on any malformed row, and on a row whose kind does not
/// fit `body_kind` (kind_fits_body) when given.
template <int dim>
ParticleBatch<dim> read_particle_csv(const std::string& path, Real default_spacing,
                                     std::optional<Kind> body_kind = std::nullopt);

/// Write the local particles of `store` as x, y[, z], kind, body[, spacing] (spacing when the
/// store has field::Spacing), numbers in shortest round-trip form. Throws Error if it cannot.
template <int dim>
void write_particle_csv(const std::string& path, const ParticleStore<dim>& store);

extern template ParticleBatch<2> read_particle_csv<2>(const std::string&, Real, std::optional<Kind>);
extern template ParticleBatch<3> read_particle_csv<3>(const std::string&, Real, std::optional<Kind>);
extern template void write_particle_csv<2>(const std::string&, const ParticleStore<2>&);
extern template void write_particle_csv<3>(const std::string&, const ParticleStore<3>&);

}  // namespace ryushi::geometry
