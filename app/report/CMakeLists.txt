# The headless report: Qwt figures on Qt's offscreen platform, VTK figures through OSMesa.
add_library(compensim_report_lib STATIC headless_vtk.cpp report_builder.cpp report_folder.cpp report_html.cpp
            report_studies.cpp report_tables.cpp)
target_include_directories(compensim_report_lib PUBLIC ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(compensim_report_lib PUBLIC compensim_plots_qwt compensim_view3d compensim_app_common ${OSMESA_LIBRARY}
                      VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::IOImage)

# OSMesa before VTK, and the glX shim in this executable only (docs/report.md, "Headless rendering").
add_executable(compensim-report main.cpp osmesa_glx_shim.cpp)
target_link_libraries(compensim-report PRIVATE ${OSMESA_LIBRARY} compensim_report_lib)
vtk_module_autoinit(TARGETS compensim_report_lib MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType)
