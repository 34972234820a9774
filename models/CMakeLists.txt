include(public_headers.cmake)

# models/ is a stack of folders, one library each, built from the bottom up:
#
#   parameters          plain C++, header only: every configuration key's range, kind and source
#   core, cost          plain C++: the algorithm the model is held to, area and energy
#   sim                 SystemC helpers (header only): clocks, FIFOs, activity, quantum
#   memory              DRAM channels and controller, records and layouts in DRAM
#   params              the configuration structs (SubtreeConfig, HwConfig)
#   protocol            the tokens between units (ThreadJob, LoadRun, hand-offs)
#   units               the units both builders use: binning, SAH, node schedule
#   subtree, upper      the subtree builder and the upper builder, wiring and control
#   builder             the component that composes them, the tree writer, registers
#   results             what a finished build reports (HwReport) and how it is read
#   estimate            the estimate level, from the reference tree and the parameters
#   harness             this project's test benches and runners (not installed)
#
# A folder may include only its own headers and those of the folders it links
# (DEPENDS, and theirs). The build enforces it: each folder's headers are seen
# through an include root of its own in the build tree, holding that folder
# alone, so an include of a folder that is not below fails to compile
# ("fatal error: upper/upper_builder.h: No such file or directory"), and CMake
# refuses a cycle among the libraries. tests/scripts' source.include_stack
# checks the same rule on the text (no "../" includes, no <bvhsim/...> from
# inside models/).
set(BVHSIM_STACK_INCLUDE_ROOT ${PROJECT_BINARY_DIR}/model_include)
function(bvhsim_model_folder folder)
  cmake_parse_arguments(F "" "EXPORT_NAME" "SOURCES;DEPENDS;BUILD_DEPENDS" ${ARGN})
  set(root ${BVHSIM_STACK_INCLUDE_ROOT}/${folder})
  file(MAKE_DIRECTORY ${root})
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${folder} ${root}/${folder} SYMBOLIC)
  set(target bvh_${folder})
  if(F_SOURCES)
    add_library(${target} STATIC ${F_SOURCES})
    set(scope PUBLIC)
    target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:bvhsim_warnings>)
    set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  else()
    add_library(${target} INTERFACE)
    set(scope INTERFACE)
  endif()
  target_include_directories(${target} ${scope} $<BUILD_INTERFACE:${root}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} ${scope} ${F_DEPENDS})
  # Not installed (parameters/ is read by .cpp files only): the build tree's consumers see it, the package's do not.
  foreach(dep IN LISTS F_BUILD_DEPENDS)
    target_link_libraries(${target} ${scope} $<BUILD_INTERFACE:${dep}>)
  endforeach()
  if(F_EXPORT_NAME)
    set_target_properties(${target} PROPERTIES EXPORT_NAME ${F_EXPORT_NAME})
    add_library(bvhsim::${F_EXPORT_NAME} ALIAS ${target})
  endif()
endfunction()

# parameters: parameters.def, the one description of every configuration key,
# and its table (header only; included by .cpp files, not installed).
bvhsim_model_folder(parameters)
# core: the plain-C++ algorithm that the hardware model is held to bit for bit.
# It has no SystemC dependency on purpose.
bvhsim_model_folder(core EXPORT_NAME core DEPENDS glm::glm BUILD_DEPENDS bvh_parameters SOURCES
  core/bin_mapping.cpp core/bins.cpp core/sah.cpp core/prim_ref.cpp core/build_params.cpp
  core/reference_builder.cpp core/sweep_builder.cpp core/bvh_validate.cpp core/canonical_tree.cpp
  core/tree_metrics.cpp core/refit.cpp)
# cost: area and energy of an instantiation (paper §4.5-4.6), plain C++ too.
bvhsim_model_folder(cost EXPORT_NAME cost BUILD_DEPENDS bvh_parameters SOURCES
  cost/area_model.cpp cost/dram_energy.cpp cost/energy_model.cpp cost/tech_scaling.cpp)
bvhsim_model_folder(sim EXPORT_NAME sim DEPENDS PkgConfig::SystemC)
bvhsim_model_folder(memory EXPORT_NAME memory DEPENDS bvh_core bvh_sim SOURCES
  memory/dram_timing.cpp memory/channel_timing.cpp memory/fixed_latency_timing.cpp memory/ddr_controller.cpp
  memory/backing_store.cpp memory/dram_channel.cpp memory/time_order.cpp memory/mem_port.cpp
  memory/tree_layout.cpp memory/scene_placement.cpp)
bvhsim_model_folder(params EXPORT_NAME params DEPENDS bvh_memory SOURCES
  params/subtree_config.cpp params/hw_config.cpp)
bvhsim_model_folder(protocol EXPORT_NAME protocol DEPENDS bvh_params)
bvhsim_model_folder(units EXPORT_NAME units DEPENDS bvh_protocol bvh_sim SOURCES
  units/binning_unit.cpp units/sah_calculator.cpp units/node_schedule.cpp)
bvhsim_model_folder(subtree EXPORT_NAME subtree DEPENDS bvh_units SOURCES
  subtree/buffer_pair.cpp subtree/partitioning_unit.cpp subtree/control_timing.cpp subtree/main_control.cpp
  subtree/node_collector.cpp subtree/subtree_builder.cpp)
bvhsim_model_folder(upper EXPORT_NAME upper DEPENDS bvh_units bvh_memory SOURCES
  upper/upper_partitioning_unit.cpp upper/upper_control.cpp upper/upper_builder.cpp)
bvhsim_model_folder(builder EXPORT_NAME builder DEPENDS bvh_subtree bvh_upper SOURCES
  builder/work_dispatcher.cpp builder/dram_tree_writer.cpp builder/builder_component.cpp)
bvhsim_model_folder(results DEPENDS bvh_builder bvh_cost SOURCES
  results/collect_report.cpp results/cost_counts.cpp results/build_cost.cpp)
bvhsim_model_folder(estimate DEPENDS bvh_results SOURCES estimate/hw_estimate.cpp)
bvhsim_model_folder(harness DEPENDS bvh_estimate SOURCES
  harness/hw_builder.cpp harness/hw_run.cpp harness/subtree_run.cpp)
add_library(bvhsim::harness ALIAS bvh_harness)

# bvh_models: the SystemC modules of the hardware (the folders up to builder),
# with the public headers' root for a project that adds bvhsim with
# add_subdirectory() and includes <bvhsim/...>.
add_library(bvh_models INTERFACE)
target_link_libraries(bvh_models INTERFACE bvh_builder bvh_cost)
target_include_directories(bvh_models INTERFACE $<BUILD_INTERFACE:${BVHSIM_PUBLIC_INCLUDE_DIR}>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(bvh_models PROPERTIES EXPORT_NAME models)
add_library(bvhsim::models ALIAS bvh_models)

# The builder as a package for other virtual platforms: find_package(bvhsim)
# gives bvhsim::models (the SystemC units, BuilderComponent among them),
# bvhsim::core and bvhsim::cost; add_subdirectory() gives the same names.
# The warnings target is linked only in the build tree, so the export set
# carries no compile flags of this project's; the headers are the public ones
# (public_headers.cmake).
install(TARGETS bvh_core bvh_cost bvh_sim bvh_memory bvh_params bvh_protocol bvh_units bvh_subtree bvh_upper
                bvh_builder bvh_models EXPORT bvhsimTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
add_dependencies(bvh_models bvhsim_public_headers)
