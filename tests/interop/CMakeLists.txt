# Interop tests: glTF export checked by the Khronos validator and by Blender, FBX export by Blender
# and Assimp, Assimp import, and choros-cli convert. The validator and Blender tests FAIL (never
# skip) when node, the validator's node_modules (`npm ci --prefix tests/interop/validator`) or
# blender are missing.
find_program(CHOROS_NODE_EXECUTABLE node)
find_program(CHOROS_BLENDER_EXECUTABLE blender)
find_program(CHOROS_ASSIMP_EXECUTABLE assimp)
set(interop_test_sources
  assimp_reader_test.cpp
  blender_test.cpp
  character_assimp_export_test.cpp
  character_export_test.cpp
  cli_convert_test.cpp
  fbx_export_test.cpp
  gltf_validator_test.cpp
  gltf_writer_test.cpp
)
choros_add_test(test_interop
  SOURCES ${interop_test_sources} interop_util.cpp gltf_eval.cpp ${PROJECT_SOURCE_DIR}/tests/cli/cli_runner.cpp
    ${PROJECT_SOURCE_DIR}/tests/retarget/mesh_compare.cpp
  DEPS choros::io choros::motion choros::base choros_sample choros_synthesis choros_retarget nlohmann_json::nlohmann_json
       assimp::assimp
  LABEL interop
  PROPERTIES TIMEOUT 900)
target_include_directories(test_interop PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli
  ${PROJECT_SOURCE_DIR}/tests/retarget)
target_compile_definitions(test_interop PRIVATE
  CHOROS_NODE_EXECUTABLE="${CHOROS_NODE_EXECUTABLE}"
  CHOROS_BLENDER_EXECUTABLE="${CHOROS_BLENDER_EXECUTABLE}"
  CHOROS_ASSIMP_EXECUTABLE="${CHOROS_ASSIMP_EXECUTABLE}"
  CHOROS_INTEROP_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(test_interop choros-cli)  # the convert tests run bin/choros-cli
