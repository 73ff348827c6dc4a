set(graph_test_sources
  cheapest_edges_test.cpp
  incremental_components_test.cpp
  motion_graph_test.cpp
  pattern_test.cpp
  target_index_test.cpp
)
choros_add_test(test_graph SOURCES ${graph_test_sources} DEPS choros::graph)
