# Scene library tests: GoogleTest only, no SystemC.
add_executable(test_scenes test_scenes.cpp)
# nlohmann_json: the tests write their small malformed glTF files with it.
target_link_libraries(test_scenes PRIVATE bvh_scenes GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json
                                          bvhsim_warnings)

# Real scenes live in ../shared/scenes beside the repository (MANIFEST.tsv);
# tests that need them skip when the folder is absent. tests/CMakeLists.txt
# defines BVHSIM_SHARED_SCENES as ${PROJECT_SOURCE_DIR}/../shared/scenes; when
# this folder is built from another project, the same place is found relative
# to this file.
if(DEFINED BVHSIM_SHARED_SCENES)
  set(_shared_scenes "${BVHSIM_SHARED_SCENES}")
else()
  get_filename_component(_shared_scenes "${CMAKE_CURRENT_SOURCE_DIR}/../../../shared/scenes" ABSOLUTE)
endif()
# Debian's assimp-testmodels: real malformed glTF files (tests skip when absent).
set(BVHSIM_ASSIMP_GLTF2_DIR "/usr/share/assimp/models/glTF2" CACHE PATH "assimp-testmodels glTF2 folder")
target_compile_definitions(test_scenes PRIVATE
  BVHSIM_SHARED_SCENES="${_shared_scenes}"
  BVHSIM_ASSIMP_GLTF2_DIR="${BVHSIM_ASSIMP_GLTF2_DIR}"
  BVHSIM_SCENES_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../scenes/data"
  BVHSIM_FUZZ_REGRESSIONS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz_regressions")

gtest_discover_tests(test_scenes PROPERTIES TIMEOUT 60)

# The animation evaluation (scenes/animation): small glTF files written by the
# tests, and the shared animated scenes.
add_executable(test_animation animation/test_animation.cpp)
target_link_libraries(test_animation PRIVATE bvh_scenes GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json
                                             bvhsim_warnings)
target_compile_definitions(test_animation PRIVATE BVHSIM_SHARED_SCENES="${_shared_scenes}")
gtest_discover_tests(test_animation PROPERTIES TIMEOUT 60)
