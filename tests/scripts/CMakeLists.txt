# scripts/sweep.py and scripts/plot_sweep.py, with Debian's python3 and python3-distributed
# (scripts/setup_deps.sh installs both). One ctest test per test case.
set(BVHSIM_PYTHON /usr/bin/python3)
foreach(case grid_matches_direct_runs interrupted_sweeps_complete_without_running_a_point_twice
             failed_point_gets_a_row_and_is_not_rerun bad_grids_are_refused_by_name pareto_front
             area_and_energy_become_columns_and_plots incomplete_records_are_dropped_by_name
             grid_paths_are_relative_to_the_grid_file a_killed_worker_takes_its_bvhsim_and_leaves_no_folder
             refine_reruns_the_front_at_the_transaction_level statistics_become_columns)
  add_test(NAME scripts.sweep.${case}
    COMMAND ${BVHSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep.py -v Sweep.test_${case})
  set_tests_properties(scripts.sweep.${case} PROPERTIES TIMEOUT 300
    ENVIRONMENT "BVHSIM=$<TARGET_FILE:bvhsim>;SC_COPYRIGHT_MESSAGE=DISABLE")
endforeach()

# The other scripts against the real bvhsim (issue 21, items 6, 7, 21, 22).
foreach(case calibrate_lists_every_parameter_with_its_kind calibrate_table_is_the_programs
             calibrate_sensitivity_values_are_valid_configurations
             bench_dram_finds_scenes_by_name scene_names_are_found_one_way cost_tables_shows_progress_on_stderr
             calibrate_shows_progress_on_stderr paper_figures_are_read_from_the_shared_file
             bandwidth_plot_leaves_out_an_initiator_and_crops_to_the_builds bandwidth_plot_power_panel
             validate_dram_against_the_jedec_timings dram_replay_refuses_bad_traces)
  add_test(NAME scripts.${case}
    COMMAND ${BVHSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_scripts.py -v Scripts.test_${case})
  set_tests_properties(scripts.${case} PROPERTIES TIMEOUT 300
    ENVIRONMENT "BVHSIM_BUILD=${CMAKE_BINARY_DIR};SC_COPYRIGHT_MESSAGE=DISABLE")
endforeach()

# scripts/bench_speed.py --quick (issue 10, item 5): needs bench_embree (BVHSIM_BENCHMARKS).
if(BVHSIM_BENCHMARKS)
  foreach(case speed_table_holds_together scale_table_has_exact_counts_and_passed_checks progress_line_counts_every_run)
    add_test(NAME scripts.bench_speed.${case}
      COMMAND ${BVHSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_bench_speed.py -v BenchSpeed.test_${case})
    set_tests_properties(scripts.bench_speed.${case} PROPERTIES TIMEOUT 300
      ENVIRONMENT "BVHSIM_BUILD=${CMAKE_BINARY_DIR};SC_COPYRIGHT_MESSAGE=DISABLE")
  endforeach()
endif()

# The register table (issue 22, item 3): scripts/register_table.py against models/builder/register_table.def.
foreach(case the_generated_file_is_the_tables a_changed_table_fails_the_check a_malformed_entry_is_refused_by_line)
  add_test(NAME docs.register_table.${case}
    COMMAND ${BVHSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_register_table.py -v RegisterTable.test_${case})
  set_tests_properties(docs.register_table.${case} PROPERTIES TIMEOUT 60)
endforeach()

# The configuration table (issue 23 item 2): scripts/parameter_table.py against bvhsim --print-parameters.
foreach(case the_generated_file_is_the_programs a_changed_program_fails_the_check)
  add_test(NAME docs.parameter_table.${case}
    COMMAND ${BVHSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_parameter_table.py -v ParameterTable.test_${case})
  set_tests_properties(docs.parameter_table.${case} PROPERTIES TIMEOUT 60
    ENVIRONMENT "BVHSIM_BUILD=${CMAKE_BINARY_DIR};SC_COPYRIGHT_MESSAGE=DISABLE")
endforeach()

# The README's generated sections equal the scripts' last output files (issue 21, item 8):
# scripts/readme_sections.py --check on the real README, and its failure on a changed copy.
foreach(case readme_equals_the_generated_files a_changed_copy_fails_and_write_restores_it
             a_changed_file_fails_the_check bad_markers_are_refused_by_line)
  add_test(NAME docs.readme_sections.${case}
    COMMAND ${BVHSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_readme_sections.py -v ReadmeSections.test_${case})
  set_tests_properties(docs.readme_sections.${case} PROPERTIES TIMEOUT 60)
endforeach()

# Source size (issue 23): no tracked C++ file over 600 lines (source.file_length),
# no function over 80 as clang-tidy's readability-function-size counts it
# (source.function_length, on this build's compile_commands.json), in the
# folders listed here: every source folder, for both. A function that is one
# table (run_config.cpp's field table) is named in the script's TABLES with
# its reason, and checked there (a cap, and no stale entry). The function
# check is left out under the sanitizers (scripts/sanitizers.sh: it reads the
# same sources again).
set(BVHSIM_SIZE_CHECKED_FOLDERS models platform scenes)
set(BVHSIM_LENGTH_CHECKED_FOLDERS models platform scenes)
add_test(NAME source.file_length
  COMMAND ${BVHSIM_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/check_source_size.py --root ${PROJECT_SOURCE_DIR}
          ${BVHSIM_LENGTH_CHECKED_FOLDERS})
add_test(NAME source.function_length
  COMMAND ${BVHSIM_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/check_source_size.py --root ${PROJECT_SOURCE_DIR}
          --functions --build ${CMAKE_BINARY_DIR} -j 2 ${BVHSIM_SIZE_CHECKED_FOLDERS})
set_tests_properties(source.file_length PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60)
set_tests_properties(source.function_length PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 PROCESSORS 2)
foreach(case files_over_the_limit_are_listed_in_the_folders_asked_for bad_input_is_refused_by_name
             functions_over_the_limit_are_listed_with_their_headers tables_on_the_list_are_allowed_and_checked)
  add_test(NAME scripts.check_source_size.${case}
    COMMAND ${BVHSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_check_source_size.py -v SourceSize.test_${case})
  set_tests_properties(scripts.check_source_size.${case} PROPERTIES TIMEOUT 120)
endforeach()

# models/ as a stack the build enforces (issue 23, item 1): scripts/check_include_stack.py
# asks the compiler, with each folder's own flags from compile_commands.json, which
# folders' headers it can include; they must form no cycle. Its own cases use a
# made-up tree of two folders (a cycle, a "../" include, a clean stack).
add_test(NAME source.include_stack
  COMMAND ${BVHSIM_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/check_include_stack.py --source ${PROJECT_SOURCE_DIR}
          --build ${CMAKE_BINARY_DIR})
set_tests_properties(source.include_stack PROPERTIES TIMEOUT 300 PROCESSORS 2)
foreach(case a_clean_stack_passes folders_that_see_each_other_are_a_cycle parent_includes_are_refused)
  add_test(NAME scripts.check_include_stack.${case}
    COMMAND ${BVHSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_check_include_stack.py -v IncludeStack.test_${case})
  set_tests_properties(scripts.check_include_stack.${case} PROPERTIES TIMEOUT 120)
endforeach()
