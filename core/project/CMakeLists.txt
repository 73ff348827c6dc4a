choros_add_core_module(project
  SOURCES settings.cpp project.cpp pipeline.cpp staged_pipeline.cpp segmentation_cache.cpp
    music_analysis_cache.cpp
  DEPS choros::analysis choros::synthesis choros::io choros::tempo choros::retarget
    nlohmann_json::nlohmann_json)
