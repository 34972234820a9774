# DRAM channels, the DDR controller and the scene's placement in DRAM.
bvhsim_add_test(test_memory SYSTEMC
  SOURCES test_backing_store.cpp test_dram_channel.cpp test_ddr_controller.cpp test_scene_placement.cpp
  LIBS bvh_models bvh_harness)
