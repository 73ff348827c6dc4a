# Retargeting: characters (glTF through tinygltf, FBX/DAE through Assimp, BVH skeletons), joint
# mapping from one skeleton to another, and the retargeting of a dance onto a character.
file(GLOB retarget_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
choros_add_core_module(retarget
  SOURCES ${retarget_sources}
  DEPS choros::io choros::synthesis nlohmann_json::nlohmann_json)
target_link_libraries(choros_retarget PRIVATE assimp::assimp choros_tinygltf)
