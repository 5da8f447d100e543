slosh_add_test(test_common SOURCES test_tank.cpp test_common_io.cpp LABEL unit)
