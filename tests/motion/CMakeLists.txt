choros_add_test(test_motion SOURCES rotation_test.cpp kinematics_test.cpp DEPS choros::motion)
