# Installs gaitdds::core, gaitdds::offline and gaitdds::types as a CMake package, so that other
# applications can `find_package(gaitdds)` from an installed prefix.
include(CMakePackageConfigHelpers)

install(TARGETS gaitdds_core gaitdds_offline gaitdds_types
  EXPORT gaitddsTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

set(gaitdds_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/gaitdds)
install(EXPORT gaitddsTargets NAMESPACE gaitdds:: DESTINATION ${gaitdds_cmake_dir})

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/gaitddsConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/gaitddsConfig.cmake
  INSTALL_DESTINATION ${gaitdds_cmake_dir})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/gaitddsConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/gaitddsConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/gaitddsConfigVersion.cmake
  DESTINATION ${gaitdds_cmake_dir})
