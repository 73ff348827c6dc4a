choros_add_core_module(project
  SOURCES project.cpp
  DEPS choros::analysis choros::synthesis nlohmann_json::nlohmann_json)
