# Motion graph: patterns of the takes as nodes, transition costs from forward kinematics.
choros_add_core_module(graph
  SOURCES pattern.cpp scc.cpp target_index.cpp cheapest_edges.cpp motion_graph.cpp
  DEPS choros::motion)
