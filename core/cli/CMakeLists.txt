# Every cmd_*.cpp is one subcommand; they self-register, so choros-cli links this whole-archive.
# setting_options.cpp: the options of the pipeline settings, generated from the settings table.
set(cli_sources
  character_output.cpp
  cmd_convert.cpp
  cmd_info.cpp
  cmd_retarget.cpp
  cmd_sample.cpp
  cmd_segment.cpp
  cmd_synth.cpp
  cmd_tempo.cpp
  command.cpp
  setting_options.cpp
)
choros_add_core_module(cli SOURCES ${cli_sources}
  DEPS choros::base choros_motion choros_io choros_sample choros_analysis choros_graph
       choros_synthesis choros_tempo choros_project choros_retarget CLI11::CLI11 nlohmann_json::nlohmann_json)
