choros_add_core_module(motion
  SOURCES skeleton.cpp clip.cpp rotation.cpp kinematics.cpp legs.cpp
  DEPS choros::base Eigen3::Eigen)
