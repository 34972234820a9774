// Parameters of one subtree builder (paper §3.1-3.2, Fig. 1b). Defaults are the
// standard instantiation of §4; every number the paper does not give is an
// assumption, stated next to its default.
#pragma once

#include "core/build_params.h"

#include <cstdint>
#include <string>
#include <vector>

namespace bvh::hw {

enum class Fidelity {
    detailed,     // a token is one primitive; units wait once per cycle of work
    transaction,  // a token is a run of primitives; units wait once per run
    estimate,     // no processes: an analytic schedule over the reference tree (estimate/hw_estimate.h)
};

const char* to_string(Fidelity f);

// When a split makes a new thread (§3.2.3).
enum class SpawnPolicy {
    until_t,  // the paper's words: "we spawn these off as new threads, until a
              // predetermined number of threads is reached"; a finished thread's
              // context is not refilled in that subtree
    refill,   // a right child goes to any free thread context (more parallelism
              // at the end of a subtree; not what the paper describes)
};

const char* to_string(SpawnPolicy p);

struct SubtreeConfig {
    core::BuildParams build;          // bins, leaf size, K_T, K_I (shared with the reference)
    unsigned partitioning_units = 4;  // P (paper §4: 4); 1..16
    unsigned threads = 8;             // T (paper §4: 8 threads, 16 SAH calculators); 1..16
    unsigned buffer_capacity = 2048;  // primitives per buffer (paper §4: 2048; 8192 per builder)
    double clock_period_ns = 2.0;     // 500 MHz (paper §4)
    Fidelity fidelity = Fidelity::transaction;

    // Primitive-buffer ports: one word per cycle, one cycle latency (paper §4:
    // Xilinx Block RAM, single ported, 216-bit words). The latency delays the
    // data on its way to the binning units; it does not cut the throughput.
    unsigned buffer_latency_cycles = 1;
    // Binning pipeline depth. Assumption: the paper gives only the total binning +
    // SAH latency (~40 cycles, §3.2.3); 8 cycles covers the centre add, subtract and
    // multiply of a pipelined FP datapath (Xilinx FP cores, a few cycles each).
    unsigned binning_latency_cycles = 8;
    // SAH calculator after the last primitive: the accumulators dump their bins in
    // order, one per cycle (Fig. 2 (1)->(2)), so B cycles, then the evaluators'
    // pipeline (area products, weighted sum, compare; Fig. 2 (3)) and the global
    // minimum. Assumption: 16 cycles, so that with the buffer latency
    // 1 + 8 + 16 + 16 = 41, about the paper's 40 for B = 16 (§3.2.3).
    unsigned sah_eval_latency_cycles = 16;
    // Cycles a partitioning unit spends switching to the next thread context and
    // loading its address registers. Assumption: 1 (a register-file read).
    unsigned thread_switch_cycles = 1;
    // Primitives the loading port accepts per cycle. Assumption: 4, one per
    // buffer pair (each buffer has one write port and loading is round-robin);
    // what feeds the port (the upper builder's DRAM reads) is usually slower.
    unsigned load_prims_per_cycle = 4;
    // Main control (control_timing.h): bits it moves per cycle. FITTED: the paper
    // gives no control timing. Fitted with upper.read_ahead_bursts on the Dragon
    // and the procedural cloth only (Table 1 times; scripts/calibrate.py --fit
    // over 16, 32, 64, 128 and 256 bits): 64 (the width of a Block RAM port
    // without its parity bits), Dragon +2.6 %, cloth -6.1 %; refitted at
    // upper.quantum_cycles 128 (20 Dec 2026): 64 and 2 again, Dragon -0.0 %,
    // cloth -8.1 %. The other scenes are held out. 0 = a control that costs
    // nothing.
    unsigned control_datapath_bits = 64;
    SpawnPolicy spawn_policy = SpawnPolicy::until_t;
    // FIFO depths in tokens (not visible in timing at the transaction level).
    unsigned fifo_depth = 64;
    // Elements each thread's wide stack holds (§3.2.1); a push beyond them stops
    // the build with an error (DESIGN.md invariant 4). The paper gives no depth.
    // Derived from its register budget: Table 3's 80 KB per partitioning unit
    // are the thread contexts and stacks (cost/area_model.cpp's reading), 10 KB
    // per thread per unit, so 40 KB = 327,680 bits per thread at P = 4; a stack
    // element is 707 bits at the standard instantiation
    // (ControlTiming::stack_element_bits: split, node and child AABBs, counts,
    // four buffer ranges, side bit); one element's worth is the context itself:
    // 327,680 / 707 - 1 = 462. The deepest built-in scene needs 35 (area-overflow).
    unsigned stack_depth = 462;
    // Bytes the node collector (subtree/node_collector.h: the subtree builder's
    // tree writer in a --builder subtree run) writes per cycle. Assumption: 24,
    // one 192-bit word, a DRAM channel's width (§4); the paper gives the
    // writer no width. A node record (32 bytes) takes two words at 24.
    unsigned collector_bytes_per_cycle = 24;

    static constexpr unsigned kMaxUnits = 16;

    unsigned capacity() const { return partitioning_units * buffer_capacity; }
    // Every problem, each naming the parameter; empty when usable.
    std::vector<std::string> problems() const;
};

}  // namespace bvh::hw
