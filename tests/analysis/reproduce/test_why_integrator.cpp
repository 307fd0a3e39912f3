// The integrator follow-up (issue #34, item 1): its decision rule, and the section it gives for
// a store that holds none of its runs yet.
#include "analysis/reproduce/why_integrator.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "../temp_dir.hpp"
#include "analysis/seeds_to_decide.hpp"

namespace sandpile::reproduce {
namespace {

analysis::PairedDifference difference_of(std::vector<double> gear6, std::vector<double> verlet) {
  return analysis::paired_difference(gear6, verlet);
}

TEST(WhyIntegrator, FewerPairsThanPlannedStayUndeterminedWhateverTheyShow) {
  // Five tight pairs well within ±1°: still undetermined at 5 of 8.
  const auto d = difference_of({21.0, 22.0, 23.0, 21.5, 22.5}, {21.1, 21.9, 23.1, 21.4, 22.6});
  const IntegratorDecision five = decide_integrator(d, 5, 8, std::nan(""));
  EXPECT_EQ(five.verdict, Verdict::undetermined);
  EXPECT_EQ(five.text, "undetermined (5 of 8 pairs done)");
  ASSERT_TRUE(five.pairs_needed);
  EXPECT_FALSE(five.from_one_side);
  const IntegratorDecision all = decide_integrator(d, 8, 8, std::nan(""));
  EXPECT_EQ(all.verdict, Verdict::agree);
  EXPECT_EQ(all.text, "the integrators agree within ±1°");
}

TEST(WhyIntegrator, AllPairsDoneDecideByTheEquivalenceTest) {
  const auto apart = difference_of({19, 19.5, 20, 19.2, 19.8, 20.1, 19.4, 19.9},
                                   {22, 23, 22.5, 22.8, 23.1, 22.2, 22.9, 23.0});
  EXPECT_EQ(decide_integrator(apart, 8, 8, std::nan("")).verdict, Verdict::disagree);
  const auto wide =
      difference_of({19, 23, 20, 24, 18, 25, 21, 22}, {22, 20, 23, 21, 24, 19, 22, 21});
  const IntegratorDecision open = decide_integrator(wide, 8, 8, std::nan(""));
  EXPECT_EQ(open.verdict, Verdict::undetermined);
  ASSERT_TRUE(open.pairs_needed);
  EXPECT_GT(*open.pairs_needed, 8u);
}

TEST(WhyIntegrator, WithoutAPairTheOneSidedSpreadSaysWhatItWouldTake) {
  const IntegratorDecision none = decide_integrator(std::nullopt, 0, 8, 0.45);
  EXPECT_EQ(none.text, "undetermined (0 of 8 pairs done)");
  EXPECT_TRUE(none.from_one_side);
  EXPECT_EQ(none.pairs_needed, analysis::pairs_to_decide(1.0, std::sqrt(2.0) * 0.45));
}

TEST(WhyIntegrator, AStoreWithoutItsRunsIsUnderWay) {
  analysis::testing::TempDir empty;
  const FollowUpStudy& study = follow_up_studies().front();
  const FollowUpSection s = reproduce_why_integrator(
      {Variant::medium, SANDPILE_SOURCE_DIR "/studies/paper", empty.path()}, study);
  EXPECT_FALSE(s.complete);
  EXPECT_EQ(s.done, 0u);
  EXPECT_EQ(s.planned, 16u);
  EXPECT_TRUE(s.reason.empty());
  EXPECT_FALSE(s.store_found);
  EXPECT_EQ(follow_up_line(s),
            std::string(study.title) + ": under way, its store is not in the repository yet");
  EXPECT_NE(s.body.find("studies/paper/why/integrator_1100.sqlite"), std::string::npos) << s.body;
}

}  // namespace
}  // namespace sandpile::reproduce
