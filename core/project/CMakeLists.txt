choros_add_core_module(project
  SOURCES settings.cpp project.cpp pipeline.cpp
  DEPS choros::analysis choros::synthesis choros::io choros::tempo nlohmann_json::nlohmann_json)
