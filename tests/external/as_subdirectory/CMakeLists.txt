# Another project that adds bvhsim with add_subdirectory() instead of
# find_package(): configured (not built) by the test external.find_package,
# which then checks that bvhsim's tests and flags name bvhsim's own folders,
# not this project's. BVHSIM_SOURCE is bvhsim's source folder.
cmake_minimum_required(VERSION 3.16)
project(as_subdirectory CXX)
add_subdirectory(${BVHSIM_SOURCE} bvhsim)
foreach(target bvhsim::models bvhsim::core bvhsim::cost)
  if(NOT TARGET ${target})
    message(FATAL_ERROR "add_subdirectory(bvhsim) gives no ${target}")
  endif()
endforeach()
