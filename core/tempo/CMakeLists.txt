choros_add_core_module(tempo
  SOURCES audio_file.cpp onset_envelope.cpp tempo_estimator.cpp beat_tracker.cpp tempo.cpp
  DEPS choros::base PkgConfig::SNDFILE PkgConfig::FFTW3)
