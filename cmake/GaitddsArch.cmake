# The networks' matrix-vector products are the hot path of the estimator and
# classifier; -march=native lets Eigen use the widest vector unit the machine
# has (AVX-512 on the development VMs). It applies to every target of the
# build, because Eigen objects cross library boundaries and all translation
# units must agree on vector width and alignment. The installed package does
# not pass the flag on: gaitdds::core fixes Eigen's alignment instead
# (core/CMakeLists.txt), so a consumer may build for any x86-64 CPU. Turn it
# off to build binaries for a different (older) CPU than the build machine.
if(GAITDDS_NATIVE_ARCH)
  add_compile_options(-march=native)
endif()

# GCC before 12.3 reports false "(may be) used uninitialized" warnings inside
# its own AVX-512 intrinsics headers when Eigen inlines them (GCC bug 105593).
if(GAITDDS_NATIVE_ARCH AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 12.3)
  add_compile_options(-Wno-maybe-uninitialized -Wno-uninitialized)
endif()
