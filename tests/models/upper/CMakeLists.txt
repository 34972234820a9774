# The upper builder's units alone (upper/): its partitioning unit on a RAM pair.
bvhsim_add_test(test_upper SYSTEMC
  SOURCES test_upper_partitioning_unit.cpp
  LIBS bvh_models bvh_harness)
