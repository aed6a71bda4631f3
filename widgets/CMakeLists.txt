# Plot classes shared by the desktop application and the headless report: one drawing path
# for screen and file. Qt Widgets + Qwt for 2-D, VTK for the 3-D surface.
add_library(compensim_plots STATIC
  plots/budget_chart.cpp
  plots/error_plot.cpp
  plots/nice_range.cpp
  plots/param_labels.cpp
  plots/plot_style.cpp
  plots/surface_scene.cpp
  plots/sweep_series.cpp
)
# One include root for the widgets: "plots/error_plot.h", "scenario/scenario_model.h".
target_include_directories(compensim_plots PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(compensim_plots PUBLIC compensim::core Qt::Widgets Qt::Svg Qt::PrintSupport Qwt::Qwt
                      VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore VTK::RenderingAnnotation)
target_compile_definitions(compensim_plots PUBLIC QT_DISABLE_DEPRECATED_BEFORE=0x060000)
set_target_properties(compensim_plots PROPERTIES AUTOMOC ON)
# VTK's object factories (OpenGL renderer and mappers, FreeType text) register through
# definitions on the code that creates the objects: the scene is built here.
target_link_libraries(compensim_plots PUBLIC VTK::RenderingOpenGL2 VTK::RenderingFreeType)
vtk_module_autoinit(TARGETS compensim_plots MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType)

# The desktop application's feature panels (a panel and its model side by side per folder).
add_library(compensim_widgets STATIC
  budget/budget_controller.cpp
  budget/budget_panel.cpp
  common/column_scroll_area.cpp
  common/event_loop_probe.cpp
  common/redraw_when_shown.cpp
  optimize/optimize_controller.cpp
  optimize/optimize_panel.cpp
  plots/opengl_renderer.cpp
  plots/plot_panel.cpp
  plots/surface_panel.cpp
  results/result_caption.cpp
  results/result_model.cpp
  results/results_panel.cpp
  results/results_panel.ui
  run/background_priority.cpp
  run/run_bar.cpp
  run/run_bar.ui
  run/run_controller.cpp
  run/run_panels.cpp
  scenario/field_editors.cpp
  scenario/scenario_model.cpp
  scenario/scenario_panels.cpp
)
target_link_libraries(compensim_widgets PUBLIC compensim_plots VTK::GUISupportQt VTK::InteractionStyle)
set_target_properties(compensim_widgets PROPERTIES AUTOMOC ON AUTOUIC ON)
vtk_module_autoinit(TARGETS compensim_widgets MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::GUISupportQt)
