# Area and energy: plain C++, no SystemC.
bvhsim_add_test(test_cost
  SOURCES test_cost.cpp
  LIBS bvh_cost)
