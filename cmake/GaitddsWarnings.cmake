# Warnings are errors for every target gaitdds writes itself. Generated DDS type
# code is compiled without them (see idl/CMakeLists.txt).
function(gaitdds_set_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion
    -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual -Wnull-dereference
    -Werror)
endfunction()
