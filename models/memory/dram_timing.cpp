#include "memory/dram_timing.h"

#include "parameters/parameter_table.h"

namespace bvh::mem {

const char* to_string(DramModel m) { return m == DramModel::simple ? "simple" : "ddr"; }

namespace {
std::string key(const char* name, unsigned v) { return std::string("dram.ddr.") + name + " = " + std::to_string(v); }
}  // namespace

std::vector<std::string> DramTiming::problems() const {
    std::vector<std::string> out;
    // Every DRAM key's range, from parameters/parameters.def; what relates two keys is checked here.
#define BVH_PARAM_DRAM(path, option, type, member, ...) BVH_CHECK_RANGE_##type(out, path, member)
#include "parameters/parameters.def"
    if (size_bytes < bytes_per_cycle) out.push_back("dram.size_bytes is smaller than one word");
    if (model != DramModel::ddr) return out;
    // Only what would make the DDR timing meaningless is refused; the rest of
    // JESD79-3's relations are the user's to keep.
    const DdrTiming& d = ddr;
    if (bytes_per_cycle % 2)
        out.push_back("dram.bytes_per_cycle = " + std::to_string(bytes_per_cycle) +
                      ": must be even for dram.model ddr (two transfers per cycle)");
        // Every DDR key's range (parameters/parameters.def).
#define BVH_PARAM_DDR(path, option, type, member, ...) BVH_CHECK_RANGE_##type(out, path, d.member)
#include "parameters/parameters.def"
    if (d.burst_length % 2)
        out.push_back(key("burst_length", d.burst_length) + ": must be even (two transfers per cycle)");
    if (d.burst_length && d.columns % d.burst_length)
        out.push_back(key("columns", d.columns) + ": must be a multiple of dram.ddr.burst_length (" +
                      std::to_string(d.burst_length) + ")");
    if (d.tccd < d.burst_length / 2)
        out.push_back(key("tccd", d.tccd) + ": must be >= dram.ddr.burst_length / 2 (" +
                      std::to_string(d.burst_length / 2) + " cycles of data per burst)");
    if (d.tras < d.trcd)
        out.push_back(key("tras", d.tras) + ": must be >= dram.ddr.trcd (" + std::to_string(d.trcd) + ")");
    if (d.trc < d.tras + d.trp)
        out.push_back(key("trc", d.trc) + ": must be >= dram.ddr.tras + dram.ddr.trp (" +
                      std::to_string(d.tras + d.trp) + ")");
    if (d.tfaw < d.trrd)
        out.push_back(key("tfaw", d.tfaw) + ": must be >= dram.ddr.trrd (" + std::to_string(d.trrd) + ")");
    if (d.trfc >= d.trefi)
        out.push_back(key("trfc", d.trfc) + ": must be < dram.ddr.trefi (" + std::to_string(d.trefi) + ")");
    return out;
}

}  // namespace bvh::mem
