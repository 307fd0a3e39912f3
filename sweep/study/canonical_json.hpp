// The canonical text of a parameter set: the run id hashes it, so two tables that say the same
// thing (keys in any order, 4 or 4.0) must give the same bytes, and different ones never do.
// Written by hand, unlike the other JSON outputs (nlohmann-json, sweep/store/json_dump.hpp):
// its number form (shortest round trip, -0 as 0, integers beyond 2^53 in full) and key order
// are part of every run id, and a general JSON library promises neither across its versions.
#pragma once

#include <toml++/toml.h>

#include <cstdint>
#include <string>
#include <string_view>

#include "sweep/store/json_string.hpp"

namespace sandpile::sweep {

// JSON with the keys of every table sorted (byte order) and no whitespace. Numbers: floats
// and integers of magnitude ≤ 2^53 as the shortest decimal that reads back as the same double
// (so 4, 4.0 and 4e0 agree); larger integers (seeds) in full, since a double would merge them.
std::string canonical_json(const toml::node& node);

std::string json_number(double x);  // shortest round trip; -0 as 0; throws for NaN and ±inf
std::string json_integer(std::int64_t i);
using store::json_string;

// A value as a person reads it in a label: strings bare, everything else as canonical JSON.
std::string display_value(const toml::node& node);

}  // namespace sandpile::sweep
