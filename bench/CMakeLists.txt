# choros-bench: every bench/*.cpp is one group of Google Benchmarks in a single executable.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(choros-bench ${bench_sources})
target_link_libraries(choros-bench PRIVATE
  choros_base choros_motion choros_io choros_sample choros_analysis choros_graph choros_synthesis
  choros_tempo choros_project choros_retarget choros_cli
  benchmark::benchmark benchmark::benchmark_main assimp::assimp choros_warnings)
target_compile_definitions(choros-bench PRIVATE CHOROS_SHARED_DIR="${CHOROS_SHARED_DIR}")
