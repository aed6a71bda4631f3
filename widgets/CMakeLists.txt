# The widgets, in three libraries over one include root (widgets/: "plots/error_plot.h"):
#   compensim_qt_widgets  Qt Widgets only (qt_only.cmake, also built against Qt 6 by tests/qt6);
#   compensim_plots       the plot classes shared by the desktop application and the headless
#                         report, one drawing path for screen and file: Qwt for 2-D, VTK for the
#                         3-D surface;
#   compensim_widgets     the desktop application's panels that show the plots.
include(${CMAKE_CURRENT_SOURCE_DIR}/qt_only.cmake)
compensim_add_qt_only_library(compensim_qt_widgets Qt::Widgets)

add_library(compensim_plots STATIC
  plots/budget_chart.cpp
  plots/error_plot.cpp
  plots/error_plot_read.cpp
  plots/error_plot_render.cpp
  plots/nice_range.cpp
  plots/plot_style.cpp
  plots/surface_scene.cpp
)
target_link_libraries(compensim_plots PUBLIC compensim_qt_widgets Qt::Svg Qt::PrintSupport Qwt::Qwt
                      VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore VTK::RenderingAnnotation)
set_target_properties(compensim_plots PROPERTIES AUTOMOC ON)
# VTK's object factories (OpenGL renderer and mappers, FreeType text) register through
# definitions on the code that creates the objects: the scene is built here.
target_link_libraries(compensim_plots PUBLIC VTK::RenderingOpenGL2 VTK::RenderingFreeType)
vtk_module_autoinit(TARGETS compensim_plots MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType)

# The desktop application's feature panels that need the plots (a panel and its model side by
# side per folder).
add_library(compensim_widgets STATIC
  budget/budget_controller.cpp
  budget/budget_panel.cpp
  optimize/optimize_controller.cpp
  optimize/optimize_panel.cpp
  plots/plot_panel.cpp
  plots/surface_panel.cpp
)
target_link_libraries(compensim_widgets PUBLIC compensim_plots VTK::GUISupportQt VTK::InteractionStyle)
set_target_properties(compensim_widgets PROPERTIES AUTOMOC ON)
vtk_module_autoinit(TARGETS compensim_widgets MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::GUISupportQt)
