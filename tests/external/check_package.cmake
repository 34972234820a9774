# Installs bvhsim from BUILD into a fresh prefix, runs the installed command,
# checks what the package holds (version file and `bvhsim --version`, the
# configurations and scripts under share/bvhsim/, public headers only, includes
# as <bvhsim/...>, no warning flags exported), builds the example platform
# against the installed package with find_package(bvhsim 0.2), and runs it
# with the installed standard.json;
# then configures a project that adds bvhsim with add_subdirectory()
# (BVHSIM_SOURCE) and checks its tests name bvhsim's folders.
cmake_policy(SET CMP0057 NEW)  # if(... IN_LIST ...)
set(work "${WORK}")
file(REMOVE_RECURSE "${work}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD}" --prefix "${work}/prefix" RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()
# The command is installed beside the package.
execute_process(COMMAND "${work}/prefix/bin/bvhsim" --list-scenes RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "cloth")
  message(FATAL_ERROR "the installed bin/bvhsim does not run (${rc}):\n${out}${err}")
endif()
set(prefix "${work}/prefix")
set(bvhsim_exe "${prefix}/bin/bvhsim")

set(package "${prefix}/lib/cmake/bvhsim")
if(NOT EXISTS "${package}")
  file(GLOB package "${prefix}/lib*/cmake/bvhsim" "${prefix}/lib/*/cmake/bvhsim")
endif()

# The version file: 0.2 is compatible; before 1.0 another minor version is not.
file(READ "${package}/bvhsimConfigVersion.cmake" version_file)
foreach(pair "0.2=TRUE" "0.2.0=TRUE" "0.1=FALSE" "0.3=FALSE" "1.0=FALSE")
  string(REPLACE "=" ";" pair "${pair}")
  list(GET pair 0 PACKAGE_FIND_VERSION)
  list(GET pair 1 expected)
  string(REPLACE "." ";" parts "${PACKAGE_FIND_VERSION}")
  list(GET parts 0 PACKAGE_FIND_VERSION_MAJOR)
  list(GET parts 1 PACKAGE_FIND_VERSION_MINOR)
  set(PACKAGE_VERSION_COMPATIBLE "")
  include("${package}/bvhsimConfigVersion.cmake")
  if((expected AND NOT PACKAGE_VERSION_COMPATIBLE) OR (NOT expected AND PACKAGE_VERSION_COMPATIBLE))
    message(FATAL_ERROR "bvhsim ${PACKAGE_VERSION}: find_package(bvhsim ${PACKAGE_FIND_VERSION}) "
                        "compatible = '${PACKAGE_VERSION_COMPATIBLE}', expected ${expected}")
  endif()
endforeach()

# `bvhsim --version` is the package's version (both from project(bvhsim VERSION ...)).
execute_process(COMMAND "${bvhsim_exe}" --version RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out STREQUAL "bvhsim ${PACKAGE_VERSION}\n")
  message(FATAL_ERROR "bvhsim --version (exit ${rc}) printed '${out}${err}', the package is ${PACKAGE_VERSION}")
endif()

# The configurations: every shipped one (sweep grids too) under share/bvhsim/configs/, as in the sources.
set(configs "${prefix}/share/bvhsim/configs")
file(GLOB_RECURSE shipped RELATIVE "${BVHSIM_SOURCE}/platform/configs" "${BVHSIM_SOURCE}/platform/configs/*.json")
if(NOT "standard.json" IN_LIST shipped OR NOT "sweeps/fig3.json" IN_LIST shipped)
  message(FATAL_ERROR "the sources ship no standard.json or sweeps/fig3.json: ${shipped}")
endif()
foreach(config IN LISTS shipped)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${BVHSIM_SOURCE}/platform/configs/${config}" "${configs}/${config}"
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "share/bvhsim/configs/${config}: not installed, or not the shipped file")
  endif()
endforeach()
# The installed bvhsim reads the installed standard.json as its defaults.
execute_process(COMMAND "${bvhsim_exe}" --config "${configs}/standard.json" --print-config RESULT_VARIABLE rc
                OUTPUT_VARIABLE from_file ERROR_VARIABLE err)
execute_process(COMMAND "${bvhsim_exe}" --print-config OUTPUT_VARIABLE defaults)
if(NOT rc EQUAL 0 OR NOT from_file STREQUAL defaults)
  message(FATAL_ERROR "bvhsim --config share/bvhsim/configs/standard.json (exit ${rc}) is not the standard instantiation:\n"
                      "${from_file}${err}")
endif()

# The user-facing scripts, runnable from the installed tree: sweep.py checks a
# shipped grid's keys with the installed bvhsim (its default there) and lists its points.
foreach(script sweep.py plot_sweep.py plot_bandwidth.py plot_frames.py bvhsim_common.py)
  if(NOT EXISTS "${prefix}/share/bvhsim/scripts/${script}")
    message(FATAL_ERROR "share/bvhsim/scripts/${script}: not installed")
  endif()
endforeach()
execute_process(COMMAND "${prefix}/share/bvhsim/scripts/sweep.py" "${configs}/sweeps/fig3.json" --scenes cloth --dry-run
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(READ "${configs}/sweeps/fig3.json" grid)
string(JSON zipped LENGTH "${grid}" zip upper.subtree_builders)
string(REGEX MATCHALL "[^\n]*cloth[^\n]*\n" points "${out}")
list(LENGTH points listed)
if(NOT rc EQUAL 0 OR NOT listed EQUAL zipped)
  message(FATAL_ERROR "the installed sweep.py --dry-run of the installed fig3.json (exit ${rc}) listed ${listed} "
                      "points of cloth, the grid has ${zipped}:\n${out}${err}")
endif()

# Headers: under include/bvhsim/ only, the harness and runners not among
# them, and every include of one another written <bvhsim/...> and installed.
if(NOT EXISTS "${prefix}/include/bvhsim/builder/builder_component.h")
  message(FATAL_ERROR "no include/bvhsim/builder/builder_component.h in the package")
endif()
file(GLOB stray RELATIVE "${prefix}/include" "${prefix}/include/*")
if(NOT stray STREQUAL "bvhsim")
  message(FATAL_ERROR "include/ holds more than bvhsim/: ${stray}")
endif()
foreach(private harness/hw_builder.h harness/hw_run.h harness/subtree_run.h results/cost_counts.h results/hw_results.h
                results/subtree_results.h sim/simcontext.h)
  if(EXISTS "${prefix}/include/bvhsim/${private}")
    message(FATAL_ERROR "the package installs ${private}, which is not a public header")
  endif()
endforeach()
file(GLOB_RECURSE headers RELATIVE "${prefix}/include" "${prefix}/include/*")
foreach(header IN LISTS headers)
  if(NOT header MATCHES "\\.h$")
    message(FATAL_ERROR "the package installs include/${header}, which is not a header")
  endif()
  file(READ "${prefix}/include/${header}" text)
  string(REGEX MATCHALL "#include [\"<][^\">]+[\">]" includes "${text}")
  foreach(include IN LISTS includes)
    if(include MATCHES "^#include <(bvhsim/[^>]+)>$")
      if(NOT EXISTS "${prefix}/include/${CMAKE_MATCH_1}")
        message(FATAL_ERROR "include/${header}: ${include}: not installed")
      endif()
    elseif(include MATCHES "^#include \"")
      message(FATAL_ERROR "include/${header}: ${include}: a quoted include needs include/bvhsim on the path")
    endif()
  endforeach()
endforeach()

# The exported targets carry no compile options of this project's.
file(GLOB target_files "${package}/bvhsimTargets*.cmake")
foreach(target_file IN LISTS target_files)
  file(READ "${target_file}" text)
  if(text MATCHES "INTERFACE_COMPILE_OPTIONS|-Wall|-Wextra|warnings")
    message(FATAL_ERROR "${target_file} exports compile options or a warnings target")
  endif()
endforeach()

execute_process(COMMAND ${CMAKE_COMMAND} -S "${SOURCE}" -B "${work}/build" -DCMAKE_PREFIX_PATH=${work}/prefix
                        -DCMAKE_BUILD_TYPE=Release RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the example failed:\n${out}${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build "${work}/build" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the example failed:\n${out}${err}")
endif()
execute_process(COMMAND "${work}/build/example_platform" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "tree of [1-9][0-9]* nodes")
  message(FATAL_ERROR "the example platform failed (${rc}):\n${out}${err}")
endif()
# It read the installed standard.json (found through bvhsim_CONFIGS_DIR).
file(READ "${configs}/standard.json" standard)
string(JSON pairs GET "${standard}" upper ram_pairs)
string(JSON builders GET "${standard}" upper subtree_builders)
string(JSON pus GET "${standard}" subtree partitioning_units)
string(JSON threads GET "${standard}" subtree threads)
string(FIND "${out}" "configuration ${configs}/standard.json: R ${pairs}, S ${builders}, P ${pus}, T ${threads}," at)
if(at EQUAL -1)
  message(FATAL_ERROR "the example platform did not use the installed ${configs}/standard.json:\n${out}")
endif()
set(example_out "${out}")
# A plain TLM memory (no side band), built against the package: the reference
# tree with 28-byte records, START refused by name with 24-byte ones.
execute_process(COMMAND "${work}/build/plain_memory_platform" 28 RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "28-byte records: tree of [1-9][0-9]* nodes, the reference builder's")
  message(FATAL_ERROR "plain memory, 28-byte records (exit ${rc}):\n${out}${err}")
endif()
string(APPEND example_out "${out}")
execute_process(COMMAND "${work}/build/plain_memory_platform" 24 RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "24-byte records: refused: bvh/builder: .*START refused.*side band.*upper.prim_record_bytes")
  message(FATAL_ERROR "plain memory, 24-byte records (exit ${rc}): no named refusal:\n${out}${err}")
endif()
string(APPEND example_out "${out}")

# add_subdirectory(bvhsim): configured in a project whose folders are not
# bvhsim's, so a path built from CMAKE_SOURCE_DIR or CMAKE_BINARY_DIR (the
# outer project's) in bvhsim's tests or flags shows up as the outer folder.
set(outer_source "${work}/outer_source")
file(COPY "${BVHSIM_SOURCE}/tests/external/as_subdirectory/CMakeLists.txt" DESTINATION "${outer_source}")
execute_process(COMMAND ${CMAKE_COMMAND} -S "${outer_source}" -B "${work}/outer_build" -DBVHSIM_SOURCE=${BVHSIM_SOURCE}
                        -DBVHSIM_BENCHMARKS=OFF -DCMAKE_BUILD_TYPE=Release RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring a project with add_subdirectory(bvhsim) failed:\n${out}${err}")
endif()
file(GLOB_RECURSE generated "${work}/outer_build/bvhsim/*CTestTestfile.cmake" "${work}/outer_build/bvhsim/*flags.make")
foreach(file IN LISTS generated)
  file(READ "${file}" text)
  string(FIND "${text}" "${outer_source}" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "${file} names the outer project's folder ${outer_source}: a CMAKE_SOURCE_DIR for PROJECT_SOURCE_DIR?")
  endif()
endforeach()
string(FIND "${generated}" "tests/CTestTestfile.cmake" at)
if(at EQUAL -1)
  message(FATAL_ERROR "add_subdirectory(bvhsim) configured no tests in ${work}/outer_build/bvhsim")
endif()

file(REMOVE_RECURSE "${work}")
message(STATUS "${example_out}")
