# Synthesis: snake walk, assembly, stitching filter, metrics and the whole pipeline. Sources are
# globbed because beat sync (beat_sync.cpp) lives here too.
set(synthesis_sources
  assembly.cpp
  beat_sync.cpp
  channel_layout.cpp
  contacts.cpp
  fidelity.cpp
  foot_lock.cpp
  loop.cpp
  metrics.cpp
  root_motion.cpp
  source_analysis.cpp
  stitching.cpp
  synthesize.cpp
  transitions.cpp
  walk.cpp
)
choros_add_core_module(synthesis
  SOURCES ${synthesis_sources}
  DEPS choros::graph PkgConfig::FFTW3)
