choros_add_test(test_base SOURCES result_test.cpp file_util_test.cpp utf8_test.cpp limits_test.cpp DEPS choros::base)
