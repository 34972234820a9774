# find_package(bvhsim): the builder's SystemC model for another virtual platform.
# Targets: bvhsim::models (links SystemC, bvhsim::core and bvhsim::cost),
# bvhsim::core, bvhsim::cost; headers included as <bvhsim/builder/builder_component.h>.
include(CMakeFindDependencyMacro)
find_dependency(PkgConfig)
pkg_check_modules(SystemC REQUIRED IMPORTED_TARGET systemc>=2.3.4)
find_dependency(glm)
include(${CMAKE_CURRENT_LIST_DIR}/bvhsimTargets.cmake)
