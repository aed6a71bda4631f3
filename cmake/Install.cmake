# Installing compensim like a desktop program (docs/install.md): binaries, translations, the
# example scenarios, the Earth-field model, the documentation, a .desktop entry, an icon and AppStream metainfo; and
# CPack's .deb of all that. Kept here, apart from the targets, so the install layout is one list.
include(GNUInstallDirs)

set(COMPENSIM_APP_ID io.github.compensim.Compensim)
set(COMPENSIM_DATADIR ${CMAKE_INSTALL_DATADIR}/compensim)

install(TARGETS compensim-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/scenarios/ DESTINATION ${COMPENSIM_DATADIR}/scenarios
        FILES_MATCHING PATTERN "*.json")
# The Earth-field model in GeographicLib's format and its public-domain notice: every program
# looks for it in ../share/compensim/magnetic beside its binary (docs/earth-field.md).
install(FILES ${PROJECT_SOURCE_DIR}/resources/magnetic/wmm2025.wmm ${PROJECT_SOURCE_DIR}/resources/magnetic/wmm2025.wmm.cof
              ${PROJECT_SOURCE_DIR}/resources/magnetic/README.md
        DESTINATION ${COMPENSIM_DATADIR}/magnetic)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES ${PROJECT_SOURCE_DIR}/resources/desktop/copyright DESTINATION ${CMAKE_INSTALL_DOCDIR})

if(COMPENSIM_BUILD_GUI)
  install(TARGETS compensim compensim-report RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  # The GUI looks for its .qm files beside itself, then in ../share/compensim/translations
  # (app/gui/translations.cpp).
  foreach(language uk ru en)
    install(FILES ${CMAKE_BINARY_DIR}/bin/translations/compensim_${language}.qm
            DESTINATION ${COMPENSIM_DATADIR}/translations)
  endforeach()
  install(FILES ${PROJECT_SOURCE_DIR}/resources/desktop/${COMPENSIM_APP_ID}.desktop
          DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/desktop/${COMPENSIM_APP_ID}.svg
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
  configure_file(${PROJECT_SOURCE_DIR}/resources/desktop/${COMPENSIM_APP_ID}.metainfo.xml
                 ${CMAKE_BINARY_DIR}/${COMPENSIM_APP_ID}.metainfo.xml @ONLY)
  install(FILES ${CMAKE_BINARY_DIR}/${COMPENSIM_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
endif()

# The .deb: `cpack -G DEB` in the build directory (docs/install.md). Its dependencies come from
# dpkg-shlibdeps on the installed binaries, so they name exactly the libraries the build linked.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME compensim)
set(CPACK_PACKAGE_VENDOR "compensim")
set(CPACK_PACKAGE_CONTACT "compensim developers <maintainers@compensim.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
# CPack writes the summary as the first line itself: the rest is the long description.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "Monte Carlo studies, the accuracy limit, error budgets and best-plan search\n for Blednov's method of finding the Earth's field aboard a ferromagnetic carrier.")
# Qt's own dialog texts in Ukrainian and Russian (app/gui/translations.cpp).
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS qttranslations5-l10n)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
include(CPack)
