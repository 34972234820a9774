# find_package(bvhsim): the builder's SystemC model for another virtual platform.
# Targets: bvhsim::models (links SystemC, bvhsim::core and bvhsim::cost),
# bvhsim::core, bvhsim::cost; headers included as <bvhsim/builder/builder_component.h>.
# bvhsim_CONFIGS_DIR: the shipped configurations (standard.json, scaled_down.json,
# sweeps/); bvhsim_SCRIPTS_DIR: the user-facing scripts; bvhsim_EXECUTABLE: the
# command. (This file is configured at build time: the paths are relative to it.)
include(CMakeFindDependencyMacro)
find_dependency(PkgConfig)
pkg_check_modules(SystemC REQUIRED IMPORTED_TARGET systemc>=2.3.4)
find_dependency(glm)
include(${CMAKE_CURRENT_LIST_DIR}/bvhsimTargets.cmake)
get_filename_component(_bvhsim_prefix "${CMAKE_CURRENT_LIST_DIR}/@BVHSIM_CONFIG_TO_PREFIX@" ABSOLUTE)
set(bvhsim_CONFIGS_DIR "${_bvhsim_prefix}/@CMAKE_INSTALL_DATADIR@/bvhsim/configs")
set(bvhsim_SCRIPTS_DIR "${_bvhsim_prefix}/@CMAKE_INSTALL_DATADIR@/bvhsim/scripts")
set(bvhsim_EXECUTABLE "${_bvhsim_prefix}/@CMAKE_INSTALL_BINDIR@/bvhsim")
unset(_bvhsim_prefix)
