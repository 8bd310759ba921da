# Generates the topic types from gaitdds.idl with fastddsgen at build time and
# builds them into gaitdds_types (exported as gaitdds::types).
find_program(FASTDDSGEN_EXECUTABLE fastddsgen REQUIRED)

set(idl_file ${CMAKE_CURRENT_SOURCE_DIR}/gaitdds.idl)
set(generated_dir ${CMAKE_CURRENT_BINARY_DIR}/include/gaitdds/msg)
set(generated_sources
  ${generated_dir}/gaitdds.cxx
  ${generated_dir}/gaitddsPubSubTypes.cxx)
set(generated_headers
  ${generated_dir}/gaitdds.h
  ${generated_dir}/gaitddsPubSubTypes.h)

add_custom_command(
  OUTPUT ${generated_sources} ${generated_headers}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${generated_dir}
  COMMAND ${FASTDDSGEN_EXECUTABLE} -replace -d ${generated_dir} ${idl_file}
  DEPENDS ${idl_file}
  COMMENT "fastddsgen: generating gaitdds topic types"
  VERBATIM)

add_library(gaitdds_types ${generated_sources})
add_library(gaitdds::types ALIAS gaitdds_types)
set_target_properties(gaitdds_types PROPERTIES
  EXPORT_NAME types
  POSITION_INDEPENDENT_CODE ON)
# Generated code: not ours to fix, so no -Werror here.
target_compile_options(gaitdds_types PRIVATE -w)
target_include_directories(gaitdds_types SYSTEM PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(gaitdds_types PUBLIC fastcdr fastrtps)

# The IDL text itself, for recorders that store it as the MCAP schema of every
# channel (encoding omgidl), so Foxglove can decode the CDR messages.
file(READ ${idl_file} GAITDDS_IDL_TEXT)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${idl_file})
configure_file(gaitdds_idl.hpp.in ${generated_dir}/gaitdds_idl.hpp @ONLY)
list(APPEND generated_headers ${generated_dir}/gaitdds_idl.hpp)

install(FILES ${generated_headers} ${idl_file}
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/gaitdds/msg)
