choros_add_core_module(base
  SOURCES result.cpp task.cpp file_util.cpp fftw_lock.cpp utf8.cpp limits.cpp
  DEPS Threads::Threads)
