# bvh_process (process/): files written whole, the temporary files a signal
# removes, the child process of the second level; bvh_output: the tree's JSON.
# Both without SystemC, so a test of them needs no sc_main (a library that links
# libsystemc does: without one the link holds only while --as-needed drops the
# library, not in a sanitizer build). process/level_codec speaks the models'
# HwRun, so it is bvh_platform's.
add_library(bvh_process STATIC
  process/child_process.cpp
  process/atomic_file.cpp
  process/temp_registry.cpp
)
target_include_directories(bvh_process PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bvh_process PRIVATE bvh_scenes bvhsim_warnings)
add_library(bvh_output STATIC
  report/tree_json.cpp
)
target_include_directories(bvh_output PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bvh_output PUBLIC bvh_process bvh_core nlohmann_json::nlohmann_json PRIVATE bvh_scenes bvhsim_warnings)

# bvh_progress (progress/): the progress line and its ticker thread, plain C++.
find_package(Threads REQUIRED)
add_library(bvh_progress STATIC progress/progress.cpp)
target_include_directories(bvh_progress PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bvh_progress PUBLIC Threads::Threads PRIVATE bvhsim_warnings)

# The paper's figures and the stand-in scene map, copied into the build at
# configure time (issue 21, item 7): ../shared/paper/paper_figures.json is the
# one transcription of the paper (the scripts read the same file), and
# report/paper_standins.json the one map of its scenes to ours. Editing either
# reconfigures; a missing one stops here by name.
get_filename_component(_bvhsim_shared_default "${CMAKE_CURRENT_SOURCE_DIR}/../../shared/paper/paper_figures.json" ABSOLUTE)
set(BVHSIM_PAPER_FIGURES "${_bvhsim_shared_default}" CACHE FILEPATH
    "the paper's figures (paper_figures.json of ../shared/paper beside the clone)")
set(BVHSIM_PAPER_STANDINS "${CMAKE_CURRENT_SOURCE_DIR}/report/paper_standins.json")
foreach(_f BVHSIM_PAPER_FIGURES BVHSIM_PAPER_STANDINS)
  if(NOT EXISTS "${${_f}}")
    message(FATAL_ERROR "${${_f}}: not found: bvhsim needs the paper's figures (../shared/paper/paper_figures.json "
                        "beside the clone, or -D${_f}=PATH)")
  endif()
  file(READ "${${_f}}" ${_f}_TEXT)
  string(FIND "${${_f}_TEXT}" ")bvhsim_json" _delimiter)
  if(NOT _delimiter EQUAL -1)
    message(FATAL_ERROR "${${_f}}: holds the raw-string delimiter )bvhsim_json")
  endif()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${${_f}}")
endforeach()
configure_file(report/paper_data.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/generated/paper_data.cpp" @ONLY)

include(firmware/firmware.cmake)  # sets BVHSIM_CPU, and the embedded firmware when on

# bvh_platform: the virtual platform (platform top, memory router, host stub,
# traversal stub), its configuration, reports, trace dumps and the level codec,
# shared by the command and the tests.
add_library(bvh_platform STATIC
  report/build_report.cpp
  report/hw_summary.cpp
  report/hw_report.cpp
  report/hw_stats.cpp
  report/fidelity_levels.cpp
  process/level_codec.cpp
  report/cost_report.cpp
  report/paper_comparison.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/paper_data.cpp
  report/cpu_report.cpp
  trace/trace_writer.cpp
  trace/vcd_writer.cpp
  traversal/traversal_stub.cpp
  traversal/software_traversal.cpp
  vp/platform_top.cpp
  vp/memory_router.cpp
  vp/dram_channels.cpp
  vp/host_stub.cpp
  vp/cpu_platform.cpp
  config/run_config.cpp
)
target_include_directories(bvh_platform PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The CPU platform (issue 22): the core, the firmware it runs, Unicorn.
target_include_directories(bvh_platform PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/firmware)
if(BVHSIM_CPU)
  # bvhsim::cpu: the core alone, for another platform too (exported, its header
  # installed as <bvhsim/cpu/riscv_core.h>). Unicorn is linked from the build
  # here and, installed, through bvhsim::unicorn, which the package's config
  # makes with find_library (cmake/bvhsimConfig.cmake).
  add_library(bvh_cpu STATIC cpu/riscv_core.cpp)
  target_include_directories(bvh_cpu PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                             PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/firmware ${BVHSIM_UNICORN_INCLUDE})
  target_link_libraries(bvh_cpu PUBLIC bvh_models PRIVATE $<BUILD_INTERFACE:${BVHSIM_UNICORN_LIBRARY}>
                        $<BUILD_INTERFACE:bvhsim_warnings> INTERFACE $<INSTALL_INTERFACE:bvhsim::unicorn>)
  set_target_properties(bvh_cpu PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME cpu)
  add_library(bvhsim::cpu ALIAS bvh_cpu)
  set(_core_h ${PROJECT_BINARY_DIR}/include/bvhsim/cpu/riscv_core.h)
  add_custom_command(OUTPUT ${_core_h}
    COMMAND ${CMAKE_COMMAND} -DMODELS=${PROJECT_SOURCE_DIR}/models -DHEADER=platform/cpu/riscv_core.h
            -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/cpu/riscv_core.h -DPUBLIC_LIST=${PROJECT_BINARY_DIR}/models/public_headers.txt
            -DOUTPUT=${_core_h} -P ${PROJECT_SOURCE_DIR}/cmake/public_header.cmake
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cpu/riscv_core.h ${PROJECT_BINARY_DIR}/models/public_headers.txt
            ${PROJECT_SOURCE_DIR}/cmake/public_header.cmake
    VERBATIM)
  add_custom_target(bvhsim_cpu_header ALL DEPENDS ${_core_h})
  add_dependencies(bvh_cpu bvhsim_cpu_header)
  install(FILES ${_core_h} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/bvhsim/cpu)
  install(TARGETS bvh_cpu EXPORT bvhsimTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})

  target_sources(bvh_platform PRIVATE ${BVHSIM_FIRMWARE_CPP})
  target_compile_definitions(bvh_platform PRIVATE BVHSIM_CPU=1)
  target_link_libraries(bvh_platform PRIVATE bvh_cpu)
endif()
target_link_libraries(bvh_platform PUBLIC bvh_output bvh_progress bvh_core bvh_models bvh_harness bvh_scenes nlohmann_json::nlohmann_json
                                 PRIVATE bvhsim_warnings)

# `bvhsim --version`: the project's version (the one the package's version file
# has), written into a header at configure time.
configure_file(cli/version.h.in "${CMAKE_CURRENT_BINARY_DIR}/generated/cli/version.h" @ONLY)
add_executable(bvhsim cli/bvhsim_main.cpp cli/options.cpp cli/run_pipeline.cpp cli/run_outputs.cpp cli/failure.cpp
                      cli/frame_log.cpp)
target_include_directories(bvhsim PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")
target_link_libraries(bvhsim PRIVATE bvh_platform bvh_models bvh_scenes CLI11::CLI11 bvhsim_warnings)

# `cmake --install` puts the command beside the package, the shipped
# configurations (sweep grids among them) under share/bvhsim/configs/ and the
# user-facing scripts under share/bvhsim/scripts/ (bvhsim_common.py beside the
# ones that import it; sweep.py runs the bvhsim of PREFIX/bin from there).
install(TARGETS bvhsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/bvhsim/configs FILES_MATCHING PATTERN "*.json")
install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/sweep.py ${PROJECT_SOURCE_DIR}/scripts/plot_sweep.py
                 ${PROJECT_SOURCE_DIR}/scripts/plot_bandwidth.py ${PROJECT_SOURCE_DIR}/scripts/plot_frames.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bvhsim/scripts)
install(FILES ${PROJECT_SOURCE_DIR}/scripts/bvhsim_common.py DESTINATION ${CMAKE_INSTALL_DATADIR}/bvhsim/scripts)

# dram_replay: a channel trace (.stl) through the model's DRAM timing, for
# scripts/validate_dram.py (not installed: a validation tool).
add_executable(dram_replay tools/dram_replay_main.cpp)
target_link_libraries(dram_replay PRIVATE bvh_platform bvh_models bvhsim_warnings)
