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

# What an installed copy needs to run the services, under share/gaitdds with
# the source tree's layout (the configurations find the profiles and models
# by relative paths): QoS profiles, configurations, the launcher and its
# helpers, the security templates, the models.
set(gaitdds_share_dir ${CMAKE_INSTALL_DATADIR}/gaitdds)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/deploy/qos ${PROJECT_SOURCE_DIR}/deploy/config ${PROJECT_SOURCE_DIR}/deploy/lib
        ${PROJECT_SOURCE_DIR}/deploy/systemd ${PROJECT_SOURCE_DIR}/deploy/security
        DESTINATION ${gaitdds_share_dir}/deploy USE_SOURCE_PERMISSIONS)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/deploy/launch.sh ${PROJECT_SOURCE_DIR}/deploy/copy-configs.sh
        ${PROJECT_SOURCE_DIR}/deploy/run-demo.sh ${PROJECT_SOURCE_DIR}/deploy/two-host-demo.sh
        DESTINATION ${gaitdds_share_dir}/deploy)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models/sim ${PROJECT_SOURCE_DIR}/models/hugadb
        DESTINATION ${gaitdds_share_dir}/models FILES_MATCHING PATTERN "*.model" PATTERN "*.txt" PATTERN "*.json"
        PATTERN "*.svg")
