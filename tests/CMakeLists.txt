find_package(GTest REQUIRED)
include(GoogleTest)

# The shared scenes (../shared/scenes beside the clone) for tests that use real
# geometry; such tests skip when the folder is absent.
set(BVHSIM_SHARED_SCENES "${CMAKE_SOURCE_DIR}/../shared/scenes" CACHE PATH "folder of the shared .glb scenes")

# bvhsim_add_test(name SOURCES ... LIBS ...): one binary, each TEST its own ctest.
function(bvhsim_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main bvhsim_warnings)
  target_compile_definitions(${name} PRIVATE BVHSIM_SHARED_SCENES="${BVHSIM_SHARED_SCENES}")
  gtest_discover_tests(${name} PROPERTIES TIMEOUT 120 ENVIRONMENT "SC_COPYRIGHT_MESSAGE=DISABLE")
endfunction()

add_subdirectory(core)
add_subdirectory(scenes)
add_subdirectory(platform)
