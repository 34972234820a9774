// Energy of a build from the counts a simulation makes (DESIGN.md "Cost"):
// FP operations per core class x energy per operation, primitive-buffer reads
// and writes x energy per access, the DRAM by TN-41-01 (cost/dram_energy.h),
// and leakage power x build time. The paper gives no power figures (§4.6.3:
// "unable to perform a detailed power analysis"); every constant here names
// its source. Plain C++, no SystemC.
#pragma once

#include "cost/area_model.h"
#include "cost/dram_energy.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace bvh::cost {

// What the units did in one build (the builder's own work; a host's upload
// and a traversal are not in it).
struct ActivityCounts {
    // Subtree builders, summed over them.
    uint64_t pu_prims = 0;        // primitives through the partitioning units (partitioned or binned only)
    uint64_t pu_partitioned = 0;  // of them partitioned: the side test on the split axis
    uint64_t pu_jobs = 0;         // node runs the partitioning units started
    uint64_t binning_prims = 0;   // summed over the per-axis binning units
    uint64_t sah_prims = 0, sah_evaluations = 0;
    uint64_t buffer_reads = 0, buffer_writes = 0;  // primitive-buffer words, all ports
    // The upper builder. Its partitioning units also stream the nodes they
    // hand off (no FP work): upper_pu_prims counts those too.
    uint64_t upper_pu_prims = 0, upper_pu_jobs = 0, upper_binning_prims = 0;
    uint64_t upper_sah_prims = 0, upper_sah_evaluations = 0;
    std::vector<DramCommandCounts> dram;  // per channel
    uint64_t cycles = 0;                  // the build, in logic clocks
    double clock_period_ns = 2.0;
    uint64_t primitives = 0;
};

// FP operations one event takes, per core class (the datapaths of
// cost/area_model.cpp, now counted per use).
FpCores ops_per_partitioning_prim();  // also per primitive per binning unit (one axis)
FpCores ops_per_node_setup();         // a bin-index datapath loading a node's bounds
FpCores ops_per_sah_prim();
FpCores ops_per_sah_evaluation(unsigned blocks, unsigned bins);

struct EnergyLibrary {
    // Energy per operation at 45 nm, 0.9 V: M. Horowitz, "Computing's energy
    // problem (and what we can do about it)", ISSCC 2014: 32-bit FP add
    // 0.9 pJ, FP multiply 3.7 pJ, 32-bit integer add 0.1 pJ. SUB is an add. A
    // compare is a 32-bit integer compare of the IEEE bit patterns (sign
    // handled apart), priced as an integer add. INV is not in the table: two
    // Newton-Raphson steps from a table seed, x' = x(2 - dx), each 2 MUL and 1
    // SUB: 4 x 3.7 + 2 x 0.9 = 16.6 pJ.
    std::array<double, kFpClasses> fp_pj_45nm{0.9, 0.9, 3.7, 16.6, 0.1};
    // 45 nm -> 65 nm: switched energy C V^2 with C proportional to the feature
    // size (the classic scaling rule, Dennard et al., IEEE JSSC 1974) and the
    // supply from Horowitz's 0.9 V to 1.1 V, between the 1.0 V of a 65 nm
    // general-purpose process and the 1.2 V of a low-power one:
    // (65/45) x (1.1/0.9)^2 = 2.16.
    double scale_45_to_65 = (65.0 / 45.0) * (1.1 / 0.9) * (1.1 / 0.9);
    // SRAM, a 64-bit access at 45 nm (Horowitz 2014): 10 pJ from 8 KB, 20 pJ
    // from 32 KB, 100 pJ from 1 MB. A power law through 8 KB and 1 MB, E =
    // 10 pJ x (size / 8 KB)^0.475, is within 4 % of the 32 KB point; the
    // energy of a wider word is taken in proportion to its bits. For the
    // standard 55296-byte buffer and its 216-bit word: 84 pJ at 45 nm, 180 pJ
    // at 65 nm. Writes are priced as reads (Horowitz gives one figure).
    double sram_pj_per_64bit_at_8kb = 10.0;
    double sram_size_exponent = 0.4746;  // log(100 / 10) / log(1 MB / 8 KB)
    // Leakage at 65 nm. Assumption: 15 mW per mm2, from the static-power
    // figures of a 65 nm, 1.2 V process in N. Weste, D. Harris, "CMOS VLSI
    // Design", 4th ed. (ch. 5: OFF current 100 nA/um for low-Vt, 10 nA/um for
    // high-Vt devices, gate leakage 5 nA/um) with about 1 um of transistor
    // width per um2 of layout, half of it off and 5 % low-Vt. Charged over the
    // whole area (the wiring's repeaters leak too) for the build's time.
    double leakage_w_per_mm2 = 0.015;
    // From 65 nm to the node priced (cost/tech_scaling.h; 1 at 65 nm):
    // multiplies the FP cores' and the SRAM's energy per operation.
    double tech_energy_factor = 1.0;

    double fp_pj(FpClass c) const { return fp_pj_45nm[static_cast<unsigned>(c)] * scale_45_to_65 * tech_energy_factor; }
    // One access of `word_bits` to an SRAM of `bytes`, at the node priced.
    double sram_access_pj(uint64_t bytes, unsigned word_bits) const;
};

// Which DRAM channels a build's energy is charged for. The channels are
// there whether the build uses them or not, and each draws its background
// (active-standby) power and refreshes for the whole build: `all` charges
// every channel of the instantiation (the default: the memory system the
// builder is wired to), `used` only those the build read or wrote (the
// others could be in self-refresh or serve someone else).
enum class DramChannels { all, used };
const char* to_string(DramChannels c);

struct UnitEnergy {
    std::string unit;
    double nj = 0.0;
};

struct EnergyBreakdown {
    FpCores ops;                             // operations per core class
    std::array<double, kFpClasses> fp_nj{};  // their energy
    std::vector<UnitEnergy> units;           // FP energy per unit class, then the buffers
    double fp_nj_total = 0.0, buffers_nj = 0.0, leakage_nj = 0.0;
    DramEnergy dram;
    bool dram_estimated = false;
    DramChannels dram_channels = DramChannels::all;  // which channels `dram` charges
    unsigned dram_channels_priced = 0, dram_channels_used = 0, dram_channels_total = 0;
    double total_nj = 0.0;
    // The total without the DRAM's background power, which the build's work
    // does not set (the channels' standby over its time).
    double total_without_dram_background_nj() const { return total_nj - dram.background_nj; }
    double seconds = 0.0, average_power_w = 0.0, nj_per_triangle = 0.0;
    // Per byte moved: a primitive-buffer word, and the DRAM's dynamic energy
    // (activates and bursts) and all of it (with refresh and background).
    double buffer_pj_per_byte = 0.0, dram_pj_per_byte_dynamic = 0.0, dram_pj_per_byte = 0.0;
};

EnergyBreakdown energy_of(const ActivityCounts& c, const Instantiation& in, double area_mm2, const DramRank& rank,
                          const EnergyLibrary& lib = {}, DramChannels channels = DramChannels::all);
// `e` (energy_of's, for the same counts and rank) with its DRAM priced for
// `channels` instead: the DRAM's figures and the totals they enter, the logic's
// (FP, buffers, leakage) as they were. energy_of ends with it, so a build's
// other pricing needs no second run of the whole model.
EnergyBreakdown priced_dram(EnergyBreakdown e, const ActivityCounts& c, const DramRank& rank, DramChannels channels);

}  // namespace bvh::cost
