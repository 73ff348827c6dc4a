choros_add_test(test_project SOURCES project_test.cpp DEPS choros::project)
