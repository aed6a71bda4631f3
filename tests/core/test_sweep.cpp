#include <gtest/gtest.h>

#include "compensim/errors.h"
#include "compensim/result_io.h"
#include "compensim/sweep.h"
#include "test_helpers.h"

using namespace compensim;

namespace {
Scenario quick(const char* name, std::uint64_t trials = 2000) {
  Scenario s = fixtures::preset(name);
  s.trials = trials;
  return s;
}
}  // namespace

TEST(Sweep, StepNinetyIsKeptAndMarkedDegenerate) {
  const SweepResult r = run_sweep(quick("small-object-paper"),
                                  {{"plan.stage1.alpha_step_deg", {30, 45, 60, 90}}, {}}, all_estimators());
  ASSERT_EQ(r.points.size(), 4u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_TRUE(r.points[i].degenerate.empty());
    EXPECT_GT(r.points[i].result.estimators[0].chained.H.rel_rms_pct, 0);
  }
  EXPECT_DOUBLE_EQ(r.points[3].value, 90);
  EXPECT_NE(r.points[3].degenerate.find("paper: stage 1"), std::string::npos) << r.points[3].degenerate;
  EXPECT_NE(r.points[3].degenerate.find("refined: stage 1"), std::string::npos);
  const auto doc = sweep_document(r);
  EXPECT_TRUE(doc["points"][3].contains("degenerate"));
  EXPECT_FALSE(doc["points"][3].contains("estimators"));
  EXPECT_TRUE(doc["points"][0].contains("estimators"));
}

TEST(Sweep, AnEstimatorDegenerateAtOnePointIsMarkedAlone) {
  // Step 75: no 180° position, so only paper-pm is degenerate.
  const SweepResult r =
      run_sweep(quick("small-object-paper"), {{"plan.stage1.alpha_step_deg", {75}}, {}}, all_estimators());
  EXPECT_TRUE(r.points[0].degenerate.empty());
  EXPECT_TRUE(r.points[0].result.estimators[0].degenerate.empty());
  EXPECT_NE(r.points[0].result.estimators[1].degenerate.find("180"), std::string::npos);
  EXPECT_EQ(sweep_document(r)["points"][0]["estimators"]["paper-pm"].count("degenerate"), 1u);
}

TEST(Sweep, PointEqualsTheSameRunAlone) {
  const Scenario base = quick("small-object-paper", 9000);
  const SweepResult r = run_sweep(base, {{"errors.gyro_deg", {0.1, 0.25}}, {}}, all_estimators());
  const StudyResult alone = run_study(with_number(base, "errors.gyro_deg", 0.25), all_estimators());
  auto a = run_document(r.points[1].result), b = run_document(alone);
  for (auto* doc : {&a, &b}) {
    doc->erase("elapsed_s");
    doc->erase("threads");
  }
  EXPECT_EQ(a.dump(), b.dump());
}

TEST(Sweep, TwoParametersRunEveryPairFirstAxisOuter) {
  std::vector<std::pair<double, double>> order;
  const SweepResult r =
      run_sweep(quick("small-object-paper", 500),
                {{"plan.stage1.alpha_step_deg", {45, 60}}, SweepAxis{"errors.gyro_deg", {0.1, 0.2, 0.3}}},
                {EstimatorKind::Paper}, {},
                [&](std::size_t, const SweepPoint& p) { order.emplace_back(p.value, *p.value2); });
  ASSERT_EQ(r.points.size(), 6u);
  const std::vector<std::pair<double, double>> expected = {{45, 0.1}, {45, 0.2}, {45, 0.3},
                                                           {60, 0.1}, {60, 0.2}, {60, 0.3}};
  EXPECT_EQ(order, expected);
  EXPECT_DOUBLE_EQ(r.points[4].result.scenario.errors.gyro_deg, 0.2);
  EXPECT_DOUBLE_EQ(r.points[4].result.scenario.plan.stage1.alpha_step_deg, 60);
  // More gyro error, more error in a: monotone along the second axis at this trial count.
  EXPECT_LT(r.points[3].result.estimators[0].chained.a.rel_rms_pct,
            r.points[5].result.estimators[0].chained.a.rel_rms_pct);
}

TEST(Sweep, InvalidPointsAndPathsAreRejectedBeforeAnyTrial) {
  const Scenario base = quick("small-object-paper");
  try {
    run_sweep(base, {{"plan.stage1.alpha_step_deg", {30, 0}}, {}}, all_estimators());
    FAIL() << "accepted a zero step";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "sweep point plan.stage1.alpha_step_deg=0: plan.stage1.alpha_step_deg: must be > 0, got 0");
  }
  EXPECT_THROW(run_sweep(base, {{"object", {1}}, {}}, all_estimators()), InputError);
  EXPECT_THROW(run_sweep(base, {{"plan.stage1.no_such", {1}}, {}}, all_estimators()), InputError);
  EXPECT_THROW(
      run_sweep(base, {{"errors.gyro_deg", {0.1}}, SweepAxis{"errors.gyro_deg", {0.2}}}, all_estimators()),
      InputError);
}

// docs/limits.md: a subnormal value is finite but too small, and said so; text that is no number
// is "not a finite number", quoted and escaped.
TEST(SweepValues, ASubnormalValueIsTooSmallNotNonFinite) {
  const auto message = [](const std::string& text) {
    try {
      compensim::sweep_values_from_list("--values", text);
    } catch (const compensim::InputError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(
      message("1e-310"),
      "--values: \"1e-310\" is smaller than the smallest normal number (2.2e-308); use 0 or a larger value");
  EXPECT_EQ(message("abc"), "--values: \"abc\" is not a finite decimal number");
  EXPECT_EQ(message("1e999"), "--values: \"1e999\" is not a finite decimal number");
  EXPECT_EQ(message("1e-300"), "(accepted)");
}

// docs/limits.md: sweep values are decimal numbers, as --set and scenario files take them.
TEST(SweepValues, OnlyDecimalNumbersAreValues) {
  for (const char* text : {"0x10", "1_000", "inf", "nan", "1e"})
    EXPECT_THROW(compensim::sweep_values_from_list("--values", text), compensim::InputError) << text;
  EXPECT_EQ(compensim::sweep_values_from_list("--values", "-2.5,+3,1E2,.5"),
            (std::vector<double>{-2.5, 3, 100, 0.5}));
}

// docs/limits.md: a swept whole number is exact below 2^53 and refused from it on, rather than
// rounded (a typed 2^53 + 1 reads as 2^53).
TEST(SweepValues, ASweptSeedIsExactOrRefused) {
  const compensim::Scenario base = compensim::fixtures::preset("ideal");
  EXPECT_EQ(compensim::with_number(base, "seed", 9007199254740991.0).seed, 9007199254740991ull);
  const auto typed = compensim::sweep_values_from_list("--values", "9007199254740993");
  EXPECT_THROW(compensim::with_number(base, "seed", typed[0]), compensim::InputError);
  EXPECT_THROW(compensim::with_number(base, "seed", 18014398509481984.0), compensim::InputError);
}
