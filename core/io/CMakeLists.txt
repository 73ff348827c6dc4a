# File formats: BVH (own parser and writer), glTF/GLB export (tinygltf), binary FBX export (own
# writer), import through Assimp.
set(io_sources
  assimp_reader.cpp
  bvh_reader.cpp
  bvh_writer.cpp
  clip_io.cpp
  fbx_records.cpp
  fbx_writer.cpp
  gltf_buffers.cpp
  gltf_writer.cpp
)
choros_add_core_module(io
  SOURCES ${io_sources}
  DEPS choros::motion nlohmann_json::nlohmann_json)
target_link_libraries(choros_io PRIVATE assimp::assimp choros_tinygltf)
