# Most of a clean build is spent parsing the same header-only libraries again
# in every program: CLI11 alone takes about 9 s per file, spdlog/fmt 6 s,
# Eigen 3.5 s, GoogleTest 3 s. A "donor" target precompiles one set of them
# once; the programs of the same kind reuse its header (REUSE_FROM).
#
# GCC only accepts a precompiled header built with the same macros and code
# generation flags, so a donor links exactly the libraries its users link (they
# carry the -D and -f flags) and is built like them (static, not PIC). A user
# whose flags differ still builds correctly, just without the speed-up;
# -Winvalid-pch reports it so that such a mismatch does not go unnoticed.
option(GAITDDS_PRECOMPILED_HEADERS "Precompile the third-party headers shared by the programs" ON)

set(gaitdds_pch_std_headers <algorithm> <array> <chrono> <cmath> <cstdint> <filesystem> <fstream> <map>
    <memory> <optional> <span> <sstream> <string> <vector>)

# gaitdds_add_pch_donor(<kind> LINK <libraries>... HEADERS <headers>...)
function(gaitdds_add_pch_donor kind)
  cmake_parse_arguments(arg "" "" "LINK;HEADERS" ${ARGN})
  if(NOT GAITDDS_PRECOMPILED_HEADERS)
    return()
  endif()
  add_library(gaitdds_pch_${kind} OBJECT ${PROJECT_SOURCE_DIR}/cmake/pch/donor.cpp)
  target_link_libraries(gaitdds_pch_${kind} PRIVATE ${arg_LINK})
  target_precompile_headers(gaitdds_pch_${kind} PRIVATE ${arg_HEADERS} ${gaitdds_pch_std_headers})
  gaitdds_set_warnings(gaitdds_pch_${kind})
endfunction()

# gaitdds_use_pch(<target> <kind>): <target> reuses the donor of that kind.
function(gaitdds_use_pch target kind)
  if(GAITDDS_PRECOMPILED_HEADERS)
    target_precompile_headers(${target} REUSE_FROM gaitdds_pch_${kind})
    target_compile_options(${target} PRIVATE -Winvalid-pch)
  endif()
endfunction()
