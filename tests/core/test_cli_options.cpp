#include <gtest/gtest.h>

#include <sstream>

#include "cli_options.h"
#include "commands.h"
#include "compensim/errors.h"

using namespace compensim;
using namespace compensim::cli;

TEST(CliOptions, RangeIsInclusiveAndValuesAreParsed) {
  const auto range = sweep_values_from_range("--range", "15:75:5");
  ASSERT_EQ(range.size(), 13u);
  EXPECT_DOUBLE_EQ(range.back(), 75);
  EXPECT_EQ(sweep_values_from_list("--values", "30,45,60,90"), (std::vector<double>{30, 45, 60, 90}));
  EXPECT_EQ(sweep_values_from_list("values", "30, 45 ,60"), (std::vector<double>{30, 45, 60}));
  EXPECT_THROW(sweep_values_from_range("--range", "15:75"), InputError);
  EXPECT_THROW(sweep_values_from_range("--range", "75:15:5"), InputError);
  EXPECT_THROW(sweep_values_from_list("--values", "30,,60"), InputError);
  EXPECT_THROW(sweep_values_from_list("--values", "30,abc"), InputError);
  EXPECT_THROW(sweep_values_from_list("--values", "30 45"), InputError);
}

TEST(CliOptions, FullSweepCommandLine) {
  const CliOptions o =
      parse_command_line({"sweep", "small-object-paper", "--param", "plan.stage1.alpha_step_deg", "--values",
                          "30,45", "--param2", "errors.gyro_deg", "--range2", "0.1:0.3:0.1", "--estimator",
                          "paper,refined", "--threads", "2", "--trials", "100", "--seed", "7", "--quiet"});
  EXPECT_EQ(o.command, "sweep");
  EXPECT_EQ(o.param->values.size(), 2u);
  EXPECT_EQ(o.param2->values.size(), 3u);
  EXPECT_EQ(o.estimators, (std::vector<EstimatorKind>{EstimatorKind::Paper, EstimatorKind::Refined}));
  EXPECT_EQ(o.threads, 2u);
  EXPECT_TRUE(o.quiet);
  const Scenario s = resolve_scenario(o);
  EXPECT_EQ(s.trials, 100u);
  EXPECT_EQ(s.seed, 7u);
}

TEST(CliOptions, BadOptionsAreInputErrors) {
  EXPECT_THROW(parse_command_line({"run"}), InputError);
  EXPECT_THROW(parse_command_line({"frobnicate"}), InputError);
  EXPECT_THROW(parse_command_line({"run", "ideal", "--bogus"}), InputError);
  EXPECT_THROW(parse_command_line({"run", "ideal", "--trials", "0"}), InputError);
  EXPECT_THROW(parse_command_line({"run", "ideal", "--trials", "-3"}), InputError);
  EXPECT_THROW(parse_command_line({"run", "ideal", "--estimator", "best"}), InputError);
  EXPECT_THROW(parse_command_line({"run", "ideal", "--set", "novalue"}), InputError);
  EXPECT_THROW(parse_command_line({"sweep", "ideal", "--param", "errors.gyro_deg"}), InputError);
  EXPECT_THROW(parse_command_line({"run", "ideal", "--values", "1,2"}), InputError);
  EXPECT_THROW(resolve_scenario(parse_command_line({"run", "no-such-preset-or-file"})), InputError);
}

TEST(CliOptions, SetOverridesGoThroughValidation) {
  const CliOptions ok =
      parse_command_line({"run", "small-object-paper", "--set", "errors.magnetometer_uT=0.001", "--set",
                          "plan.stage1.alpha_step_deg=45"});
  const Scenario s = resolve_scenario(ok);
  EXPECT_DOUBLE_EQ(s.errors.magnetometer_uT, 0.001);
  EXPECT_DOUBLE_EQ(s.plan.stage1.alpha_step_deg, 45);
  try {
    resolve_scenario(
        parse_command_line({"run", "small-object-paper", "--set", "plan.stage1.alpha_step_deg=0"}));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--set plan.stage1.alpha_step_deg: must be > 0, got 0");
  }
}

TEST(CliCommands, PresetPrintsAParsableScenario) {
  std::ostringstream out;
  EXPECT_EQ(run_command(parse_command_line({"preset", "large-object-paper"}), out), 0);
  EXPECT_EQ(parse_scenario(out.str()).object, ObjectKind::Large);
  std::ostringstream list;
  run_command(parse_command_line({"presets"}), list);
  EXPECT_NE(list.str().find("small-object-conclusion"), std::string::npos);
}
