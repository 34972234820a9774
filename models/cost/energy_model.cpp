#include "cost/energy_model.h"

#include <cmath>
#include <utility>

namespace bvh::cost {

// A primitive through one bin-index datapath (cost/area_model.cpp): the
// centre (ADD), its offset from the node's minimum and the clamp (2 SUB), the
// index (MUL). The extent, its inverse and the scale (SUB, INV, MUL) depend on
// the node only and are computed once per node run: ops_per_node_setup().
FpCores ops_per_partitioning_prim() { return fp_cores(1, 2, 1, 0, 0); }
FpCores ops_per_node_setup() { return fp_cores(0, 1, 1, 1, 0); }

// An accumulated primitive grows the AABB of its bin on each axis: three unions.
FpCores ops_per_sah_prim() { return fp_cores(0, 0, 0, 0, 3 * 6); }

// One evaluation (a node's split, Fig. 2 (2)-(3)): the merge units combine the
// `blocks` partial vectors bin by bin (B(blocks - 1) unions per axis); each
// evaluator sweeps its B - 1 boundaries from the left and from the right, a
// union and a half area weighted by the count per step (6 CMP, 3 SUB, 4 MUL,
// 2 ADD), sums the two sides per boundary (ADD) and keeps the lowest (CMP);
// the global minimum takes two more compares.
FpCores ops_per_sah_evaluation(unsigned blocks, unsigned bins) {
    const uint64_t steps = 2ull * (bins - 1);  // per axis
    const uint64_t merge_unions = uint64_t(bins) * (blocks - 1);
    FpCores c = fp_cores(2 * steps + (bins - 1), 3 * steps, 4 * steps, 0, 6 * (merge_unions + steps) + (bins - 1));
    for (auto& n : c.n) n *= 3;
    c[FpClass::cmp] += 2;
    return c;
}

double EnergyLibrary::sram_access_pj(uint64_t bytes, unsigned word_bits) const {
    const double e64 = sram_pj_per_64bit_at_8kb * std::pow(double(bytes) / 8192.0, sram_size_exponent);
    return e64 * word_bits / 64.0 * scale_45_to_65 * tech_energy_factor;
}

const char* to_string(DramChannels c) { return c == DramChannels::used ? "used" : "all"; }

EnergyBreakdown energy_of(const ActivityCounts& c, const Instantiation& in, double area_mm2, const DramRank& rank,
                          const EnergyLibrary& lib, DramChannels channels) {
    EnergyBreakdown e;
    auto fp_energy = [&](const FpCores& ops) {
        double nj = 0.0;
        for (unsigned i = 0; i < kFpClasses; ++i) {
            const double x = double(ops.n[i]) * lib.fp_pj(static_cast<FpClass>(i)) * 1e-3;
            e.fp_nj[i] += x;
            nj += x;
        }
        e.ops.add(ops);
        return nj;
    };
    auto unit = [&](const char* name, std::initializer_list<std::pair<FpCores, uint64_t>> parts) {
        FpCores ops;
        for (const auto& [per, times] : parts) ops.add(per, times);
        const double nj = fp_energy(ops);
        e.units.push_back({name, nj});
        e.fp_nj_total += nj;
    };
    // Each node run sets up the side test of a partitioning unit and the three
    // axes of its binning units. A partitioning unit tests the side of the
    // primitives it partitions; the ones it only streams to its binning units
    // (set-up, rebinning) take no FP work there. The upper builder's counts do
    // not tell partitioned from streamed primitives: its side tests are
    // counted for every primitive it bins (an overcount by its set-up pass).
    unit("partitioning_unit", {{ops_per_partitioning_prim(), c.pu_partitioned}, {ops_per_node_setup(), c.pu_jobs}});
    unit("binning_units", {{ops_per_partitioning_prim(), c.binning_prims}, {ops_per_node_setup(), 3 * c.pu_jobs}});
    unit("sah_calculator", {{ops_per_sah_prim(), c.sah_prims},
                            {ops_per_sah_evaluation(in.partitioning_units, in.bins), c.sah_evaluations}});
    unit("upper_partitioning_unit",
         {{ops_per_partitioning_prim(), c.upper_binning_prims / 3}, {ops_per_node_setup(), c.upper_pu_jobs}});
    unit("upper_binning_units",
         {{ops_per_partitioning_prim(), c.upper_binning_prims}, {ops_per_node_setup(), 3 * c.upper_pu_jobs}});
    unit("upper_sah_calculator", {{ops_per_sah_prim(), c.upper_sah_prims},
                                  {ops_per_sah_evaluation(in.ram_pairs, in.bins), c.upper_sah_evaluations}});

    const double word_pj = lib.sram_access_pj(primitive_buffer_bytes(in.buffer_capacity), kPrimitiveWordBytes * 8);
    e.buffers_nj = double(c.buffer_reads + c.buffer_writes) * word_pj * 1e-3;
    e.units.push_back({"primitive_buffers", e.buffers_nj});
    e.buffer_pj_per_byte = word_pj / kPrimitiveWordBytes;

    e.seconds = double(c.cycles) * c.clock_period_ns * 1e-9;
    e.leakage_nj = lib.leakage_w_per_mm2 * area_mm2 * e.seconds * 1e9;
    return priced_dram(std::move(e), c, rank, channels);
}

EnergyBreakdown priced_dram(EnergyBreakdown e, const ActivityCounts& c, const DramRank& rank, DramChannels channels) {
    // What depends on the channels priced starts again: the logic's figures stay.
    e.dram = {};
    e.dram_estimated = false;
    e.dram_channels_priced = e.dram_channels_used = 0;
    e.dram_pj_per_byte_dynamic = e.dram_pj_per_byte = e.average_power_w = e.nj_per_triangle = 0.0;
    uint64_t dram_bytes = 0;
    e.dram_channels = channels;
    e.dram_channels_total = static_cast<unsigned>(c.dram.size());
    for (const auto& ch : c.dram) {
        const bool used = ch.bytes_read + ch.bytes_written > 0;
        e.dram_channels_used += used ? 1 : 0;
        if (channels == DramChannels::used && !used) continue;
        ++e.dram_channels_priced;
        e.dram += dram_energy(ch, rank);
        e.dram_estimated = e.dram_estimated || ch.estimated;
        dram_bytes += ch.bytes_read + ch.bytes_written;
    }
    if (dram_bytes) {
        e.dram_pj_per_byte_dynamic = e.dram.dynamic_nj() * 1e3 / double(dram_bytes);
        e.dram_pj_per_byte = e.dram.total_nj() * 1e3 / double(dram_bytes);
    }
    e.total_nj = e.fp_nj_total + e.buffers_nj + e.dram.total_nj() + e.leakage_nj;
    if (e.seconds > 0) e.average_power_w = e.total_nj * 1e-9 / e.seconds;
    if (c.primitives) e.nj_per_triangle = e.total_nj / double(c.primitives);
    return e;
}

}  // namespace bvh::cost
