# The desktop application. It links Qt, Qwt and VTK's Qt widget — never OSMesa.
add_library(compensim_gui_lib STATIC main_window.cpp translations.cpp)
target_include_directories(compensim_gui_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(compensim_gui_lib PUBLIC compensim_widgets)
set_target_properties(compensim_gui_lib PROPERTIES AUTOMOC ON)

add_executable(compensim main.cpp)
target_link_libraries(compensim PRIVATE compensim_gui_lib)
vtk_module_autoinit(TARGETS compensim MODULES VTK::RenderingOpenGL2 VTK::GUISupportQt VTK::InteractionStyle)

# Ukrainian and Russian (the papers' languages), compiled by lrelease into bin/translations/.
set(COMPENSIM_TS_FILES ${PROJECT_SOURCE_DIR}/translations/compensim_uk.ts ${PROJECT_SOURCE_DIR}/translations/compensim_ru.ts)
set_source_files_properties(${COMPENSIM_TS_FILES} PROPERTIES OUTPUT_LOCATION ${CMAKE_BINARY_DIR}/bin/translations)
qt_add_translation(COMPENSIM_QM_FILES ${COMPENSIM_TS_FILES})
add_custom_target(compensim_translations ALL DEPENDS ${COMPENSIM_QM_FILES})
add_dependencies(compensim compensim_translations)
