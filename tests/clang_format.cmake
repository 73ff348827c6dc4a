# Fails if a C++ file of the tree differs from what clang-format makes of it (.clang-format: Google
# base, 100 columns); names the files. Run `clang-format -i FILE...` to fix them.
find_program(CLANG_FORMAT NAMES clang-format clang-format-14 REQUIRED)
file(GLOB_RECURSE sources RELATIVE ${ROOT_DIR}
  ${ROOT_DIR}/core/*.cpp ${ROOT_DIR}/core/*.h ${ROOT_DIR}/ui/*.cpp ${ROOT_DIR}/ui/*.h
  ${ROOT_DIR}/app/*.cpp ${ROOT_DIR}/app/*.h ${ROOT_DIR}/bench/*.cpp ${ROOT_DIR}/bench/*.h
  ${ROOT_DIR}/tests/*.cpp ${ROOT_DIR}/tests/*.h ${ROOT_DIR}/fuzz/*.cpp ${ROOT_DIR}/fuzz/*.h)
set(unformatted "")
foreach(source ${sources})
  execute_process(COMMAND ${CLANG_FORMAT} --dry-run -Werror ${source}
                  WORKING_DIRECTORY ${ROOT_DIR} RESULT_VARIABLE status OUTPUT_QUIET ERROR_QUIET)
  if(NOT status EQUAL 0)
    list(APPEND unformatted ${source})
  endif()
endforeach()
if(unformatted)
  string(REPLACE ";" " " unformatted "${unformatted}")
  message(FATAL_ERROR "not clang-formatted (run: clang-format -i ${unformatted})")
endif()
list(LENGTH sources count)
message(STATUS "checked ${count} files: all clang-formatted")
