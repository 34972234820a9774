# The SystemC helpers of models/sim: the FIFO inputs, the lazy-event FIFO, the clock domain.
bvhsim_add_test(test_sim SYSTEMC
  SOURCES test_sim.cpp
  LIBS bvh_models bvh_harness)
