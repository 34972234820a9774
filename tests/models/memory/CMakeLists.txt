# DRAM channels, the DDR controller, the scene's placement in DRAM and the tree's layout read back.
bvhsim_add_test(test_memory SYSTEMC
  SOURCES test_backing_store.cpp test_dram_channel.cpp test_ddr_controller.cpp test_scene_placement.cpp test_time_order.cpp
          test_tree_layout.cpp
  LIBS bvh_models bvh_harness)
