#include "ryushi/core/particle_store.hpp"

namespace ryushi {
template class ParticleStore<2>;
template class ParticleStore<3>;
}  // namespace ryushi
