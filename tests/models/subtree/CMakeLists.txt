# The subtree builder's units alone (the main control among them, through its ports),
# then the whole subtree builder.
bvhsim_add_test(test_subtree SYSTEMC
  SOURCES test_buffer_pair.cpp test_partitioning_unit.cpp test_binning_unit.cpp test_sah_calculator.cpp
          test_node_collector.cpp test_main_control.cpp
  LIBS bvh_models bvh_harness)
bvhsim_add_test(test_subtree_builder SYSTEMC
  SOURCES test_subtree_builder.cpp
  LIBS bvh_models bvh_harness bvh_scenes
  DISCOVER_FILTER "-Matrix/SameTreeAsReference.*")
# The matrix (scene x level x P x T x B, 1008 gtest cases) runs as one ctest
# per level, P and T: a process per case would spend more time starting and
# loading scenes than building, and gtest still reports every case. The
# values are those of the test's INSTANTIATE_TEST_SUITE_P.
foreach(level transaction detailed)
  foreach(P 1 2 4 8)
    foreach(T 1 2 8)
      add_test(NAME SameTreeAsReference.${level}_P${P}_T${T}
        COMMAND test_subtree_builder "--gtest_filter=Matrix/SameTreeAsReference.ForEveryInstantiation/*_${level}_P${P}_T${T}_B*")
      set_tests_properties(SameTreeAsReference.${level}_P${P}_T${T} PROPERTIES TIMEOUT 300
        ENVIRONMENT "SC_COPYRIGHT_MESSAGE=DISABLE" FAIL_REGULAR_EXPRESSION "Running 0 tests")
    endforeach()
  endforeach()
endforeach()
