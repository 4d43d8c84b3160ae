#include "common/faults/fault_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/faults/fault_parse.h"

namespace corca::faults {
namespace {

FaultModel model(const char* text) {
  return FaultModel(parseFaultSpec(text));
}

TEST(FaultModel, NoFaultsIsTheFaultFreeBus) {
  FaultModel m = model("none");
  EXPECT_TRUE(m.spec().none());
  for (std::int64_t k = 0; k < 50; ++k) {
    const Fate f = m.fate(1, 2, k, 0.1 * static_cast<double>(k));
    EXPECT_EQ(f.copies, 1);
    EXPECT_EQ(f.delayS[0], 0.0);
    EXPECT_EQ(FaultModel::deliveryStep(k, f.delayS[0], 0.1), k + 1);
  }
}

TEST(FaultModel, LatencyDeliversAtKPlusOnePlusLatencyOverDt) {
  EXPECT_EQ(FaultModel::deliveryStep(10, 0.1, 0.1), 12);
  EXPECT_EQ(FaultModel::deliveryStep(10, 0.3, 0.1), 14);
  EXPECT_EQ(FaultModel::deliveryStep(10, 0.25, 0.1), 13);  // seen at the next decision
  EXPECT_EQ(FaultModel::deliveryStep(10, 0.5, 0.1), 16);
  FaultModel m = model("latency=200ms");
  const Fate f = m.fate(0, 1, 7, 0.7);
  EXPECT_EQ(FaultModel::deliveryStep(7, f.delayS[0], 0.1), 10);
}

TEST(FaultModel, TheSameKeysDrawTheSameFateInAnyOrder) {
  const char* spec = "seed=9,latency=50ms,jitter=80ms,tail=20ms/1.5,loss=10%,burst=5%/30%,dup=5%";
  FaultModel forward = model(spec);
  FaultModel backward = model(spec);
  std::vector<Fate> a, b;
  for (std::int64_t k = 0; k < 300; ++k) a.push_back(forward.fate(3, 4, k, 0.0));
  for (std::int64_t k = 299; k >= 0; --k) b.insert(b.begin(), backward.fate(3, 4, k, 0.0));
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].copies, b[i].copies) << i;
    EXPECT_EQ(a[i].delayS, b[i].delayS) << i;
  }
  // Another seed draws other fates.
  FaultModel other = model("seed=10,latency=50ms,jitter=80ms,tail=20ms/1.5,loss=10%");
  int differ = 0;
  for (std::int64_t k = 0; k < 300; ++k)
    differ += other.fate(3, 4, k, 0.0).delayS[0] != a[static_cast<std::size_t>(k)].delayS[0];
  EXPECT_GT(differ, 200);
}

TEST(FaultModel, IndependentLossHappensAtItsRate) {
  FaultModel m = model("loss=5%");
  int lost = 0;
  const int n = 40000;
  for (int k = 0; k < n; ++k) lost += m.fate(k % 7, 1 + k % 5, k, 0.0).lost();
  // Four standard deviations of a binomial(40000, 0.05): 174.
  EXPECT_NEAR(lost, 0.05 * n, 174);
}

TEST(FaultModel, BurstsLastAsLongAsTheChainSays) {
  FaultModel m = model("burst=2%/25%");
  std::vector<int> runs;
  int run = 0, lost = 0;
  const int n = 60000;
  for (int k = 0; k < n; ++k) {
    if (m.fate(5, 6, k, 0.0).lost()) {
      ++run;
      ++lost;
    } else if (run > 0) {
      runs.push_back(run);
      run = 0;
    }
  }
  double mean = 0.0;
  for (int r : runs) mean += r;
  mean /= static_cast<double>(runs.size());
  EXPECT_NEAR(mean, 1.0 / 0.25, 0.4);                         // a burst lasts 1/badToGood steps
  EXPECT_NEAR(lost / double(n), 0.02 / (0.02 + 0.25), 0.01);  // the chain's share of bad steps
}

TEST(FaultModel, JitterStaysWithinItsRangeAndTheTailIsHeavy) {
  FaultModel m = model("latency=100ms,jitter=30ms");
  double lo = 1.0, hi = 0.0;
  for (int k = 0; k < 5000; ++k) {
    const double d = m.fate(0, 1, k, 0.0).delayS[0];
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  EXPECT_GE(lo, 0.1);
  EXPECT_LT(hi, 0.13);
  EXPECT_LT(lo, 0.101);
  EXPECT_GT(hi, 0.129);
  FaultModel tail = model("tail=10ms/1.5");
  int far = 0;
  for (int k = 0; k < 20000; ++k) far += tail.fate(0, 1, k, 0.0).delayS[0] > 0.2;
  // P(extra > 20 scales) = 21^-1.5 = 1.04%.
  EXPECT_NEAR(far / 20000.0, std::pow(21.0, -1.5), 0.003);
}

TEST(FaultModel, DuplicatesGetTheirOwnDelay) {
  FaultModel m = model("dup=50%,jitter=100ms");
  int twice = 0, distinct = 0;
  for (int k = 0; k < 2000; ++k) {
    const Fate f = m.fate(2, 3, k, 0.0);
    if (f.copies == 2) {
      ++twice;
      distinct += f.delayS[0] != f.delayS[1];
    }
  }
  EXPECT_NEAR(twice, 1000, 90);
  EXPECT_EQ(distinct, twice);
}

TEST(FaultModel, APartitionCutsOnlyAcrossItsSidesAndOnlyWhileItLasts) {
  FaultModel m = model("partition=10s-20s/0-4+9");
  EXPECT_TRUE(m.fate(0, 5, 0, 10.0).lost());
  EXPECT_TRUE(m.fate(5, 9, 0, 19.9).lost());
  EXPECT_FALSE(m.fate(0, 4, 0, 15.0).lost());  // same side
  EXPECT_FALSE(m.fate(5, 6, 0, 15.0).lost());  // both outside it
  EXPECT_FALSE(m.fate(0, 5, 0, 9.99).lost());
  EXPECT_FALSE(m.fate(0, 5, 0, 20.0).lost());
}

TEST(FaultModel, ALinkOfItsOwnOverridesTheGlobalFaultsOnlyThere) {
  FaultModel m = model("latency=100ms,2>7:latency=500ms,7>2:loss=100%");
  EXPECT_EQ(m.fate(2, 7, 0, 0.0).delayS[0], 0.5);
  EXPECT_EQ(m.fate(7, 8, 0, 0.0).delayS[0], 0.1);
  EXPECT_TRUE(m.fate(7, 2, 0, 0.0).lost());
  EXPECT_EQ(m.fate(2, 8, 0, 0.0).delayS[0], 0.1);
  // The link keeps the global value of what it does not name, written before it or after.
  const FaultSpec s = parseFaultSpec("1>2:loss=50%,latency=300ms");
  EXPECT_EQ(s.link(1, 2).latency.fixedS, 0.3);
  EXPECT_EQ(s.link(1, 2).loss.p, 0.5);
  EXPECT_EQ(s.link(2, 1).loss.p, 0.0);
  EXPECT_TRUE(parseFaultSpec("latency=1s,1>2:latency=1s").links.empty());
}

TEST(FaultParse, ReadsTheIssuesExample) {
  const FaultSpec s = parseFaultSpec("latency=100ms,jitter=30ms,loss=5%");
  EXPECT_DOUBLE_EQ(s.all.latency.fixedS, 0.1);
  EXPECT_DOUBLE_EQ(s.all.latency.jitterS, 0.03);
  EXPECT_DOUBLE_EQ(s.all.loss.p, 0.05);
  EXPECT_FALSE(s.none());
}

TEST(FaultParse, TheCanonicalTextParsesBackToTheSameSpec) {
  for (const char* text :
       {"none", "latency=100ms,jitter=30ms,loss=5%", "seed=42,tail=5ms/1.2,burst=1%/20%/90%",
        "dup=0.5%,reorder=10%/80ms,partition=1.5s-3s/0-3+7+10-12",
        "latency=0.2s,3>4:loss=1,4>3:latency=0ms,burst=1%/50%,5>6:burst=0/1/1", "0>1:jitter=1s"}) {
    const FaultSpec s = parseFaultSpec(text);
    const std::string canonical = describe(s);
    EXPECT_EQ(parseFaultSpec(canonical), s) << text << " -> " << canonical;
    EXPECT_EQ(describe(parseFaultSpec(canonical)), canonical);
  }
  EXPECT_EQ(describe(parseFaultSpec("none")), "none");
}

TEST(FaultParse, EveryErrorNamesItsToken) {
  const std::vector<std::pair<const char*, const char*>> cases = {
      {"loss=150%", "fault token 'loss=150%': a probability must be within [0, 1]"},
      {"loss=-0.1", "fault token 'loss=-0.1': a probability must be within [0, 1]"},
      {"latency=-5ms", "fault token 'latency=-5ms': a duration must not be negative"},
      {"latency=5", "fault token 'latency=5': a duration needs a unit, ms or s"},
      {"latency=fastms", "fault token 'latency=fastms': 'fast' is not a number"},
      {"colour=red", "fault token 'colour=red': unknown key 'colour'"},
      {"loss", "fault token 'loss': expected key=value"},
      {"3>x:loss=1%", "fault token '3>x:loss=1%': 'x' is not a whole number"},
      {"3:loss=1%", "fault token '3:loss=1%': a link prefix is written SENDER>RECEIVER:"},
      {"partition=10s-5s/0-3", "fault token 'partition=10s-5s/0-3': a partition must end after"},
      {"partition=1s-2s/4-2", "fault token 'partition=1s-2s/4-2': 2 is outside [4, "},
      {"1>2:seed=3", "fault token '1>2:seed=3': 'seed' applies to every link"},
      {"burst=1%/0", "fault token 'burst=1%/0': a burst that never ends"},
      {"reorder=5%", "fault token 'reorder=5%': expects 2 values joined by '/'"},
      {"latency=1s,,loss=1%", "fault token '': an empty token"},
      {"", "fault token '': an empty fault spec"},
  };
  for (const auto& [text, message] : cases) {
    try {
      parseFaultSpec(text);
      ADD_FAILURE() << text << " parsed";
    } catch (const FaultSpecError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(message, 0), 0u) << text << ": " << e.what();
    }
  }
}

}  // namespace
}  // namespace corca::faults
