choros_add_test(test_project SOURCES project_test.cpp project_character_test.cpp settings_test.cpp
  pipeline_test.cpp beat_grid_real_music_test.cpp
  DEPS choros::project choros::sample choros_test_click_track)
# The staged pipeline and its caches (core/project/staged_pipeline.h, segmentation_cache.h,
# music_analysis_cache.h).
target_sources(test_project PRIVATE staged_pipeline_test.cpp segmentation_cache_test.cpp
  music_analysis_cache_test.cpp)
