bvhsim_add_test(test_units SYSTEMC
  SOURCES test_buffer_pair.cpp test_partitioning_unit.cpp test_binning_unit.cpp test_sah_calculator.cpp
          test_tree_writer.cpp test_dram_channel.cpp test_ddr_controller.cpp test_upper_partitioning_unit.cpp
          test_builder_registers.cpp test_scene_placement.cpp
  LIBS bvh_models bvh_harness)
bvhsim_add_test(test_subtree_builder SYSTEMC
  SOURCES test_subtree_builder.cpp
  LIBS bvh_models bvh_harness bvh_scenes)
bvhsim_add_test(test_hw_builder SYSTEMC
  SOURCES test_hw_builder.cpp
  LIBS bvh_models bvh_harness bvh_scenes)
