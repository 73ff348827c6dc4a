# Click tracks with known beats (click_track.h), shared by every test that needs ground-truth audio.
add_library(choros_test_click_track STATIC click_track.cpp)
target_include_directories(choros_test_click_track PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(choros_test_click_track PUBLIC PkgConfig::SNDFILE PRIVATE choros_warnings)

choros_add_test(test_tempo
  SOURCES audio_file_test.cpp tempo_test.cpp real_music_test.cpp aubio_crosscheck_test.cpp
  DEPS choros::tempo choros_test_click_track PkgConfig::AUBIO)
