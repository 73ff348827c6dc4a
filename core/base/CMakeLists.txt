choros_add_core_module(base
  SOURCES result.cpp task.cpp file_util.cpp
  DEPS Threads::Threads)
