# The same answer however the model is run (issue 20).
#
# Golden statistics: the detailed level's whole statistics of every
# built-in scene and of three shared scenes, one file each in golden/, checked by
# scripts/check_unchanged.py golden. The detailed level is the reference and
# depends on the modelled hardware alone, so any change of one of these files
# is a change of the model: the commit that makes it updates the file
# (`check_unchanged.py golden BVHSIM SCENE FILE --update`) and says why.
set(BVHSIM_PYTHON /usr/bin/python3)
set(_golden_check ${PROJECT_SOURCE_DIR}/scripts/check_unchanged.py)
file(GLOB _golden_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/golden/*.json)
foreach(file ${_golden_files})
  get_filename_component(name ${file} NAME_WE)
  file(READ ${file} _golden_text)
  string(JSON scene GET "${_golden_text}" scene)
  # A shared scene is a file name in ../shared/scenes; skipped where that is absent.
  if(scene MATCHES "\\.glb$")
    if(NOT EXISTS ${BVHSIM_SHARED_SCENES}/${scene})
      continue()
    endif()
  endif()
  add_test(NAME GoldenStatistics.${name}
    COMMAND ${BVHSIM_PYTHON} ${_golden_check} golden $<TARGET_FILE:bvhsim> ${scene} ${file}
            --scenes-dir ${BVHSIM_SHARED_SCENES})
  set_tests_properties(GoldenStatistics.${name} PROPERTIES TIMEOUT 600
    ENVIRONMENT "SC_COPYRIGHT_MESSAGE=DISABLE")
endforeach()

# The check can fail: one more cycle of the binning units' latency
# (subtree.binning_latency_cycles 8 -> 9) must move the default scene's statistics.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/binning_plus_one.json "{\"subtree\": {\"binning_latency_cycles\": 9}}\n")
add_test(NAME GoldenStatistics.one_cycle_more_is_seen
  COMMAND ${BVHSIM_PYTHON} ${_golden_check} golden $<TARGET_FILE:bvhsim> default
          ${CMAKE_CURRENT_SOURCE_DIR}/golden/default.json --config ${CMAKE_CURRENT_BINARY_DIR}/binning_plus_one.json
          --expect-difference)
set_tests_properties(GoldenStatistics.one_cycle_more_is_seen PROPERTIES TIMEOUT 120
  ENVIRONMENT "SC_COPYRIGHT_MESSAGE=DISABLE")

# A statistic the golden file lacks is named with its unit from bvhsim's
# registry ("hardware_statistics") as a new one: few-prims' file without dram.tree_writes.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/golden/few-prims.json _few_prims_golden)
string(REGEX REPLACE "\n  \"dram\\.tree_writes\": [0-9]+," "" _few_prims_golden "${_few_prims_golden}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/few_prims_without_tree_writes.json "${_few_prims_golden}")
add_test(NAME GoldenStatistics.a_new_statistic_is_named_new
  COMMAND ${BVHSIM_PYTHON} ${_golden_check} golden $<TARGET_FILE:bvhsim> few-prims
          ${CMAKE_CURRENT_BINARY_DIR}/few_prims_without_tree_writes.json)
set_tests_properties(GoldenStatistics.a_new_statistic_is_named_new PROPERTIES TIMEOUT 120
  ENVIRONMENT "SC_COPYRIGHT_MESSAGE=DISABLE"
  PASS_REGULAR_EXPRESSION "few-prims: dram.tree_writes: None -> [1-9][0-9]* writes [(]DRAM writes the tree writer posted.*a new statistic, not yet in few_prims_without_tree_writes.json\ncheck_unchanged: 1 of [0-9]+ golden statistics of few-prims differ")

# Nothing that is not hardware moves a result: the progress display, a
# terminal, the output options (both levels), the builder's and the traversal
# stub's quanta (the detailed level). One ctest per case.
foreach(case progress_and_outputs_change_neither_level progress_changes_nothing_on_a_big_scene
             no_quantum_moves_the_detailed_level no_quantum_moves_the_next_frames_detailed_build)
  add_test(NAME determinism.same_answer.${case}
    COMMAND ${BVHSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_same_answer.py -v SameAnswer.test_${case})
  set_tests_properties(determinism.same_answer.${case} PROPERTIES TIMEOUT 600
    ENVIRONMENT "BVHSIM=$<TARGET_FILE:bvhsim>;BVHSIM_SHARED_SCENES=${BVHSIM_SHARED_SCENES};SC_COPYRIGHT_MESSAGE=DISABLE")
endforeach()

# scripts/quantum_table.py (the README's fidelity tables) against direct runs.
add_test(NAME determinism.quantum_table_is_that_of_direct_runs
  COMMAND ${BVHSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_quantum_table.py -v)
set_tests_properties(determinism.quantum_table_is_that_of_direct_runs PROPERTIES TIMEOUT 300
  ENVIRONMENT "BVHSIM=$<TARGET_FILE:bvhsim>;SC_COPYRIGHT_MESSAGE=DISABLE")
