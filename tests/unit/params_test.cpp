#include "common/config/params.h"

#include <gtest/gtest.h>

namespace corca {
namespace {

TEST(Params, PaperDefaultsAreValid) {
  EXPECT_EQ(checkParams(Params{}), std::nullopt);
}

TEST(Params, RejectsNonPositiveSpeedNamingTheField) {
  Params p;
  p.maxSpeed = 0.0;
  ASSERT_TRUE(checkParams(p).has_value());
  EXPECT_NE(checkParams(p)->find("max_speed"), std::string::npos);
}

TEST(Params, RejectsRadiusThatClosesOneCellPassages) {
  Params p;
  p.radius = 0.45;
  ASSERT_TRUE(checkParams(p).has_value());
}

TEST(Params, WallHorizonDefaultsByAlgorithmUnlessSet) {
  Params p;
  for (Algorithm a : {Algorithm::kOrca, Algorithm::kOrcaMapf}) {
    p.algorithm = a;
    EXPECT_EQ(p.wallHorizon(), 33.0) << algorithmName(a);
  }
  for (Algorithm a :
       {Algorithm::kCorca, Algorithm::kCorcaMapf, Algorithm::kLnsOrca, Algorithm::kCorcaNoDrift}) {
    p.algorithm = a;
    EXPECT_EQ(p.wallHorizon(), 5.0) << algorithmName(a);
  }
  p.timeHorizonObst = 12.0;
  EXPECT_EQ(p.wallHorizon(), 12.0);
  p.timeHorizonObst = -1.0;
  ASSERT_TRUE(checkParams(p).has_value());
  EXPECT_NE(checkParams(p)->find("time_horizon_obst"), std::string::npos);
}

TEST(Params, AlgorithmNamesRoundTrip) {
  for (Algorithm a : {Algorithm::kOrca, Algorithm::kOrcaMapf, Algorithm::kCorca,
                      Algorithm::kCorcaMapf, Algorithm::kLnsOrca, Algorithm::kCorcaNoDrift}) {
    EXPECT_EQ(parseAlgorithm(algorithmName(a)), a);
  }
  EXPECT_EQ(parseAlgorithm("orca*"), std::nullopt);
}

}  // namespace
}  // namespace corca
