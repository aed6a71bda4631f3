# The Qt-only half of the GUI, built against Qt 6: evidence for the README's "Qt 6-ready".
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

add_library(qt_only_widgets STATIC
  ${ROOT}/widgets/common/column_scroll_area.cpp
  ${ROOT}/widgets/common/event_loop_probe.cpp
  ${ROOT}/widgets/common/redraw_when_shown.cpp
  ${ROOT}/widgets/plots/opengl_renderer.cpp
  ${ROOT}/widgets/plots/param_labels.cpp
  ${ROOT}/widgets/plots/sweep_series.cpp
  ${ROOT}/widgets/results/result_caption.cpp
  ${ROOT}/widgets/results/result_model.cpp
  ${ROOT}/widgets/results/results_panel.cpp
  ${ROOT}/widgets/results/results_panel.ui
  ${ROOT}/widgets/run/background_priority.cpp
  ${ROOT}/widgets/run/run_bar.cpp
  ${ROOT}/widgets/run/run_bar.ui
  ${ROOT}/widgets/run/run_controller.cpp
  ${ROOT}/widgets/run/run_panels.cpp
  ${ROOT}/widgets/scenario/field_editors.cpp
  ${ROOT}/widgets/scenario/scenario_model.cpp
  ${ROOT}/widgets/scenario/scenario_panels.cpp
  ${ROOT}/app/gui/translations.cpp
)
target_include_directories(qt_only_widgets PUBLIC ${ROOT}/widgets ${ROOT}/app)
target_link_libraries(qt_only_widgets PUBLIC compensim::core Qt6::Widgets)
# The same rule as the main build: nothing deprecated before Qt 6.0.
target_compile_definitions(qt_only_widgets PUBLIC QT_DISABLE_DEPRECATED_BEFORE=0x060000)
set_target_properties(qt_only_widgets PROPERTIES AUTOMOC ON AUTOUIC ON)

add_executable(qt6_smoke qt6_smoke.cpp)
target_link_libraries(qt6_smoke PRIVATE qt_only_widgets)
