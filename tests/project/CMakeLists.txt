choros_add_test(test_project SOURCES project_test.cpp project_character_test.cpp settings_test.cpp
  pipeline_test.cpp beat_grid_real_music_test.cpp
  DEPS choros::project choros::sample choros_test_click_track)
# The staged pipeline (core/project/staged_pipeline.h).
target_sources(test_project PRIVATE staged_pipeline_test.cpp)
