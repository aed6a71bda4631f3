add_executable(compensim_report_tests test_report.cpp test_report_folder.cpp)
target_link_libraries(compensim_report_tests PRIVATE compensim::core Qt::Gui nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(compensim_report_tests PRIVATE COMPENSIM_CLI="$<TARGET_FILE:compensim-cli>")
add_dependencies(compensim_report_tests compensim-cli compensim-report)
gtest_discover_tests(compensim_report_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES ENVIRONMENT_MODIFICATION "DISPLAY=unset:;WAYLAND_DISPLAY=unset:" TIMEOUT 300)

# The one results table behind the CLI's text, the report's HTML and the GUI's table.
add_executable(compensim_result_table_tests test_result_table_writers.cpp)
target_link_libraries(compensim_result_table_tests PRIVATE compensim_report_lib compensim_cli_lib GTest::gtest)
gtest_discover_tests(compensim_result_table_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 300)
