# choros-bench: every bench/*.cpp is one group of Google Benchmarks in a single executable.
set(bench_sources
  bench_bvh.cpp
  bench_pin_edits.cpp
  bench_retarget.cpp
  bench_segmentation.cpp
  bench_segmentation_cache.cpp
  bench_segmentation_long.cpp
  bench_synthesis.cpp
  bench_synthesis_many_takes.cpp
)
add_executable(choros-bench ${bench_sources})
target_link_libraries(choros-bench PRIVATE
  choros_base choros_motion choros_io choros_sample choros_analysis choros_graph choros_synthesis
  choros_tempo choros_project choros_retarget choros_cli
  benchmark::benchmark benchmark::benchmark_main assimp::assimp choros_warnings)
target_compile_definitions(choros-bench PRIVATE CHOROS_SHARED_DIR="${CHOROS_SHARED_DIR}")
