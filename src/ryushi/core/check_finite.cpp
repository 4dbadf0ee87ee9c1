#include "ryushi/core/check_finite.hpp"

#include <fmt/format.h>

#include <cmath>

namespace ryushi {

template <int dim>
void check_finite(const ParticleStore<dim>& particles, const std::string& when) {
  const Index n = particles.local_count();
  for (const FieldArray* f : particles.fields()) {
    if (f->scalar_type() != ScalarType::float64) continue;
    const auto* v = static_cast<const double*>(f->data());
    const int c = f->components();
    for (Index i = 0; i < n; ++i) {
      for (int k = 0; k < c; ++k) {
        if (std::isfinite(v[static_cast<std::size_t>(i) * c + k])) continue;
        const auto& x = particles.template get<field::Position>()[i];
        std::string where;
        for (int a = 0; a < dim; ++a) where += fmt::format("{}{:.6g}", a ? ", " : "", x[a]);
        throw NumericalError(fmt::format(
            "non-finite value {} in field '{}' at particle {} (id {}, position ({})){}",
            v[static_cast<std::size_t>(i) * c + k], f->label(), i,
            particles.template get<field::Id>()[i], where, when.empty() ? "" : " " + when));
      }
    }
  }
}

template void check_finite<2>(const ParticleStore<2>&, const std::string&);
template void check_finite<3>(const ParticleStore<3>&, const std::string&);

}  // namespace ryushi
