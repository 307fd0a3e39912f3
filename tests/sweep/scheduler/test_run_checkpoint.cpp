// The bytes a run leaves behind or sends over MPI: the run checkpoint and the farm's
// messages read back exactly, and damaged or foreign bytes are refused, not misread.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "sweep/scheduler/mpi_messages.hpp"
#include "sweep/scheduler/run_checkpoint.hpp"
#include "sweep/scheduler/run_results.hpp"

namespace sandpile::scheduler {
namespace {

DropRecord record(std::int64_t drop) {
  DropRecord r;
  r.drop = drop;
  r.grains_in_heap = drop;
  r.settled = drop % 2;
  r.steps = 1000 + drop;
  r.slope_deg = 20.0 + 0.1 * static_cast<double>(drop);
  r.slope_fit_deg = 18.0 + 0.3 * static_cast<double>(drop);
  r.d_com_x_m = -1e-17 * static_cast<double>(drop);
  r.heap_mass_kg = std::numeric_limits<double>::denorm_min();
  r.avalanche_size = 3 * drop;
  r.grains_lost = drop == 3 ? 1 : 0;
  return r;
}

bool same(const DropRecord& a, const DropRecord& b) {
  for (const DropColumn& column : drop_columns) {
    const bool equal = std::visit(
        [&](auto member) {
          return std::memcmp(&(a.*member), &(b.*member), sizeof(a.*member)) == 0;
        },
        column.member);
    if (!equal) return false;
  }
  return true;
}

TEST(RunCheckpoint, RoundTripsEngineBytesPreviousRecordAndDrops) {
  RunCheckpoint c;
  c.engine = {std::byte{1}, std::byte{0}, std::byte{255}};
  c.previous = record(7);
  c.previous.com_y_m = -0.0;
  for (int k = 1; k <= 7; ++k) c.drops.push_back(record(k));
  c.wall_s = 1.25;
  const RunCheckpoint back = decode_checkpoint(encode_checkpoint(c));
  EXPECT_EQ(back.engine, c.engine);
  EXPECT_TRUE(same(back.previous, c.previous));
  EXPECT_TRUE(std::signbit(back.previous.com_y_m));
  ASSERT_EQ(back.drops.size(), c.drops.size());
  for (std::size_t k = 0; k < c.drops.size(); ++k) EXPECT_TRUE(same(back.drops[k], c.drops[k]));
  EXPECT_EQ(back.wall_s, 1.25);
}

// Between drops the blob is the one earlier builds wrote (and read); inside a drop it carries
// the grain centres the drop's avalanche is counted against, read back exactly.
TEST(RunCheckpoint, RoundTripsTheGrainCentresOfACheckpointInsideADrop) {
  RunCheckpoint c;
  c.drops = {record(1), record(2)};
  const std::vector<std::byte> between = encode_checkpoint(c);
  EXPECT_FALSE(decode_checkpoint(between).centres_before.has_value());
  c.centres_before = GrainCentres{{5, {0.25, -0.0}}, {0, {1e-300, 3.5}}, {9, {-2, 7}}};
  const std::vector<std::byte> inside = encode_checkpoint(c);
  EXPECT_NE(std::memcmp(inside.data(), between.data(), 4), 0);  // its own tag
  const RunCheckpoint back = decode_checkpoint(inside);
  ASSERT_TRUE(back.centres_before.has_value());
  EXPECT_EQ(*back.centres_before, *c.centres_before);
  EXPECT_TRUE(std::signbit(back.centres_before->at(5).y()));
  ASSERT_EQ(back.drops.size(), 2u);
  std::vector<std::byte> truncated(inside.begin(), inside.end() - 8);
  EXPECT_THROW(decode_checkpoint(truncated), std::runtime_error);
}

TEST(RunCheckpoint, RefusesTruncatedTrailingAndForeignBytes) {
  RunCheckpoint c;
  c.drops = {record(1), record(2)};
  std::vector<std::byte> bytes = encode_checkpoint(c);
  std::vector<std::byte> truncated(bytes.begin(), bytes.end() - 3);
  EXPECT_THROW(decode_checkpoint(truncated), std::runtime_error);
  std::vector<std::byte> trailing = bytes;
  trailing.push_back(std::byte{0});
  EXPECT_THROW(decode_checkpoint(trailing), std::runtime_error);
  std::vector<std::byte> foreign = bytes;
  foreign[0] = std::byte{'X'};
  EXPECT_THROW(decode_checkpoint(foreign), std::runtime_error);
  // A build whose DropRecord has another number of columns.
  std::vector<std::byte> other_layout = bytes;
  other_layout[4] = std::byte{static_cast<unsigned char>(drop_columns.size() + 1)};
  EXPECT_THROW(decode_checkpoint(other_layout), std::runtime_error);
}

TEST(MpiMessages, OutcomeRoundTripsWithDropsResultsAndReason) {
  OutcomeMessage m;
  m.run_id = "abc123";
  m.outcome.kind = OutcomeKind::failed;
  m.outcome.drops = {record(1), record(2), record(3)};
  m.outcome.results = {{"slope_mean_deg", 21.5, "deg"},
                       {"slope_sd_deg", std::numeric_limits<double>::quiet_NaN(), "deg"}};
  m.outcome.reason = "instability after 3 drops: overlap at step 12";
  m.outcome.wall_s = 2.5;
  m.outcome.engine_s = 2.25;
  const OutcomeMessage back = decode_outcome_message(encode_outcome_message(m));
  EXPECT_EQ(back.run_id, m.run_id);
  EXPECT_EQ(back.outcome.kind, OutcomeKind::failed);
  ASSERT_EQ(back.outcome.drops.size(), 3u);
  EXPECT_TRUE(same(back.outcome.drops[2], m.outcome.drops[2]));
  ASSERT_EQ(back.outcome.results.size(), 2u);
  EXPECT_EQ(back.outcome.results[0].name, "slope_mean_deg");
  EXPECT_EQ(back.outcome.results[0].value, 21.5);
  EXPECT_TRUE(std::isnan(back.outcome.results[1].value));
  EXPECT_EQ(back.outcome.reason, m.outcome.reason);
  EXPECT_EQ(back.outcome.wall_s, 2.5);
  EXPECT_EQ(back.outcome.engine_s, 2.25);
}

TEST(MpiMessages, AssignmentCarriesTheCheckpointOrItsAbsence) {
  const Assignment with{"run-a", std::vector<std::byte>{std::byte{9}, std::byte{8}}};
  const Assignment back = decode_assignment(encode_assignment(with));
  EXPECT_EQ(back.run_id, "run-a");
  ASSERT_TRUE(back.checkpoint);
  EXPECT_EQ(*back.checkpoint, *with.checkpoint);
  EXPECT_FALSE(decode_assignment(encode_assignment({"run-b", std::nullopt})).checkpoint);
  // A message of one kind is not read as another.
  EXPECT_THROW(decode_outcome_message(encode_assignment(with)), std::runtime_error);
}

TEST(RunResults, AveragesTheSlopeOverTheSecondHalfOnly) {
  std::vector<DropRecord> drops;
  for (int k = 1; k <= 7; ++k) drops.push_back(record(k));
  EXPECT_EQ(transient_cut(7), 3);
  const auto results = summarise_run(drops);
  auto value = [&](std::string_view name) {
    for (const auto& r : results) {
      if (r.name == name) return r.value;
    }
    ADD_FAILURE() << "no result " << name;
    return 0.0;
  };
  // Drops 4..7: slope 20.4, 20.5, 20.6, 20.7.
  EXPECT_NEAR(value("slope_mean_deg"), 20.55, 1e-12);
  EXPECT_NEAR(value("slope_fit_mean_deg"), 18.0 + 0.3 * 5.5, 1e-12);
  EXPECT_EQ(value("steady_drops"), 4);
  EXPECT_NEAR(value("drops_settled_fraction"), 4.0 / 7.0, 1e-15);
  EXPECT_EQ(value("steps_total"), 7 * 1000 + 28);
  EXPECT_EQ(value("grains_lost_total"), 1);
  EXPECT_EQ(value("grains_in_heap_final"), 7);
  EXPECT_TRUE(std::isnan(summarise_run({})[0].value));
}

}  // namespace
}  // namespace sandpile::scheduler
