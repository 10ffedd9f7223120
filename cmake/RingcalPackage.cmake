# The desktop integration installed with the workbench (its launcher, its icon in the hicolor
# theme, the .ringcal session file type), and the Debian package `cpack -G DEB` makes from the
# install rules (packaging/make-deb.sh). Debian's shared-mime-info, desktop-file-utils and
# hicolor-icon-theme triggers register the launcher, icon and file type on installation.
if(RINGCAL_BUILD_GUI)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/ringcal.desktop DESTINATION share/applications)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/ringcal-mime.xml
    DESTINATION share/mime/packages RENAME ringcal.xml)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/ringcal.svg
    DESTINATION share/icons/hicolor/scalable/apps)
  foreach(size 32 64 256)
    install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/ringcal-${size}.png
      DESTINATION share/icons/hicolor/${size}x${size}/apps RENAME ringcal.png)
  endforeach()
endif()
# The sample dataset, for both programs (ringcal-gui --sample looks beside its binary first).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/sample DESTINATION share/ringcal)
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/docs/formats.md
  ${PROJECT_SOURCE_DIR}/docs/simulator.md
  DESTINATION share/doc/ringcal)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME ringcal)
set(CPACK_PACKAGE_VENDOR ringcal)
set(CPACK_PACKAGE_CONTACT "ringcal developers <ringcal@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_DESCRIPTION
  "ringcal finds the rigid transform between a multi-layer lidar and a camera from six or more \
poses of a board with a printed black ring around a hole: the ringcal-gui workbench and the \
scriptable ringcal command line, with a sample dataset in /usr/share/ringcal/sample.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # ringcal_VERSION_ARCH.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# Depends from the shared libraries the programs link (dpkg-shlibdeps), so apt installs them.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_STRIP_FILES ON)  # the build is RelWithDebInfo; users get the programs without it
set(CPACK_OUTPUT_FILE_PREFIX ${CMAKE_BINARY_DIR}/packages)
include(CPack)
