// The scenes without sleeping (see catalogue_types.hpp).
#include "engine/protocol/catalogue_types.hpp"

namespace sandpile::catalogue_detail {

Factory awake_factory(unsigned mask) {
  static constexpr auto factories = table<0u>(std::make_integer_sequence<unsigned, half_masks>{});
  return factories[mask % half_masks];
}

}  // namespace sandpile::catalogue_detail
