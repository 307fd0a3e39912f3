// SHA-256 through OpenSSL's EVP interface (libssl-dev): a maintained implementation instead of
// our own; FIPS 180-4 fixes the digest, so run ids do not depend on which library computes it.
#include "sweep/study/sha256.hpp"

#include <fmt/format.h>
#include <openssl/evp.h>

#include <memory>
#include <stdexcept>

namespace sandpile::sweep {

std::array<std::uint8_t, 32> sha256(std::string_view bytes) {
  const std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> context(EVP_MD_CTX_new(),
                                                                        &EVP_MD_CTX_free);
  std::array<std::uint8_t, 32> digest{};
  unsigned int length = 0;
  if (!context || EVP_DigestInit_ex(context.get(), EVP_sha256(), nullptr) != 1 ||
      EVP_DigestUpdate(context.get(), bytes.data(), bytes.size()) != 1 ||
      EVP_DigestFinal_ex(context.get(), digest.data(), &length) != 1 || length != digest.size()) {
    throw std::runtime_error("SHA-256 through OpenSSL EVP failed");
  }
  return digest;
}

std::string sha256_hex(std::string_view bytes) {
  std::string hex;
  hex.reserve(64);
  for (const std::uint8_t b : sha256(bytes)) hex += fmt::format("{:02x}", b);
  return hex;
}

}  // namespace sandpile::sweep
