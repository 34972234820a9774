# The upper builder's units alone (upper/): its partitioning unit on a RAM pair,
# its control through its ports.
bvhsim_add_test(test_upper SYSTEMC
  SOURCES test_upper_partitioning_unit.cpp test_upper_control.cpp
  LIBS bvh_models bvh_harness)
