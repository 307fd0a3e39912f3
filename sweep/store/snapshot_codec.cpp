// Encoder and decoder of the snapshot BLOB, byte by byte so the format is the same on any host.
#include "sweep/store/snapshot_codec.hpp"

#include <fmt/format.h>

#include <bit>
#include <initializer_list>
#include <string_view>
#include <type_traits>
#include <utility>

#include "sweep/store/store_error.hpp"

namespace sandpile::store {

namespace {

constexpr std::uint8_t has_left = 1u << 0;
constexpr std::uint8_t has_right = 1u << 1;

[[noreturn]] void fail(std::string_view what) {
  throw StoreError(fmt::format("snapshot BLOB: {}", what));
}

class Writer {
 public:
  void u8(std::uint8_t value) { bytes_.push_back(std::byte{value}); }
  void u32(std::uint32_t value) { little_endian(value, 4); }
  void u64(std::uint64_t value) { little_endian(value, 8); }
  void i32(std::int32_t value) { u32(static_cast<std::uint32_t>(value)); }
  void i64(std::int64_t value) { u64(static_cast<std::uint64_t>(value)); }
  void f64(double value) { u64(std::bit_cast<std::uint64_t>(value)); }
  template <typename T>
  void array(const std::vector<T>& values) {
    for (const T value : values) {
      if constexpr (std::is_same_v<T, double>) {
        f64(value);
      } else {
        i32(value);
      }
    }
  }
  std::vector<std::byte> take() { return std::move(bytes_); }

 private:
  void little_endian(std::uint64_t value, int size) {
    for (int i = 0; i < size; ++i) bytes_.push_back(std::byte((value >> (8 * i)) & 0xFFu));
  }
  std::vector<std::byte> bytes_;
};

class Reader {
 public:
  explicit Reader(std::span<const std::byte> bytes) : bytes_(bytes) {}
  std::uint8_t u8() { return static_cast<std::uint8_t>(take(1)[0]); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(little_endian(4)); }
  std::uint64_t u64() { return little_endian(8); }
  std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
  std::int64_t i64() { return static_cast<std::int64_t>(u64()); }
  double f64() { return std::bit_cast<double>(u64()); }
  // A count read from the BLOB, checked against the bytes left before anything is allocated.
  std::size_t count(std::size_t bytes_per_item, std::string_view what) {
    const std::uint64_t n = u64();
    if (n > remaining() / bytes_per_item) {
      fail(fmt::format("{} count {} exceeds the {} bytes left", what, n, remaining()));
    }
    return static_cast<std::size_t>(n);
  }
  template <typename T>
  void array(std::vector<T>& values, std::size_t n) {
    values.resize(n);
    for (T& value : values) {
      if constexpr (std::is_same_v<T, double>) {
        value = f64();
      } else {
        value = i32();
      }
    }
  }
  std::span<const std::byte> take(std::size_t n) {
    if (n > remaining()) fail(fmt::format("truncated at byte {} of {}", offset_, bytes_.size()));
    const auto part = bytes_.subspan(offset_, n);
    offset_ += n;
    return part;
  }
  std::size_t remaining() const { return bytes_.size() - offset_; }

 private:
  std::uint64_t little_endian(int size) {
    const auto part = take(static_cast<std::size_t>(size));
    std::uint64_t value = 0;
    for (int i = 0; i < size; ++i) value |= std::uint64_t(part[i]) << (8 * i);
    return value;
  }
  std::span<const std::byte> bytes_;
  std::size_t offset_ = 0;
};

void check_length(std::size_t expected, std::size_t actual, std::string_view name) {
  if (actual != expected) {
    fail(fmt::format("{} has {} entries but x_m has {}", name, actual, expected));
  }
}

}  // namespace

std::vector<std::byte> encode_snapshot(const PileSnapshot& s) {
  const std::size_t n = s.x_m.size();
  check_length(n, s.y_m.size(), "y_m");
  check_length(n, s.radius_m.size(), "radius_m");
  check_length(n, s.vx_m_s.size(), "vx_m_s");
  check_length(n, s.vy_m_s.size(), "vy_m_s");
  check_length(n, s.grain.size(), "grain");
  if (!s.omega_rad_s.empty()) check_length(n, s.omega_rad_s.size(), "omega_rad_s");
  const std::size_t m = s.platform_x_m.size();
  if (s.platform_y_m.size() != m || s.platform_radius_m.size() != m) {
    fail("platform_x_m, platform_y_m and platform_radius_m differ in length");
  }

  Writer out;
  for (const std::uint8_t byte : snapshot_magic) out.u8(byte);
  out.u32(snapshot_format_version);
  out.i64(s.drop);
  out.f64(s.time_s);
  out.u64(n);
  for (const auto* values : {&s.x_m, &s.y_m, &s.radius_m, &s.vx_m_s, &s.vy_m_s}) {
    out.array(*values);
  }
  out.array(s.grain);
  out.u64(s.omega_rad_s.size());
  out.array(s.omega_rad_s);
  out.u64(m);
  for (const auto* values : {&s.platform_x_m, &s.platform_y_m, &s.platform_radius_m}) {
    out.array(*values);
  }
  out.u8(static_cast<std::uint8_t>((s.platform_left_m ? has_left : 0u) |
                                   (s.platform_right_m ? has_right : 0u)));
  if (s.platform_left_m) out.f64(*s.platform_left_m);
  if (s.platform_right_m) out.f64(*s.platform_right_m);
  out.u64(s.slope_lines.size());
  for (const SlopeLine& line : s.slope_lines) {
    for (const double value : {line.x_from_m, line.x_to_m, line.y_from_m, line.y_to_m}) {
      out.f64(value);
    }
  }
  return out.take();
}

PileSnapshot decode_snapshot(std::span<const std::byte> blob) {
  Reader in(blob);
  for (const std::uint8_t byte : snapshot_magic) {
    if (in.remaining() == 0 || in.u8() != byte) fail("does not start with \"SPSN\"");
  }
  const std::uint32_t version = in.u32();
  if (version != 1 && version != snapshot_format_version) {
    fail(fmt::format("format version {} is not one of the versions 1 to {} this build reads",
                     version, snapshot_format_version));
  }
  PileSnapshot s;
  s.drop = in.i64();
  s.time_s = in.f64();
  if (version == 1) {
    const double drop_axis_x_m = in.f64();
    if (drop_axis_x_m != 0.0)
      fail(
          fmt::format("version 1 with the drop axis at x = {} m; this build draws piles "
                      "dropped on x = 0",
                      drop_axis_x_m));
  }
  // Per disk: five doubles and one grain index.
  const std::size_t n = in.count(5 * 8 + 4, "disk");
  for (auto* values : {&s.x_m, &s.y_m, &s.radius_m, &s.vx_m_s, &s.vy_m_s}) in.array(*values, n);
  in.array(s.grain, n);
  const std::size_t omega = in.count(8, "omega");
  if (omega != 0 && omega != n) {
    fail(fmt::format("{} omega values for {} disks", omega, n));
  }
  in.array(s.omega_rad_s, omega);
  const std::size_t m = in.count(3 * 8, "platform disk");
  for (auto* values : {&s.platform_x_m, &s.platform_y_m, &s.platform_radius_m}) {
    in.array(*values, m);
  }
  const std::uint8_t flags = in.u8();
  if ((flags & ~(has_left | has_right)) != 0) fail(fmt::format("unknown flags 0x{:02X}", flags));
  if ((flags & has_left) != 0) s.platform_left_m = in.f64();
  if ((flags & has_right) != 0) s.platform_right_m = in.f64();
  s.slope_lines.resize(in.count(4 * 8, "slope line"));
  for (SlopeLine& line : s.slope_lines) {
    for (double* value : {&line.x_from_m, &line.x_to_m, &line.y_from_m, &line.y_to_m}) {
      *value = in.f64();
    }
  }
  if (in.remaining() != 0) fail(fmt::format("{} unexpected bytes after the end", in.remaining()));
  return s;
}

}  // namespace sandpile::store
