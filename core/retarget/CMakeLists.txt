# Retargeting: characters (glTF through tinygltf, FBX/DAE through Assimp, BVH skeletons), joint
# mapping from one skeleton to another, and the retargeting of a dance onto a character.
set(retarget_sources
  character.cpp
  character_assimp.cpp
  character_export.cpp
  character_fbx.cpp
  character_gltf.cpp
  character_mesh.cpp
  character_mesh_assimp.cpp
  character_root_motion.cpp
  joint_map.cpp
  pose_kernels.cpp
  retarget.cpp
)
choros_add_core_module(retarget
  SOURCES ${retarget_sources}
  DEPS choros::io choros::synthesis nlohmann_json::nlohmann_json)
target_link_libraries(choros_retarget PRIVATE assimp::assimp choros_tinygltf)
