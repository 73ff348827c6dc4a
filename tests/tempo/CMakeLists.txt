choros_add_test(test_tempo
  SOURCES audio_file_test.cpp tempo_test.cpp real_music_test.cpp aubio_crosscheck_test.cpp
          click_track.cpp
  DEPS choros::tempo PkgConfig::AUBIO)
