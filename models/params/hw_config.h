// Parameters of the whole builder of paper Fig. 1a: R RAM pairs with the upper
// builder, S subtree builders, the DRAM channels. Defaults are the standard
// instantiation of §4 (R = 2, S = 2); assumptions are stated next to them.
#pragma once

#include "memory/dram_timing.h"
#include "memory/scene_placement.h"
#include "params/subtree_config.h"

#include <string>
#include <vector>

namespace bvh::hw {

struct HwConfig {
    // Limits of the model, not of the paper (which stops at 4, §4.3): R sizes the
    // per-pair registers and the upper builder's per-pair state, and the upper
    // builder's P = R binning units are bounded by SubtreeConfig::kMaxUnits.
    static constexpr unsigned kMaxRamPairs = SubtreeConfig::kMaxUnits;
    static constexpr unsigned kMaxSubtreeBuilders = 16;

    SubtreeConfig subtree;            // P, T, buffers, bins, leaf size, clock, fidelity (shared by the upper builder)
    unsigned ram_pairs = 2;           // R (paper §4: two RAM pairs, four DDR ports); 1..kMaxRamPairs
    unsigned subtree_builders = 2;    // S (paper §4: two); 1..kMaxSubtreeBuilders
    unsigned handoff_threshold = 0;   // a node of at most this many primitives goes to a subtree builder; 0 = capacity
    unsigned prim_record_bytes = 24;  // 24 (ID in the side band) or >= 28 (ID inline): memory/prim_record.h
    mem::PairSplit pair_split = mem::PairSplit::interleaved;  // see memory/scene_placement.h
    mem::DramTiming dram;
    // Bursts the upper builder's partitioning unit may have in flight ahead of
    // the one it processes: its read buffer (the paper: it reads "in bursts",
    // §3.2.4, and gives no size). FITTED on the Dragon and the procedural cloth (Table 1; scripts/calibrate.py
    // --fit, from 1, 2, 4 and 8 together with subtree.control_datapath_bits;
    // the other scenes held out): 2; refitted at quantum 128: 2 again.
    unsigned read_ahead_bursts = 2;
    // Bursts its write buffer holds while they are written (§3.2.4: it
    // "buffer[s] writes into bursts"). Assumption: 4, twice its read buffer (a
    // partition writes two streams, the left and the right child).
    unsigned write_buffer_bursts = 4;
    // Transaction level: how far (cycles) the upper builder's units may run
    // ahead of simulation time before they synchronise (the TLM quantum). At
    // this level the DRAM serves requests in arrival order, so requests booked
    // ahead can delay another initiator's of earlier cycles: the error against
    // the detailed level (which serves in simulated-time order and ignores the
    // quantum) depends on it, not monotonically. A simulation-accuracy knob,
    // not a hardware parameter: 16 cycles (32 ns) keeps the transaction level
    // within -1.24 % (room) to +0.1 % of the detailed level on every built-in
    // and shared scene; 32 and 128 do not (beast_ajc -2.31 % and -2.29 %). On
    // the Dragon it costs about 3 % more host CPU than 128 (issue 20;
    // scripts/quantum_table.py, README "Fidelity levels").
    unsigned quantum_cycles = 16;
    unsigned tree_channel = 1;  // where the tree writer puts the tree (channel B of pair 0)
    // Writes the tree writer may have posted and not yet completed (its write
    // buffer, of bursts). Assumption: 8, the queue depth of a DRAM controller
    // port; the paper says only that nodes and IDs are "collected from these
    // FIFOs and written out to RAM" (§3.2.1).
    unsigned tree_writer_posted_writes = 8;
    // Nodes the upper builder's one stack holds (§3.2.4); a push beyond them
    // stops the build with an error (DESIGN.md invariant 4). Assumption: the
    // paper gives the upper builder no registers; its one thread gets the
    // stack depth of a subtree-builder thread (SubtreeConfig::stack_depth, 462).
    // It holds the right children pending above the hand-off level, so a scene
    // needs about as many as the upper levels are deep.
    unsigned stack_depth = 462;

    unsigned threshold() const { return handoff_threshold ? handoff_threshold : subtree.capacity(); }
    unsigned channels() const { return 2 * ram_pairs; }
    unsigned prims_per_burst() const;
    // Where the host puts each of `prims` primitives (pair and position).
    mem::ScenePlacement placement(uint64_t prims) const {
        return mem::ScenePlacement(prims, ram_pairs, prims_per_burst(), pair_split);
    }
    // Every problem, each naming the parameter, for a scene of `prims` primitives.
    std::vector<std::string> problems(uint64_t prims) const;
};

}  // namespace bvh::hw
