# The headless report: Qwt figures on Qt's offscreen platform, VTK figures through OSMesa.
add_library(compensim_report_lib STATIC headless_vtk.cpp report_builder.cpp)
target_include_directories(compensim_report_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# report_builder.cpp names output.h and optimize_command.h; what it uses of them (the file
# writer, search_spec) is defined in compensim_app_common, so only the headers are found here.
target_include_directories(compensim_report_lib PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../cli)
target_link_libraries(compensim_report_lib PUBLIC compensim_plots compensim_app_common ${OSMESA_LIBRARY}
                      VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::IOImage)

# OSMesa before VTK, and the glX shim in this executable only (README, "Headless rendering").
add_executable(compensim-report main.cpp osmesa_glx_shim.cpp)
target_link_libraries(compensim-report PRIVATE ${OSMESA_LIBRARY} compensim_report_lib)
vtk_module_autoinit(TARGETS compensim_report_lib MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType)
