# The model's tests, one folder per source folder of models/ (harness.h is the
# SystemC benches and fixture they share). models/core is tested in tests/core.
add_subdirectory(subtree)
add_subdirectory(memory)
add_subdirectory(upper)
add_subdirectory(cost)
add_subdirectory(sim)
