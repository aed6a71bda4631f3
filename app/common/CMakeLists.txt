# What compensim-cli and compensim-report share (docs/cli.md): the command line's options and
# their parsing, the exit status, progress on stderr, the best-plan search spec, and writing
# result files. The report links this library, never compensim_cli_lib.
find_package(CLI11 2.1 CONFIG REQUIRED)  # header-only; Debian libcli11-dev

add_library(compensim_app_common STATIC
  cli_options.cpp
  exit_status.cpp
  progress_reporter.cpp
  search_options.cpp
  # Writing result files is shared too; the file still lives beside the CLI's printing.
  ${CMAKE_CURRENT_SOURCE_DIR}/../cli/output.cpp
)
target_include_directories(compensim_app_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(compensim_app_common PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../cli)
target_link_libraries(compensim_app_common PUBLIC compensim::core PRIVATE CLI11::CLI11)
