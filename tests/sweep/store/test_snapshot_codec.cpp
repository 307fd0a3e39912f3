// The snapshot BLOB: exact round trips, the documented byte layout, BLOBs of the older format,
// and refusal of bad BLOBs.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include "store_test_support.hpp"
#include "sweep/store/snapshot_codec.hpp"
#include "sweep/store/store_error.hpp"

namespace sandpile::store {
namespace {

std::vector<std::uint64_t> bits(const std::vector<double>& values) {
  std::vector<std::uint64_t> out;
  for (const double v : values) out.push_back(std::bit_cast<std::uint64_t>(v));
  return out;
}

std::uint64_t bits(double value) {
  return std::bit_cast<std::uint64_t>(value);
}

void expect_identical(const PileSnapshot& a, const PileSnapshot& b) {
  EXPECT_EQ(a.drop, b.drop);
  EXPECT_EQ(bits(a.time_s), bits(b.time_s));
  EXPECT_EQ(bits(a.x_m), bits(b.x_m));
  EXPECT_EQ(bits(a.y_m), bits(b.y_m));
  EXPECT_EQ(bits(a.radius_m), bits(b.radius_m));
  EXPECT_EQ(bits(a.vx_m_s), bits(b.vx_m_s));
  EXPECT_EQ(bits(a.vy_m_s), bits(b.vy_m_s));
  EXPECT_EQ(a.grain, b.grain);
  EXPECT_EQ(bits(a.omega_rad_s), bits(b.omega_rad_s));
  EXPECT_EQ(bits(a.platform_x_m), bits(b.platform_x_m));
  EXPECT_EQ(bits(a.platform_y_m), bits(b.platform_y_m));
  EXPECT_EQ(bits(a.platform_radius_m), bits(b.platform_radius_m));
  ASSERT_EQ(a.platform_left_m.has_value(), b.platform_left_m.has_value());
  if (a.platform_left_m) {
    EXPECT_EQ(bits(*a.platform_left_m), bits(*b.platform_left_m));
  }
  ASSERT_EQ(a.platform_right_m.has_value(), b.platform_right_m.has_value());
  if (a.platform_right_m) {
    EXPECT_EQ(bits(*a.platform_right_m), bits(*b.platform_right_m));
  }
  ASSERT_EQ(a.slope_lines.size(), b.slope_lines.size());
  for (std::size_t i = 0; i < a.slope_lines.size(); ++i) {
    EXPECT_EQ(bits(a.slope_lines[i].x_from_m), bits(b.slope_lines[i].x_from_m));
    EXPECT_EQ(bits(a.slope_lines[i].x_to_m), bits(b.slope_lines[i].x_to_m));
    EXPECT_EQ(bits(a.slope_lines[i].y_from_m), bits(b.slope_lines[i].y_from_m));
    EXPECT_EQ(bits(a.slope_lines[i].y_to_m), bits(b.slope_lines[i].y_to_m));
  }
}

TEST(SnapshotCodec, RoundTripKeepsEveryBit) {
  PileSnapshot snapshot = testing::sample_snapshot(42, 17);
  snapshot.vx_m_s[3] = std::numeric_limits<double>::quiet_NaN();
  snapshot.vy_m_s[4] = -std::numeric_limits<double>::infinity();
  snapshot.y_m[5] = std::numeric_limits<double>::denorm_min();
  snapshot.grain[6] = std::numeric_limits<std::int32_t>::min();
  expect_identical(decode_snapshot(encode_snapshot(snapshot)), snapshot);
}

TEST(SnapshotCodec, RoundTripOfOptionalParts) {
  PileSnapshot snapshot = testing::sample_snapshot(7, 4);
  snapshot.omega_rad_s.clear();  // a scene without rotation
  snapshot.platform_left_m = -0.25;
  snapshot.platform_right_m.reset();
  snapshot.slope_lines.clear();
  expect_identical(decode_snapshot(encode_snapshot(snapshot)), snapshot);
  expect_identical(decode_snapshot(encode_snapshot(PileSnapshot{})), PileSnapshot{});
}

// The one-disk snapshot the layout tests write out by hand.
PileSnapshot one_disk_snapshot() {
  PileSnapshot s;
  s.drop = 0x0102030405060708;
  s.time_s = 1.0;
  s.x_m = {0.5};
  s.y_m = {0.25};
  s.radius_m = {0.125};
  s.vx_m_s = {4.0};
  s.vy_m_s = {8.0};
  s.grain = {-2};
  s.platform_left_m = 3.0;
  s.slope_lines = {{1.0, 2.0, 3.0, 4.0}};
  return s;
}

// The layout SCHEMA.md documents for that snapshot, byte by byte. Version 1 (stores written
// before version 2) has a drop axis after time_s.
std::vector<std::byte> documented_layout(std::uint32_t version, double drop_axis_x_m = 0) {
  std::vector<std::byte> out;
  const auto put = [&](std::uint64_t value, int size) {
    for (int i = 0; i < size; ++i) out.push_back(static_cast<std::byte>(value >> (8 * i)));
  };
  const auto f64 = [&](double v) { put(std::bit_cast<std::uint64_t>(v), 8); };
  for (const char c : {'S', 'P', 'S', 'N'}) out.push_back(static_cast<std::byte>(c));
  put(version, 4);
  put(0x0102030405060708, 8);  // drop
  f64(1.0);                    // time_s
  if (version == 1) f64(drop_axis_x_m);
  put(1, 8);  // disks
  for (const double v : {0.5, 0.25, 0.125, 4.0, 8.0}) f64(v);
  put(static_cast<std::uint32_t>(-2), 4);  // grain
  put(0, 8);                               // omega count
  put(0, 8);                               // platform disks
  out.push_back(std::byte{0x01});          // flags: left present
  f64(3.0);
  put(1, 8);  // slope lines
  for (const double v : {1.0, 2.0, 3.0, 4.0}) f64(v);
  return out;
}

TEST(SnapshotCodec, LayoutIsTheDocumentedLittleEndianFormat) {
  const std::vector<std::byte> blob = encode_snapshot(one_disk_snapshot());
  const std::vector<std::byte> expected = documented_layout(snapshot_format_version);
  ASSERT_EQ(blob.size(), expected.size());
  EXPECT_EQ(std::memcmp(blob.data(), expected.data(), blob.size()), 0);
  EXPECT_EQ(static_cast<std::uint8_t>(blob[4]), 2);     // format version
  EXPECT_EQ(static_cast<std::uint8_t>(blob[8]), 0x08);  // least significant byte first
}

TEST(SnapshotCodec, VersionOneBlobsOfOlderStoresStillDecode) {
  expect_identical(decode_snapshot(documented_layout(1)), one_disk_snapshot());
  expect_identical(decode_snapshot(documented_layout(1, -0.0)), one_disk_snapshot());
}

TEST(SnapshotCodec, VersionOneWithTheDropAxisElsewhereIsRefused) {
  // Every version-1 BLOB sandpile wrote has the axis at 0; another one was not drawn from x = 0.
  EXPECT_THROW(decode_snapshot(documented_layout(1, 0.002)), StoreError);
}

TEST(SnapshotCodec, EveryTruncationIsRefused) {
  const std::vector<std::byte> blob = encode_snapshot(testing::sample_snapshot(3, 2));
  for (std::size_t size = 0; size < blob.size(); ++size) {
    EXPECT_THROW(decode_snapshot(std::span(blob).first(size)), StoreError) << size << " bytes";
  }
}

TEST(SnapshotCodec, TrailingBytesWrongMagicAndUnknownVersionAreRefused) {
  std::vector<std::byte> blob = encode_snapshot(testing::sample_snapshot(3, 2));
  auto longer = blob;
  longer.push_back(std::byte{0});
  EXPECT_THROW(decode_snapshot(longer), StoreError);
  auto magic = blob;
  magic[0] = std::byte{'X'};
  EXPECT_THROW(decode_snapshot(magic), StoreError);
  auto version = blob;
  version[4] = std::byte{3};
  EXPECT_THROW(decode_snapshot(version), StoreError);
}

TEST(SnapshotCodec, HugeCountIsRefusedBeforeAllocating) {
  std::vector<std::byte> blob = encode_snapshot(PileSnapshot{});
  // The disk count sits at offset 24; claim 2^62 disks in a BLOB of a few dozen bytes.
  for (int i = 0; i < 8; ++i) blob[24 + i] = std::byte{0};
  blob[31] = std::byte{0x40};
  EXPECT_THROW(decode_snapshot(blob), StoreError);
}

TEST(SnapshotCodec, InconsistentArraysAreRefusedOnEncode) {
  PileSnapshot snapshot = testing::sample_snapshot(1, 3);
  snapshot.grain.pop_back();
  EXPECT_THROW(encode_snapshot(snapshot), StoreError);
  snapshot = testing::sample_snapshot(1, 3);
  snapshot.omega_rad_s.pop_back();
  EXPECT_THROW(encode_snapshot(snapshot), StoreError);
  snapshot = testing::sample_snapshot(1, 3);
  snapshot.platform_radius_m.pop_back();
  EXPECT_THROW(encode_snapshot(snapshot), StoreError);
}

}  // namespace
}  // namespace sandpile::store
