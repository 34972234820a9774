# bvh_output: output files, the tree's JSON and child processes, without SystemC, so a test of
# them needs no sc_main (a library that links libsystemc does: without one the
# link holds only while --as-needed drops the library, not in a sanitizer build).
add_library(bvh_output STATIC
  cli/child_process.cpp
  report/atomic_file.cpp
  report/temp_registry.cpp
  report/tree_json.cpp
)
target_include_directories(bvh_output PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bvh_output PUBLIC bvh_core nlohmann_json::nlohmann_json PRIVATE bvhsim_warnings)

# bvh_platform: the virtual platform (platform top, memory router, host stub,
# traversal stub), its configuration, reports, trace dumps and progress line,
# shared by the command and the tests.
add_library(bvh_platform STATIC
  report/build_report.cpp
  report/hw_summary.cpp
  report/hw_report.cpp
  report/fidelity_levels.cpp
  report/level_codec.cpp
  report/cost_report.cpp
  report/paper_comparison.cpp
  report/progress.cpp
  trace/trace_writer.cpp
  traversal/traversal_stub.cpp
  traversal/software_traversal.cpp
  vp/platform_top.cpp
  vp/memory_router.cpp
  vp/host_stub.cpp
  config/run_config.cpp
)
target_include_directories(bvh_platform PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)  # the progress line's ticker
target_link_libraries(bvh_platform PUBLIC bvh_output bvh_core bvh_models bvh_harness bvh_scenes nlohmann_json::nlohmann_json Threads::Threads
                                 PRIVATE bvhsim_warnings)

add_executable(bvhsim cli/bvhsim_main.cpp cli/frame_log.cpp)
target_link_libraries(bvhsim PRIVATE bvh_platform bvh_models bvh_scenes CLI11::CLI11 bvhsim_warnings)

# `cmake --install` puts the command beside the package.
install(TARGETS bvhsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
