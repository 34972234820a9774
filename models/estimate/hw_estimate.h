// The estimate level (--fidelity estimate): the whole builder's cycles, DRAM
// bytes per channel, phases and limiters computed from the reference
// builder's tree and the HwConfig, without SystemC processes (issue 24).
//
// What it computes, unit by unit (each formula in hw_estimate.cpp names the
// unit and the parameter it stands for):
// - the upper builder (§3.2.4): its one thread's jobs in the order its control
//   runs them (setup, a partition per upper inner node, a hand-off per
//   subtree), each as long as its largest RAM pair's share streamed at the
//   channel's rate plus the job's latency;
// - the subtree builders (§3.2.1-3.2.3): the main control's strict
//   round-robin over T threads, replayed per node in plain C++ with each
//   partitioning unit's share of the node (the buffers' contents follow the
//   round-robin load and the partitions' lower/upper address registers), the
//   control's record moves (control_timing.h) and the binning + SAH latency;
// - the S subtree builders as a list schedule of the hand-offs (the upper
//   builder stalls when none is idle);
// - DRAM bytes: every pass's records and the tree as the tree writer writes it.
// What it does not estimate is listed in HwReport::not_estimated (the DDR
// command counts, the units' activity and so the energy, the footprint).
#pragma once

#include "core/bvh.h"
#include "core/prim_ref.h"
#include "params/hw_config.h"
#include "results/hw_results.h"

#include <vector>

namespace bvh::hw {

// Constants the parameters do not give. FITTED against the detailed level on
// the Dragon (stanford_dragon_871k.glb) and the built-in cloth only (issue 24;
// every other scene held out, README "Estimate level").
struct EstimateConstants {
    // Cycles per primitive of an upper-builder stream, over one record per
    // bytes_per_cycle and the refreshes (tRFC per tREFI): what the DDR
    // channel's row changes and the read-ahead of read_ahead_bursts cost.
    // FITTED: the upper levels' phase (setup and partitions before the first
    // hand-off, no tree writes yet) of the detailed level over the estimate's
    // with 1.0 was 1.290 on the Dragon (1,810,003 / 1,402,708 cycles) and 1.247
    // on the cloth (181,317 / 145,365); their mean 1.27 over the refresh's
    // 1.0205 is 1.245.
    double dram_stream_factor = 1.245;
    // Builder cycles a tree-writer burst takes from an upper-builder stream on
    // the tree's channel: its data and the turnarounds and row changes around
    // it (the DDR3 parameters alone give about 55: 16 data + tRTW 7 + tWTR 4 +
    // 2 (tRP + tRCD) 28); hw_estimate.cpp saturates the share it takes. FITTED
    // on the two scenes' total cycles over 150, 250 and 300: (Dragon, cloth)
    // -3.1/-3.3, +0.3/-3.3, +2.0/-3.2 %; 250 has the least squared error.
    double tree_write_cycles = 250.0;
    // Builder cycles the tree writer spends per write when the records of
    // several subtree builders interleave (each node record and each leaf's
    // IDs a write of its own, tree_writer_posted_writes in flight): the one
    // tree writer bounds the parallel phase when many builders feed it (paper
    // Fig. 3's S = R = 8, 16). FITTED on the Dragon and the cloth at
    // S = R = 16 against the detailed level (README "Estimate level").
    double writer_cycles_per_write = 7.0;
};

// `prims`: the scene as built; `tree`: the reference builder's tree of it.
// Throws std::invalid_argument for a bad configuration (as run_hw does).
HwReport estimate_hw(const std::vector<core::PrimRef>& prims, const core::Bvh& tree, const HwConfig& cfg,
                     const EstimateConstants& k = {});

}  // namespace bvh::hw
