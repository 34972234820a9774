# The upper builder's units and the component's registers alone, then the whole builder.
bvhsim_add_test(test_upper SYSTEMC
  SOURCES test_upper_partitioning_unit.cpp test_builder_registers.cpp test_work_dispatcher.cpp
          test_dram_tree_writer.cpp
  LIBS bvh_models bvh_harness)
bvhsim_add_test(test_hw_builder SYSTEMC
  SOURCES test_hw_builder.cpp
  LIBS bvh_models bvh_harness bvh_scenes)
