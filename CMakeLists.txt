cmake_minimum_required(VERSION 3.25)
# C is enabled too: Debian's VTK/MPI configuration needs it (README, "Build notes").
project(compensim VERSION 0.1.0 DESCRIPTION "Monte Carlo accuracy studies of magnetic compensation methods"
        LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

option(COMPENSIM_BUILD_TESTS "Build the test suite" ON)
option(COMPENSIM_BUILD_BENCHMARKS "Build the Google Benchmark target" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)

add_compile_options(-Wall -Wextra)

add_subdirectory(core)
add_subdirectory(app)

if(COMPENSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(COMPENSIM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
