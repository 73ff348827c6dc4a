# Thin executables: all logic lives in core/ (choros_cli) and ui/ (choros_ui).
add_executable(choros-cli cli_main.cpp)
target_link_libraries(choros-cli PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,choros_cli>" choros_warnings)
if(CHOROS_BUILD_UI)
  add_executable(choros main.cpp)
  target_link_libraries(choros PRIVATE choros_ui choros_warnings)
endif()
