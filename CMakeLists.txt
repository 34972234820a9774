cmake_minimum_required(VERSION 3.16)
project(bvhsim VERSION 0.2 LANGUAGES CXX)

# Debian's libsystemc 2.3.4 exports sc_api_version_2_3_4_cxx201703L only: every
# translation unit that includes systemc must be compiled as C++17.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(PkgConfig REQUIRED)
pkg_check_modules(SystemC REQUIRED IMPORTED_TARGET systemc>=2.3.4)
find_package(glm REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# BVHSIM_SANITIZE=address,undefined: the sanitizer build of scripts/sanitizers.sh
# (build-asan/). Every target of the build, tests included, is instrumented;
# UBSan stops at the first report instead of printing and going on.
set(BVHSIM_SANITIZE "" CACHE STRING "sanitizers to build with (-fsanitize=...), empty for none")
if(BVHSIM_SANITIZE)
  # No use-after-scope poisoning: SystemC's threads leave their frames' scope
  # poison on stacks they switch away from, which ASan then reports falsely
  # (in __asan_handle_no_return on an exception after a simulation).
  add_compile_options(-fsanitize=${BVHSIM_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer
                      -fno-sanitize-address-use-after-scope)
  add_link_options(-fsanitize=${BVHSIM_SANITIZE})
endif()
option(BVHSIM_BENCHMARKS "build the benchmarks of tests/bench" ON)

# No fused multiply-add contraction: the binning units' vector bins
# (AxisMapping::bin_run) equal the scalar bin() only if neither is contracted,
# and trees must not depend on the compiler's choice (GCC contracts under
# gnu++ standards, clang within expressions, once FMA is in the target).
add_compile_options(-ffp-contract=off)

# Warnings for the project's own targets only: linked as $<BUILD_INTERFACE:...>,
# never exported, so a consumer of the package does not inherit them.
add_library(bvhsim_warnings INTERFACE)
target_compile_options(bvhsim_warnings INTERFACE $<BUILD_INTERFACE:-Wall -Wextra -Wpedantic>)

add_subdirectory(models)
add_subdirectory(scenes)
add_subdirectory(platform)

install(EXPORT bvhsimTargets NAMESPACE bvhsim:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/bvhsim)
# find_package(bvhsim 0.2): before 1.0 a minor version may change the API, so
# only the same major.minor is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/bvhsimConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
# The package's paths to the installed configurations, scripts and command,
# relative to the config file's own folder (so the prefix can move).
file(RELATIVE_PATH BVHSIM_CONFIG_TO_PREFIX "/prefix/${CMAKE_INSTALL_LIBDIR}/cmake/bvhsim" "/prefix")
configure_file(cmake/bvhsimConfig.cmake ${PROJECT_BINARY_DIR}/bvhsimConfig.cmake @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/bvhsimConfig.cmake ${PROJECT_BINARY_DIR}/bvhsimConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/bvhsim)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
