add_executable(compensim_report_tests test_report.cpp test_report_folder.cpp)
target_link_libraries(compensim_report_tests PRIVATE compensim::core Qt::Gui nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(compensim_report_tests PRIVATE COMPENSIM_CLI="$<TARGET_FILE:compensim-cli>")
add_dependencies(compensim_report_tests compensim-cli compensim-report)
gtest_discover_tests(compensim_report_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES ENVIRONMENT_MODIFICATION "DISPLAY=unset:;WAYLAND_DISPLAY=unset:" TIMEOUT 300)
