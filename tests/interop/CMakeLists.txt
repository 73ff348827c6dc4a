# Interop tests: glTF export checked by the Khronos validator and by Blender, Assimp import, and
# choros-cli convert. The validator and Blender tests FAIL (never skip) when node, the validator's
# node_modules (`npm ci --prefix tests/interop/validator`) or blender are missing.
if(NOT TARGET choros_io)
  return()
endif()
find_program(CHOROS_NODE_EXECUTABLE node)
find_program(CHOROS_BLENDER_EXECUTABLE blender)
file(GLOB interop_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
set(interop_deps choros::io choros::motion choros::base nlohmann_json::nlohmann_json assimp::assimp)
foreach(module sample synthesis)
  if(TARGET choros_${module})
    list(APPEND interop_deps choros_${module})
  endif()
endforeach()
choros_add_test(test_interop
  SOURCES ${interop_test_sources} interop_util.cpp gltf_eval.cpp ${PROJECT_SOURCE_DIR}/tests/cli/cli_runner.cpp
  DEPS ${interop_deps}
  PROPERTIES TIMEOUT 900)
target_include_directories(test_interop PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
target_compile_definitions(test_interop PRIVATE
  CHOROS_NODE_EXECUTABLE="${CHOROS_NODE_EXECUTABLE}"
  CHOROS_BLENDER_EXECUTABLE="${CHOROS_BLENDER_EXECUTABLE}"
  CHOROS_INTEROP_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
foreach(module sample synthesis)
  if(TARGET choros_${module})
    string(TOUPPER ${module} upper)
    target_compile_definitions(test_interop PRIVATE CHOROS_HAVE_${upper}=1)
  endif()
endforeach()
# The convert tests run bin/choros-cli: build it too (`--target test_interop choros-cli`).
