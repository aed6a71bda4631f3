// The error processes beyond the paper's white errors: the fields' validation and limits,
// each process's statistics from recorded draws, biases that a differencing stage cancels,
// and results that do not change while the processes are off.
#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "compensim/estimator.h"
#include "compensim/simulator.h"
#include "test_helpers.h"

using namespace compensim;
using compensim::fixtures::message_of;

TEST(ErrorProcessFields, TheMagnetometerBiasIsAcceptedAtItsLimitAndRefusedPastIt) {
  const Scenario base = fixtures::preset("small-object-paper");
  EXPECT_NO_THROW(with_override(base, "errors.magnetometer_bias_uT", "1000"));
  EXPECT_EQ(message_of([&] { with_override(base, "errors.magnetometer_bias_uT", "1000.5"); }),
            "errors.magnetometer_bias_uT: must be <= 1000 µT (docs/limits.md), got 1000.5");
  EXPECT_EQ(message_of([&] { with_override(base, "errors.magnetometer_bias_uT", "-0.5"); }),
            "errors.magnetometer_bias_uT: must be >= 0, got -0.5");
  EXPECT_EQ(
      message_of([] {
        parse_scenario(R"({"schema": "compensim.scenario/1", "errors": {"magnetometer_bias_uT": "x"}})");
      }),
      "errors.magnetometer_bias_uT: must be a number, got string \"x\"");
}

TEST(ErrorProcessFields, TheMagnetometerBiasIsWrittenOnlyAwayFromItsDefault) {
  const Scenario base = fixtures::preset("small-object-paper");
  EXPECT_FALSE(nlohmann::ordered_json::parse(to_json_text(base))["errors"].contains("magnetometer_bias_uT"));
  const Scenario biased = with_override(base, "errors.magnetometer_bias_uT", "0.25");
  EXPECT_EQ(nlohmann::ordered_json::parse(to_json_text(biased))["errors"]["magnetometer_bias_uT"], 0.25);
  EXPECT_EQ(to_json_text(parse_scenario(to_json_text(biased))), to_json_text(biased));
  EXPECT_EQ(to_json_text(with_override(base, "errors.magnetometer_bias_uT", "0")), to_json_text(base));
}

TEST(ErrorProcesses, TheMagnetometerBiasIsOnePerTrialWithItsDistributionsMoments) {
  // Uniform on ±w: mean 0, variance w²/3; gaussian: σ². Over N = 10 000 trials the sample
  // variance's relative standard error is √(4/5 /N) = 0.9 % (uniform) and √(2/N) = 1.4 %
  // (gaussian); the tolerance is 5 %, and the mean's 5 standard errors.
  constexpr int kTrials = 10000;
  for (ErrorDistribution d : {ErrorDistribution::Uniform, ErrorDistribution::Gaussian}) {
    SCOPED_TRACE(to_string(d));
    Scenario s = fixtures::preset("small-object-paper");
    s.errors.distribution = d;
    s.errors.magnetometer_bias_uT = 0.02;
    Scenario plain = s;
    plain.errors.magnetometer_bias_uT = 0;
    const Simulator sim(s), plain_sim(plain);
    TrialReadings r, r_plain;
    DrawnErrors e;
    double sum = 0, sum_sq = 0, largest = 0;
    for (int trial = 0; trial < kTrials; ++trial) {
      sim.simulate(static_cast<std::uint64_t>(trial), r, &e);
      plain_sim.simulate(static_cast<std::uint64_t>(trial), r_plain);
      sum += e.magnetometer_bias_uT;
      sum_sq += e.magnetometer_bias_uT * e.magnetometer_bias_uT;
      largest = std::max(largest, std::fabs(e.magnetometer_bias_uT));
      // The same amount in every output, on top of the very same white draws.
      for (std::size_t i = 0; i < r.stage1_uT.size(); ++i)
        ASSERT_NEAR(r.stage1_uT[i] - r_plain.stage1_uT[i], e.magnetometer_bias_uT, 1e-12);
      for (std::size_t k = 0; k < r.stage3_uT.size(); ++k)
        ASSERT_NEAR(r.stage3_uT[k] - r_plain.stage3_uT[k], e.magnetometer_bias_uT, 1e-12);
    }
    const bool uniform = d == ErrorDistribution::Uniform;
    const double sigma = uniform ? 0.02 / std::sqrt(3.0) : 0.02;
    EXPECT_NEAR(sum / kTrials, 0.0, 5 * sigma / std::sqrt(kTrials));
    EXPECT_NEAR(std::sqrt(sum_sq / kTrials), sigma, 0.05 * sigma);
    if (uniform) {
      EXPECT_LT(largest, 0.02);
    } else {
      EXPECT_GT(largest, 3 * sigma);  // 10 000 normal draws reach 3σ
    }
  }
}

TEST(ErrorProcesses, AMagnetometerBiasCancelsInTheDifferencesButMovesPOneForOne) {
  // paper's stage 1 solves on differences of consecutive outputs and stage 2 on differences
  // of off/on pairs: a constant added to every output cancels in both. Stage 3's intercept is
  // P: the bias cannot be told from the carrier's hard iron and moves it by exactly b.
  const Scenario s = fixtures::preset("small-object-paper");
  Scenario biased = s;
  biased.errors.magnetometer_bias_uT = 0.5;
  const Simulator plain_sim(s), biased_sim(biased);
  const auto paper = make_estimator(EstimatorKind::Paper, s, plain_sim.plan());
  TrialReadings r;
  DrawnErrors e;
  TrialEstimate plain, with_bias;
  for (std::uint64_t trial = 0; trial < 50; ++trial) {
    plain_sim.simulate(trial, r);
    paper->estimate(r, plain);
    biased_sim.simulate(trial, r, &e);
    paper->estimate(r, with_bias);
    ASSERT_GT(std::fabs(e.magnetometer_bias_uT), 1e-3);
    EXPECT_NEAR(with_bias.stage1_H1_uT, plain.stage1_H1_uT, 1e-11);
    EXPECT_NEAR(with_bias.stage1_Z1_uT, plain.stage1_Z1_uT, 1e-11);
    EXPECT_NEAR(with_bias.stage2_a_m, plain.stage2_a_m, 1e-12);
    EXPECT_NEAR(with_bias.stage3_P_uT - plain.stage3_P_uT, e.magnetometer_bias_uT, 1e-11);
  }
}
