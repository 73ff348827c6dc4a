choros_add_core_module(sample
  SOURCES sample_dance.cpp sample_figures.cpp sample_rig.cpp
  DEPS choros::motion)
