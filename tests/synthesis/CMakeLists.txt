# Unit tests of the synthesis module (every *_test.cpp here, beat sync included) and end-to-end
# tests on the sample dance and real takes (*_e2e.cpp), which also need the sample, analysis and io
# modules.
file(GLOB synthesis_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/*_e2e.cpp)
choros_add_test(test_synthesis SOURCES ${synthesis_test_sources}
  DEPS choros::synthesis choros_sample choros_analysis choros_io)
