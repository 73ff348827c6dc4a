# Retargeting: characters, joint maps, retargeting onto characters and skeletons (real takes from
# ../shared/data where present).
file(GLOB retarget_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
choros_add_test(test_retarget SOURCES ${retarget_test_sources}
  DEPS choros::retarget choros_io choros_synthesis choros_sample)
