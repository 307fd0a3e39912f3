// SHA-256 (FIPS 180-4), computed by OpenSSL: run ids must be stable across machines,
// compilers and library versions, so they cannot rest on std::hash or a build-time choice.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace sandpile::sweep {

std::array<std::uint8_t, 32> sha256(std::string_view bytes);
// Lower-case hex of the digest.
std::string sha256_hex(std::string_view bytes);

}  // namespace sandpile::sweep
