# Fuzz targets (docs/testing.md, "Sanitizers and fuzzing"). With COMPENSIM_LIBFUZZER (clang, in the
# sanitizer build) each target is a libFuzzer binary and its test replays the seed corpus, then
# fuzzes for COMPENSIM_FUZZ_SECONDS; otherwise the same harness links a corpus replayer and its
# test replays the seed corpus only.
set(COMPENSIM_FUZZ_SECONDS 60 CACHE STRING "Seconds of libFuzzer fuzzing per target in its test")

set(fuzz_targets scenario override sweep_values cli_options study)
foreach(target IN LISTS fuzz_targets)
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  if(COMPENSIM_LIBFUZZER)
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    # New inputs go to a directory in the build tree; the seed corpus in the source tree is read
    # only. A finding is written under fuzz-artifacts/ and fails the test.
    set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus-${target})
    file(MAKE_DIRECTORY ${work} ${CMAKE_CURRENT_BINARY_DIR}/fuzz-artifacts)
    add_test(NAME fuzz.${target}
             COMMAND fuzz_${target} -max_total_time=${COMPENSIM_FUZZ_SECONDS} -timeout=20 -rss_limit_mb=2048
                     -max_len=4096 -print_final_stats=1
                     -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/fuzz-artifacts/${target}- ${work} ${corpus})
    math(EXPR fuzz_timeout "${COMPENSIM_FUZZ_SECONDS} + 300")
    set_tests_properties(fuzz.${target} PROPERTIES TIMEOUT ${fuzz_timeout})
  else()
    add_executable(fuzz_${target} fuzz_${target}.cpp replay_main.cpp)
    add_test(NAME fuzz.${target}.corpus COMMAND fuzz_${target} ${corpus})
  endif()
  target_include_directories(fuzz_${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(fuzz_${target} PRIVATE compensim::core compensim_cli_lib)
endforeach()
