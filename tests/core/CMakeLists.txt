add_executable(compensim_core_tests
  test_accuracy_limit.cpp
  test_error_budget.cpp
  test_angle_grid.cpp
  test_scenario.cpp
  test_scenario_fields.cpp
  test_simulator.cpp
  test_estimators.cpp
  test_least_squares.cpp
  test_statistics.cpp
  test_monte_carlo.cpp
  test_sweep.cpp
  test_result_io.cpp
  test_cli_options.cpp
  test_plan_search.cpp
  test_file_io.cpp
  test_sweep_stream.cpp
  test_quantities.cpp
  test_cli_output.cpp
)
target_link_libraries(compensim_core_tests PRIVATE compensim::core compensim_cli_lib GTest::gtest_main)
target_compile_definitions(compensim_core_tests PRIVATE COMPENSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(compensim_core_tests DISCOVERY_TIMEOUT 60)

# The CLI contract (exit codes, stdout purity), run against the real binary.
add_test(NAME cli.contract
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_contract.sh $<TARGET_FILE:compensim-cli>)

# The stated limits (docs/limits.md) at the limit and past it, a failed thread start, and
# writes to a full device, against the real binary.
add_test(NAME cli.limits
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_limits.sh $<TARGET_FILE:compensim-cli>)
# Output and input files of the CLI (docs/cli.md, "Input and output files"): atomic replacement,
# devices, FIFOs and symlinks written in place, refusals before the study, bounded sweeps.
add_test(NAME cli.files
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_files.sh $<TARGET_FILE:compensim-cli>)
