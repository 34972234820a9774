// What a run has done so far, for a progress display outside the simulation:
// the model only stores into it (relaxed atomics: no lock, no SystemC event,
// no process), and a host thread reads it when it redraws. So showing progress
// cannot change the order in which the kernel runs the model's processes, nor
// any result (issue 20: a progress process used to move DRAM arrival order).
#pragma once

#include <atomic>
#include <cstdint>

namespace bvh::sim {

struct RunProgress {
    std::atomic<bool> building{false};     // between a START and its interrupt
    std::atomic<uint64_t> build_start{0};  // the START's cycle
    std::atomic<bool> traversing{false};   // the traversal has a tree to trace
    std::atomic<uint64_t> cycle{0};        // the tree writer's cycle at its last write
    std::atomic<uint64_t> ids{0};          // primitive IDs written, every build of the run
    std::atomic<uint64_t> tree_reads{0};   // the traversal stub's reads

    static void store(std::atomic<uint64_t>& a, uint64_t v) { a.store(v, std::memory_order_relaxed); }
    static uint64_t load(const std::atomic<uint64_t>& a) { return a.load(std::memory_order_relaxed); }
};

}  // namespace bvh::sim
