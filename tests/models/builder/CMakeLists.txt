# The whole builder's units alone (builder/: the component's registers, the work
# dispatcher, the DRAM tree writer), then the whole builder with its DRAM.
bvhsim_add_test(test_builder SYSTEMC
  SOURCES test_builder_component.cpp test_work_dispatcher.cpp test_dram_tree_writer.cpp
  LIBS bvh_models bvh_harness)
bvhsim_add_test(test_hw_builder SYSTEMC
  SOURCES test_hw_builder.cpp
  LIBS bvh_models bvh_harness bvh_scenes)
