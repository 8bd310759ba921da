# Warnings are errors for every target gaitdds writes itself. Generated DDS type
# code is compiled without them (see idl/CMakeLists.txt).
# -Wnull-dereference is left out: with GCC 12 at -O3 it fires inside
# libstdc++'s streambuf for any std::istreambuf_iterator (false positive).
function(gaitdds_set_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion
    -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual
    -Werror)
endfunction()
