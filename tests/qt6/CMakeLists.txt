# The Qt-only half of the GUI, built against Qt 6: evidence for "Qt 6-ready" (docs/code.md §2).
# A project of its own, because one process (and one CMake build) holds one Qt, and the main
# build takes VTK's (Qt 5 on Debian). Qwt and VTK are left out: Debian builds them for Qt 5
# only. Run by scripts/check-qt6.sh (CTest: qt6.qt_only_half), skipped without Qt 6.
cmake_minimum_required(VERSION 3.25)
project(compensim_qt6_check LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

find_package(Qt6 6.2 REQUIRED COMPONENTS Widgets)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)

set(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../..)
add_subdirectory(${ROOT}/core core)

# The Qt-only library as the main build defines it (widgets/qt_only.cmake), against Qt 6.
include(${ROOT}/widgets/qt_only.cmake)
compensim_add_qt_only_library(qt_only_widgets Qt6::Widgets)

# The GUI's translations loader (app/gui), compiled against Qt 6 too.
add_executable(qt6_smoke qt6_smoke.cpp ${ROOT}/app/gui/translations.cpp)
target_include_directories(qt6_smoke PRIVATE ${ROOT}/app)
target_link_libraries(qt6_smoke PRIVATE qt_only_widgets)
