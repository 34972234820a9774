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
