# One CI build runs the whole suite with ASan + UBSan (GAITDDS_SANITIZE=ON).
# Flags go on every target of the build, so that instrumented and plain code
# never mix inside gaitdds itself.
if(GAITDDS_SANITIZE)
  set(gaitdds_sanitizer_flags -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(${gaitdds_sanitizer_flags})
  add_link_options(${gaitdds_sanitizer_flags})
endif()
