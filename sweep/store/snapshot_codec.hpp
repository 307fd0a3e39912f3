// The `snapshots.state` BLOB: a PileSnapshot in a versioned little-endian binary format that
// Python or R can also decode (layout in SCHEMA.md). Doubles keep their exact bit patterns.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "engine/state/pile_snapshot.hpp"

namespace sandpile::store {

// Version 1 also stored a drop axis after time_s, always 0 (grains fall on x = 0); version 2
// leaves it out. Both are read.
inline constexpr std::uint32_t snapshot_format_version = 2;
// The first four bytes of every snapshot BLOB.
inline constexpr std::uint8_t snapshot_magic[4] = {'S', 'P', 'S', 'N'};

// Throws StoreError when the disk arrays disagree in length, or omega_rad_s is neither empty
// nor one per disk: such a snapshot could not be drawn.
std::vector<std::byte> encode_snapshot(const PileSnapshot& snapshot);
// Throws StoreError on a wrong magic, an unknown version, a short or over-long BLOB, and on a
// version-1 drop axis other than 0 (positions in this build are measured from x = 0).
PileSnapshot decode_snapshot(std::span<const std::byte> blob);

}  // namespace sandpile::store
