# Synthesis: snake walk, assembly, stitching filter, metrics and the whole pipeline. Sources are
# globbed because beat sync (beat_sync.cpp) lives here too.
file(GLOB synthesis_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
choros_add_core_module(synthesis
  SOURCES ${synthesis_sources}
  DEPS choros::graph PkgConfig::FFTW3)
