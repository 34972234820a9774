# The package's public headers: what another virtual platform needs to embed
# the builder (BuilderComponent, with every unit it is built of and their
# configurations and statistics), the DRAM models it may use as its memory,
# the primitive record and tree layout it writes and reads, and the plain-C++
# core and cost model it checks and prices the result with. Not public: the
# ways this project runs the model, which a consumer replaces with its own
# platform: everything in harness/ (the test harness hw_builder.h, the runners
# hw_run.h and subtree_run.h, the runner's cost counts cost_counts.h, built
# from a run) and the fresh simulation context the runners and tests use
# (sim/simcontext.h).
# Installed as include/bvhsim/<path> and included as <bvhsim/<path>>
# (cmake/public_header.cmake rewrites their includes of one another).
set(BVHSIM_PUBLIC_HEADERS
  core/aabb.h core/bin_mapping.h core/bins.h core/build_params.h core/bvh.h core/bvh_validate.h
  core/canonical_tree.h core/prim_ref.h core/reference_builder.h core/sah.h core/sweep_builder.h
  core/tree_metrics.h
  cost/area_model.h cost/dram_energy.h cost/energy_model.h
  sim/activity.h sim/clock_domain.h sim/fifo_inputs.h sim/quantum_keeper.h sim/run_progress.h
  memory/backing_store.h memory/channel_timing.h memory/ddr_controller.h memory/dram_channel.h memory/dram_timing.h
  memory/fixed_latency_timing.h memory/mem_port.h memory/prim_record.h memory/scene_placement.h
  memory/sideband.h memory/time_order.h memory/transaction_record.h memory/tree_layout.h
  units/binning_unit.h subtree/buffer_pair.h subtree/control_timing.h subtree/main_control.h
  subtree/node_collector.h units/node_schedule.h subtree/partitioning_unit.h units/sah_calculator.h
  subtree/subtree_builder.h params/subtree_config.h protocol/tokens.h
  protocol/handoff.h protocol/load_run.h upper/upper_builder.h upper/upper_control.h upper/upper_partitioning_unit.h
  builder/builder_component.h builder/dram_tree_writer.h params/hw_config.h builder/work_dispatcher.h
)

# The headers as consumers see them, generated into the build tree, so that a
# project that adds bvhsim with add_subdirectory() includes <bvhsim/...> too.
set(BVHSIM_PUBLIC_INCLUDE_DIR ${PROJECT_BINARY_DIR}/include)
set(_public_list ${CMAKE_CURRENT_BINARY_DIR}/public_headers.txt)
string(REPLACE ";" "\n" _public_lines "${BVHSIM_PUBLIC_HEADERS}")
file(GENERATE OUTPUT ${_public_list} CONTENT "${_public_lines}\n")
set(_generated "")
foreach(header IN LISTS BVHSIM_PUBLIC_HEADERS)
  set(out ${BVHSIM_PUBLIC_INCLUDE_DIR}/bvhsim/${header})
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DMODELS=${CMAKE_CURRENT_SOURCE_DIR} -DHEADER=${header} -DPUBLIC_LIST=${_public_list}
            -DOUTPUT=${out} -P ${PROJECT_SOURCE_DIR}/cmake/public_header.cmake
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${header} ${_public_list} ${PROJECT_SOURCE_DIR}/cmake/public_header.cmake
    VERBATIM)
  list(APPEND _generated ${out})
  get_filename_component(dir ${header} DIRECTORY)
  install(FILES ${out} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/bvhsim/${dir})
endforeach()
add_custom_target(bvhsim_public_headers ALL DEPENDS ${_generated})
