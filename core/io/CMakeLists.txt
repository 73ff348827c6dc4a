# File formats: BVH (own parser and writer), glTF/GLB export (tinygltf), import through Assimp.
file(GLOB io_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
choros_add_core_module(io
  SOURCES ${io_sources}
  DEPS choros::motion nlohmann_json::nlohmann_json)
target_link_libraries(choros_io PRIVATE assimp::assimp choros_tinygltf)
