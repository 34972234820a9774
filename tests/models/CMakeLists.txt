bvhsim_add_test(test_models SYSTEMC
  SOURCES test_subtree_builder.cpp
  LIBS bvh_models)
