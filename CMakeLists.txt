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
option(COMPENSIM_BUILD_GUI "Build the Qt/Qwt/VTK parts: plots, the desktop application and the report" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)

add_compile_options(-Wall -Wextra)

# The sanitizer build (docs/testing.md): ASan + UBSan over everything built, any
# finding fatal. COMPENSIM_LIBFUZZER (clang only) adds libFuzzer's coverage instrumentation so
# that tests/fuzz builds fuzzers instead of corpus replayers.
option(COMPENSIM_SANITIZE "Build with -fsanitize=address,undefined, every finding fatal" OFF)
option(COMPENSIM_LIBFUZZER "Build tests/fuzz as libFuzzer targets (clang; with COMPENSIM_SANITIZE)" OFF)
if(COMPENSIM_SANITIZE)
  set(sanitize_flags -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(${sanitize_flags})
  add_link_options(${sanitize_flags})
endif()
if(COMPENSIM_LIBFUZZER)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "COMPENSIM_LIBFUZZER needs clang (libFuzzer); got ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

if(COMPENSIM_BUILD_GUI)
  # Debian's VTK 9.1 configuration fails on VTK::mpi unless MPI is found first.
  find_package(MPI REQUIRED COMPONENTS C CXX)
  find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel RenderingCore RenderingOpenGL2
               RenderingAnnotation RenderingFreeType IOImage InteractionStyle GUISupportQt)
  # One process holds one Qt: the one VTK's Qt module is built for (VTK_QT_VERSION), so Qt 6
  # where VTK is built for Qt 6, and Qt 5.15 on Debian 12/13, even with qt6-base-dev installed
  # beside it (docs/code.md §2). Qwt must then be a build for the same Qt.
  set(QT_VERSION_MAJOR ${VTK_QT_VERSION})
  find_package(QT NAMES Qt${QT_VERSION_MAJOR} REQUIRED COMPONENTS Widgets)
  find_package(Qt${QT_VERSION_MAJOR} 5.15 REQUIRED COMPONENTS Widgets Svg PrintSupport Test LinguistTools)
  if(QT_VERSION_MAJOR EQUAL 6)
    find_package(Qwt 6.2 REQUIRED)  # the first Qwt for Qt 6
  else()
    find_package(Qwt 6.1 REQUIRED)
  endif()
  message(STATUS "compensim GUI: Qt ${Qt${QT_VERSION_MAJOR}_VERSION} (VTK's), Qwt ${Qwt_VERSION} (${Qwt_LIBRARY})")
  find_package(OpenGL REQUIRED)
  find_library(OSMESA_LIBRARY NAMES OSMesa REQUIRED)  # headless report only, never the GUI
endif()

add_subdirectory(core)
if(COMPENSIM_BUILD_GUI)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)

include(Install)

if(COMPENSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(COMPENSIM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
