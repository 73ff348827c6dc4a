# Every cmd_*.cpp is one subcommand; they self-register, so choros-cli links this whole-archive.
# setting_options.cpp: the options of the pipeline settings, generated from the settings table.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
choros_add_core_module(cli SOURCES ${cli_sources}
  DEPS choros::base choros_motion choros_io choros_sample choros_analysis choros_graph
       choros_synthesis choros_tempo choros_project choros_retarget CLI11::CLI11 nlohmann_json::nlohmann_json)
