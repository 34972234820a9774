// What the traversal stub is asked to do and what it reports: plain structs,
// without SystemC, for the configuration and the reports.
#pragma once

#include <cstdint>
#include <string>

namespace bvh::vp {

struct TraversalConfig {
    unsigned width = 32, height = 32;  // primary rays of a camera framing the scene
    unsigned random_rays = 1024;       // rays between random points of the scene box
    unsigned check_every = 16;         // brute-force check of every N-th ray (1: all)
    uint64_t seed = 1;
    // Cycles it may run ahead of simulation time (temporal decoupling) while
    // no build runs; during a build it syncs after every read
    // (TraversalStub::set_build_running). Assumption: 1, at both fidelity
    // levels. At the detailed level the channels serve in simulated-time order
    // (memory/time_order.h) and the quantum changes only host time. At the
    // transaction level they serve in arrival order, so reads booked ahead
    // would hold the builder's requests of earlier cycles up: before the
    // bound, the next frame's build beside a stub at 512 took 6.4x as long
    // (Soldier, frames 2 and 3). Its reads are dependent (each waits for its
    // data), so a sync per read costs little host time.
    unsigned quantum_cycles = 1;
};

struct TraversalReport {
    uint64_t rays = 0, hits = 0, nodes_visited = 0, triangles_tested = 0;
    uint64_t checked = 0, mismatches = 0;
    std::string first_mismatch;
    uint64_t bytes_read = 0, reads = 0;
    uint64_t start_cycle = 0, end_cycle = 0;
    double host_seconds = 0.0;  // set by the platform
};

}  // namespace bvh::vp
