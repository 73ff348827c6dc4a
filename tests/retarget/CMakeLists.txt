# Retargeting: characters, joint maps, retargeting onto characters and skeletons (real takes from
# ../shared/data where present).
set(retarget_test_sources
  character_mesh_assimp_test.cpp
  character_mesh_test.cpp
  character_root_motion_test.cpp
  character_test.cpp
  pose_kernels_test.cpp
  retarget_pinned_test.cpp
  retarget_real_test.cpp
  retarget_test.cpp
  mesh_compare.cpp
)
choros_add_test(test_retarget SOURCES ${retarget_test_sources}
  DEPS choros::retarget choros_io choros_synthesis choros_sample)
