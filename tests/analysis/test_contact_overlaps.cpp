// Overlaps of a stored pile: known overlaps between grains and with the platform are found,
// disks of one grain are not contacts, and the base is the part under the peak.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/contact_overlaps.hpp"

namespace sandpile::analysis {
namespace {

// A flat row of platform disks of radius 1 mm centred at y = 0, from x = −40 to 40 mm.
PileSnapshot on_platform() {
  PileSnapshot s;
  for (int k = -20; k <= 20; ++k)
    s.platform_x_m.push_back(2e-3 * k), s.platform_y_m.push_back(0),
        s.platform_radius_m.push_back(1e-3);
  return s;
}

void add_disk(PileSnapshot& s, double x, double y, double r, int grain) {
  s.x_m.push_back(x), s.y_m.push_back(y), s.radius_m.push_back(r), s.grain.push_back(grain);
  s.vx_m_s.push_back(0), s.vy_m_s.push_back(0);
}

TEST(PileOverlaps, ExactOverlapsOfASimpleStack) {
  PileSnapshot s = on_platform();
  add_disk(s, 0, 2e-3 - 20e-6, 1e-3, 0);                         // platform: δ/r = 0.02
  add_disk(s, 0, 2e-3 - 20e-6 + 2e-3 - 40e-6, 1e-3, 1);          // on disk 0: δ/r = 0.04
  add_disk(s, 0.5e-3, 2e-3 - 20e-6 + 2e-3 - 40e-6, 0.25e-3, 1);  // inside grain 1: no contact
  add_disk(s, 30e-3, 2e-3 - 5e-6, 1e-3, 2);                      // platform, far: δ/r = 0.005
  // Bins of 0.5 mm: grains of 1 mm, the base within 1 mm of the platform top (y = 1 mm).
  const PileOverlaps o = pile_overlaps(s, 0.5e-3);
  ASSERT_EQ(o.all.contacts, 3u);  // disk 0 on the platform and under disk 1, disk 3 on it
  EXPECT_NEAR(o.all.largest, 0.04, 1e-9);
  EXPECT_NEAR(o.all.mean, (0.02 + 0.04 + 0.005) / 3, 1e-9);
  // The heap is disks 0–2 (disk 3 lies beyond a gap): its middle half is |x| < 0.5 mm, and
  // there only the contact with the platform is within a grain size of its top.
  EXPECT_EQ(o.base.contacts, 1u);
  EXPECT_NEAR(o.base.mean, 0.02, 1e-9);
  EXPECT_NEAR(o.base.largest, 0.02, 1e-9);
}

}  // namespace
}  // namespace sandpile::analysis
