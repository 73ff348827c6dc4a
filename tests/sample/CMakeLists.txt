choros_add_test(test_sample SOURCES sample_dance_test.cpp sample_motion_test.cpp DEPS choros::sample)
