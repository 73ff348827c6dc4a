# Unit tests of the synthesis module (every *_test.cpp here, beat sync included). End-to-end tests
# on the sample dance and real takes (*_e2e.cpp) need the sample, analysis and io modules.
file(GLOB synthesis_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
set(synthesis_test_deps choros::synthesis)
if(TARGET choros_sample AND TARGET choros_analysis AND TARGET choros_io)
  file(GLOB synthesis_e2e_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_e2e.cpp)
  list(APPEND synthesis_test_sources ${synthesis_e2e_sources})
  list(APPEND synthesis_test_deps choros_sample choros_analysis choros_io)
endif()
choros_add_test(test_synthesis SOURCES ${synthesis_test_sources} DEPS ${synthesis_test_deps})
