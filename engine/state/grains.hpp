// Grains as index ranges over the disk arrays, and the internal springs of composite grains
// (Eq. 5–6) as index pairs; indices, not pointers, so the arrays can grow and be compacted.
#pragma once

#include <cstdint>
#include <vector>

namespace sandpile {

// The two grain models: five-disk composite grains (Eq. 1–6) and round disks (SPEC 2.3).
enum class GrainModel { disk, composite };

struct Grain {
  std::int32_t first_disk = 0;  // disks first_disk .. first_disk + disk_count − 1
  std::int32_t disk_count = 0;  // 5 for a composite grain, 1 for a round grain
  double size_m = 0;            // L for a composite grain, r for a round grain
  double mass_kg = 0;
  std::int64_t id = 0;  // unique for the run and stable across removals (avalanche tracking)
  std::int32_t first_spring = 0;  // springs first_spring .. first_spring + spring_count − 1
  std::int32_t spring_count = 0;
};

struct Springs {
  std::vector<std::int32_t> first, second;  // disk indices
  std::vector<double> rest_length;          // C of Eq. 6, m
  std::vector<double> effective_mass;       // m_eff of the pair, kg (SPEC 8.3)

  std::size_t size() const { return first.size(); }
  void append(std::int32_t i, std::int32_t j, double rest, double m_eff) {
    first.push_back(i);
    second.push_back(j);
    rest_length.push_back(rest);
    effective_mass.push_back(m_eff);
  }
};

}  // namespace sandpile
