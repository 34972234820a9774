#include "params/hw_config.h"

#include "parameters/parameter_table.h"

#include "memory/prim_record.h"
#include "memory/tree_layout.h"

#include <algorithm>

namespace bvh::hw {

unsigned HwConfig::prims_per_burst() const {
    return std::max(1u, dram.burst_words * dram.bytes_per_cycle / std::max(1u, prim_record_bytes));
}

static_assert(config::parameter("upper.ram_pairs").hi == HwConfig::kMaxRamPairs &&
                  config::parameter("upper.subtree_builders").hi == HwConfig::kMaxSubtreeBuilders,
              "parameters/parameters.def's R and S bounds size the register block and unit arrays");
static_assert(config::parameter("upper.prim_record_bytes").lo == mem::kPrimRecordSidebandBytes,
              "upper.prim_record_bytes: parameters/parameters.def's lower bound is the side-band record");

// Every UPPER key's range, from parameters/parameters.def; what relates two keys is checked here.
std::vector<std::string> HwConfig::problems(uint64_t prims) const {
    std::vector<std::string> out = subtree.problems();
    for (const auto& p : dram.problems()) out.push_back(p);
#define BVH_PARAM_UPPER(path, option, type, member, ...) BVH_CHECK_RANGE_##type(out, path, member)
#include "parameters/parameters.def"
    if (handoff_threshold > subtree.capacity())
        out.push_back("handoff_threshold = " + std::to_string(handoff_threshold) +
                      ": above the subtree builders' capacity of " + std::to_string(subtree.capacity()));
    if (prim_record_bytes != mem::kPrimRecordSidebandBytes && prim_record_bytes < mem::kPrimRecordInlineBytes)
        out.push_back("prim_record_bytes = " + std::to_string(prim_record_bytes) +
                      ": must be 24 (the ID in the side band) or at least 28 (the ID inline)");
    if (prim_record_bytes > dram.burst_words * dram.bytes_per_cycle)
        out.push_back("prim_record_bytes = " + std::to_string(prim_record_bytes) + ": larger than one DRAM burst");
    if (tree_channel >= channels())
        out.push_back("tree_channel = " + std::to_string(tree_channel) + ": there are only " +
                      std::to_string(channels()) + " channels");
    if (prims > mem::TreeLayout::kMaxPrims)
        out.push_back(std::to_string(prims) + " primitives: the tree header's 32-bit ID offset holds at most " +
                      std::to_string(mem::TreeLayout::kMaxPrims) + " (memory/tree_layout.h)");
    if (prims) {
        // Each pair's RAMs hold its share twice (the scene and the partitioned copy
        // swap roles), and the tree channel holds the tree beyond that.
        const uint64_t share = placement(prims).max_count();
        const uint64_t need = share * prim_record_bytes;
        const uint64_t tree_need = mem::TreeLayout::align(need) + mem::TreeLayout::bytes(prims);
        if (need > dram.size_bytes || tree_need > dram.size_bytes)
            out.push_back("the scene (" + std::to_string(prims) + " primitives) needs " +
                          std::to_string(std::max(need, tree_need)) + " bytes in a channel; dram.size_bytes is " +
                          std::to_string(dram.size_bytes));
        if (prims >= (uint64_t(1) << 31)) out.push_back("more than 2^31 primitives");
        if (mem::id_in_sideband(prim_record_bytes) && prims > mem::kSidebandIdLimit)
            out.push_back(
                "prim_record_bytes = 24 holds primitive IDs below 2^24 (16777216) in the side band; the scene has " +
                std::to_string(prims) + " primitives: use 28");
    }
    return out;
}

}  // namespace bvh::hw
