choros_add_test(test_project SOURCES project_test.cpp settings_test.cpp pipeline_test.cpp beat_grid_real_music_test.cpp
  DEPS choros::project choros::sample choros_test_click_track)
