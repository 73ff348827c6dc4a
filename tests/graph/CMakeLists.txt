file(GLOB graph_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
choros_add_test(test_graph SOURCES ${graph_test_sources} DEPS choros::graph)
