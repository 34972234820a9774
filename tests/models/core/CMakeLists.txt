bvhsim_add_test(test_core
  SOURCES test_bin_mapping.cpp test_bins.cpp test_sah.cpp test_reference_builder.cpp test_sweep_builder.cpp
          test_validate.cpp test_robustness.cpp test_refit.cpp
  LIBS bvh_core)
