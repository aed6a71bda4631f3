add_executable(compensim_core_tests
  test_accuracy_limit.cpp
  test_error_budget.cpp
  test_angle_grid.cpp
  test_scenario.cpp
  test_simulator.cpp
  test_estimators.cpp
  test_least_squares.cpp
  test_statistics.cpp
  test_monte_carlo.cpp
  test_sweep.cpp
  test_result_io.cpp
  test_cli_options.cpp
  test_plan_search.cpp
)
target_link_libraries(compensim_core_tests PRIVATE compensim::core compensim_cli_lib GTest::gtest_main)
target_compile_definitions(compensim_core_tests PRIVATE COMPENSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(compensim_core_tests DISCOVERY_TIMEOUT 60)

# The CLI contract (exit codes, stdout purity), run against the real binary.
add_test(NAME cli.contract
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_contract.sh $<TARGET_FILE:compensim-cli>)
