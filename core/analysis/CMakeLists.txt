# Period count and optimal temporal segmentation (ALGORITHM.md sections 1-3).
choros_add_core_module(analysis
  SOURCES signals.cpp period.cpp periodicity.cpp distance_table.cpp segmentation.cpp segmentation_search.cpp segmentation_reference.cpp pin_edits.cpp pin_feasibility.cpp
  DEPS choros::motion PkgConfig::FFTW3 Threads::Threads)
