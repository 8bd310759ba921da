// The one source of each precompiled-header donor target: it exists so that
// CMake has a translation unit to build the donor's header with (see
// cmake/GaitddsPrecompiledHeaders.cmake).
