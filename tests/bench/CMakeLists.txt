# Benchmarks: built with the project, run by scripts/bench.sh, never by ctest.
add_executable(bench_builders bench_builders.cpp)
target_link_libraries(bench_builders PRIVATE bvh_core bvh_scenes bvhsim_warnings)
target_compile_definitions(bench_builders PRIVATE BVHSIM_SHARED_SCENES="${BVHSIM_SHARED_SCENES}")
add_executable(bench_subtree bench_subtree.cpp)
target_link_libraries(bench_subtree PRIVATE bvh_models bvh_harness bvh_scenes bvhsim_warnings)
target_compile_definitions(bench_subtree PRIVATE BVHSIM_SHARED_SCENES="${BVHSIM_SHARED_SCENES}")

# Embree's builder as the software baseline, when Embree is installed.
find_package(embree 3 CONFIG QUIET)
if(embree_FOUND)
  add_executable(bench_embree bench_embree.cpp)
  target_link_libraries(bench_embree PRIVATE bvh_core bvh_scenes embree bvhsim_warnings)
endif()
