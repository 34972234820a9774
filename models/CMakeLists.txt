# bvh_core: the plain-C++ algorithm that the hardware model is held to bit for bit.
# It has no SystemC dependency on purpose.
add_library(bvh_core STATIC
  core/bin_mapping.cpp
  core/bins.cpp
  core/sah.cpp
  core/prim_ref.cpp
  core/build_params.cpp
  core/reference_builder.cpp
  core/sweep_builder.cpp
  core/bvh_validate.cpp
  core/canonical_tree.cpp
  core/tree_metrics.cpp
)
target_include_directories(bvh_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bvh_core PUBLIC glm::glm PRIVATE bvhsim_warnings)

# bvh_models: the SystemC modules of the hardware, held to bvh_core.
add_library(bvh_models STATIC
  subtree/subtree_config.cpp
  subtree/buffer_pair.cpp
  subtree/partitioning_unit.cpp
  subtree/binning_unit.cpp
  subtree/sah_calculator.cpp
  subtree/main_control.cpp
  subtree/tree_writer.cpp
  subtree/subtree_builder.cpp
  subtree/subtree_run.cpp
  memory/dram_timing.cpp
  memory/dram_channel.cpp
  memory/mem_port.cpp
  memory/tree_layout.cpp
  upper/hw_config.cpp
  upper/upper_partitioning_unit.cpp
  upper/upper_control.cpp
  upper/work_dispatcher.cpp
  upper/dram_tree_writer.cpp
  upper/builder_component.cpp
  upper/hw_builder.cpp
  upper/hw_run.cpp
)
target_include_directories(bvh_models PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bvh_models PUBLIC bvh_core PkgConfig::SystemC PRIVATE bvhsim_warnings)
