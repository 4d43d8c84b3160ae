#include "common/orca/linear_program.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace corca {
namespace {

bool satisfies(const std::vector<HalfPlane>& lines, const Vec2& v, double slack) {
  for (const HalfPlane& l : lines)
    if (det(l.direction, v - l.point) < -slack) return false;
  return true;
}

// Brute force: the best feasible point over a fine polar grid of the disc, refined locally.
std::optional<Vec2> bruteForceOptimum(const std::vector<HalfPlane>& lines, double radius,
                                      const Vec2& pref) {
  std::optional<Vec2> best;
  double bestCost = 0.0;
  const int rings = 300;
  const int spokes = 720;
  auto consider = [&](const Vec2& v) {
    if (v.norm() > radius || !satisfies(lines, v, 0.0)) return;
    const double cost = (v - pref).squaredNorm();
    if (!best || cost < bestCost) {
      best = v;
      bestCost = cost;
    }
  };
  for (int r = 0; r <= rings; ++r)
    for (int s = 0; s < spokes; ++s) {
      const double a = 2.0 * M_PI * s / spokes;
      consider(radius * r / rings * Vec2(std::cos(a), std::sin(a)));
    }
  return best;
}

TEST(LinearProgram, MatchesBruteForceOnRandomFeasibleSets) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int checked = 0;
  for (int trial = 0; trial < 200 && checked < 60; ++trial) {
    std::vector<HalfPlane> lines;
    const int n = 1 + trial % 6;
    for (int i = 0; i < n; ++i) {
      const double a = M_PI * u(rng);
      lines.push_back(HalfPlane{Vec2(0.8 * u(rng), 0.8 * u(rng)), Vec2(std::cos(a), std::sin(a))});
    }
    const Vec2 pref(1.5 * u(rng), 1.5 * u(rng));
    const auto reference = bruteForceOptimum(lines, 1.0, pref);
    Vec2 result;
    const std::size_t failed = linearProgram2(lines, 1.0, pref, false, result);
    if (!reference) {
      // Sampling can miss a sliver; a claimed solution must then certify itself.
      if (failed == lines.size()) {
        EXPECT_TRUE(satisfies(lines, result, 1e-9)) << "trial " << trial;
        EXPECT_LE(result.norm(), 1.0 + 1e-9);
      }
      continue;
    }
    ASSERT_EQ(failed, lines.size()) << "trial " << trial << ": feasible set reported infeasible";
    EXPECT_TRUE(satisfies(lines, result, 1e-9));
    EXPECT_LE(result.norm(), 1.0 + 1e-9);
    // The exact optimum is never worse than the sampled one, and within sampling error of it.
    const double exact = (result - pref).norm();
    const double sampled = (*reference - pref).norm();
    EXPECT_LE(exact, sampled + 1e-9) << "trial " << trial;
    EXPECT_GE(exact, sampled - 0.02) << "trial " << trial;
    ++checked;
  }
  EXPECT_GE(checked, 40);
}

TEST(LinearProgram, InfeasibleAgentLinesAreRelaxedButObstacleLinesHold) {
  // Obstacle line: v.x >= 0. Agent lines demanding v.y >= 0.5 and v.y <= -0.5 conflict.
  const std::vector<HalfPlane> lines = {
      HalfPlane{Vec2(0, 0), Vec2(0, -1)},
      HalfPlane{Vec2(0, 0.5), Vec2(1, 0)},
      HalfPlane{Vec2(0, -0.5), Vec2(-1, 0)},
  };
  std::vector<HalfPlane> scratch;
  const Vec2 v = solveVelocity(lines, 1, 1.0, Vec2(-1, 0), scratch);
  EXPECT_GE(v.x(), -1e-9);        // hard constraint kept
  EXPECT_NEAR(v.y(), 0.0, 1e-6);  // penetration split evenly between the conflicting lines
  EXPECT_LE(v.norm(), 1.0 + 1e-9);
}

TEST(LinearProgram, ContradictoryObstacleLinesAreRelaxedInsteadOfIgnored) {
  // Obstacle lines v.y >= 0.01 and v.y <= -0.01 leave nothing; an agent line asks v.x <= 0.
  // Returning the preferred velocity (1, 0) would break the agent line by a whole metre per second.
  const std::vector<HalfPlane> lines = {
      HalfPlane{Vec2(0, 0.01), Vec2(1, 0)},
      HalfPlane{Vec2(0, -0.01), Vec2(-1, 0)},
      HalfPlane{Vec2(0, 0), Vec2(0, 1)},
  };
  std::vector<HalfPlane> scratch;
  const Vec2 v = solveVelocity(lines, 2, 1.0, Vec2(1, 0), scratch);
  EXPECT_LE(v.x(), 0.01 + 1e-9);
  EXPECT_NEAR(v.y(), 0.0, 0.01 + 1e-9);
  EXPECT_LE(v.norm(), 1.0 + 1e-9);
}

TEST(LinearProgram, UnconstrainedReturnsPreferredClippedToMaxSpeed) {
  std::vector<HalfPlane> scratch;
  EXPECT_TRUE(solveVelocity({}, 0, 1.0, Vec2(0.3, 0.4), scratch).isApprox(Vec2(0.3, 0.4)));
  EXPECT_NEAR(solveVelocity({}, 0, 1.0, Vec2(3, 4), scratch).norm(), 1.0, 1e-12);
}

}  // namespace
}  // namespace corca
