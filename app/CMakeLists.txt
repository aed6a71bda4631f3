add_subdirectory(cli)
if(COMPENSIM_BUILD_GUI)
  add_subdirectory(report)
endif()
