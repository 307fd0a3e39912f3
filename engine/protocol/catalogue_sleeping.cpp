// The scenes with sleeping (see catalogue_types.hpp).
#include "engine/protocol/catalogue_types.hpp"

namespace sandpile::catalogue_detail {

Factory sleeping_factory(unsigned mask) {
  static constexpr auto factories =
      table<half_masks>(std::make_integer_sequence<unsigned, half_masks>{});
  return factories[mask % half_masks];
}

}  // namespace sandpile::catalogue_detail
