// references/yade through the real YADE (skipped when it is not installed): one short head-on
// impact against the closed form e' = e. The script, the parser and the failure modes: yade_test.cpp.
#include <gtest/gtest.h>

#include <vector>

#include "demcheck/core/subprocess.h"
#include "harness/observe/observables.h"
#include "demcheck/yade/yade.h"
#include "yade_helpers.h"

namespace demcheck {
namespace {

using test::small_impact_group;
using test::yade_scratch;

TEST(Yade, EndToEndHertzRestitution) {
  if (find_in_path("yade").empty()) GTEST_SKIP() << "yade not installed";
  // dt = 1e-4 s (10x the paper's): ~200 steps per contact. Only e = 0.5: at this coarse step YADE's
  // damping is unstable for the e = 0 floor en = 1e-6 (e' = 6.9; at dt = 1e-5 it gives 9e-7).
  std::vector<Case> group = small_impact_group(1e-4);
  group.pop_back();
  ASSERT_EQ(group.front().label, "e=0.500");
  const std::vector<RunOutput> runs =
      yade::reference_code().run_group(group, {yade_scratch("e2e").string(), 120.0});
  ASSERT_EQ(runs[0].status, "ok") << runs[0].log;
  const Observables o = extract_observables(group[0], runs[0].trajectory);
  // Tolerance 2e-3: YADE's Tsuji-type damping returns e to ~2e-5 at dt = 1e-5; the coarse step and
  // the first frame after the contact (no interpolation) add up to ~1e-3.
  EXPECT_NEAR(o.values.at("e_out"), 0.5, 2e-3);
  EXPECT_GT(runs[0].wall_seconds, 0.0);
}

}  // namespace
}  // namespace demcheck
