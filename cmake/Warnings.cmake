# choros_warnings: an INTERFACE target every project target links, so the warning policy lives here.
add_library(choros_warnings INTERFACE)
target_compile_options(choros_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wnon-virtual-dtor -Wcast-align -Wunused
  -Woverloaded-virtual -Wnull-dereference -Wimplicit-fallthrough
  # GCC only (clang, used by the fuzz preset, has no -Wshadow=local and warns about unknown options).
  $<$<CXX_COMPILER_ID:GNU>:-Wshadow=local -Wno-maybe-uninitialized>
  # GCC 12 false positives in libstdc++ string concatenation and Eigen fixed-size code.
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict -Wno-stringop-overflow -Wno-array-bounds>)
if(CHOROS_WARNINGS_AS_ERRORS)
  target_compile_options(choros_warnings INTERFACE -Werror)
endif()
