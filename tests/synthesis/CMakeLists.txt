# Unit tests of the synthesis module (every *_test.cpp here, beat sync included) and end-to-end
# tests on the sample dance and real takes (*_e2e.cpp), which also need the sample, analysis and io
# modules.
set(synthesis_test_sources
  assembly_test.cpp
  beat_sync_test.cpp
  fidelity_e2e.cpp
  loop_e2e.cpp
  root_motion_e2e.cpp
  stitching_test.cpp
  synthesis_e2e.cpp
  transitions_e2e.cpp
  walk_test.cpp
)
choros_add_test(test_synthesis SOURCES ${synthesis_test_sources}
  DEPS choros::synthesis choros_sample choros_analysis choros_io)
