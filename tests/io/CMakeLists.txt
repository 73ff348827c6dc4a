file(GLOB io_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
choros_add_test(test_io SOURCES ${io_test_sources} DEPS choros::io)
