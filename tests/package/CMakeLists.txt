# The .deb builds, resolves its dependencies, carries the desktop files and runs (docs/install.md).
add_test(NAME package.deb COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deb_package.sh ${CMAKE_BINARY_DIR})
set_tests_properties(package.deb PROPERTIES TIMEOUT 300)
