choros_add_test(test_analysis
  SOURCES signals_test.cpp period_test.cpp segmentation_test.cpp segmentation_search_test.cpp
          pin_edits_test.cpp pin_edit_count_change_test.cpp pin_feasibility_test.cpp real_takes_test.cpp sample_dance_test.cpp worker_memory_test.cpp
  DEPS choros::analysis choros_io choros_sample)
