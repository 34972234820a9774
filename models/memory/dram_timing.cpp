#include "memory/dram_timing.h"

namespace bvh::mem {

const char* to_string(DramModel m) { return m == DramModel::simple ? "simple" : "ddr"; }

namespace {
std::string key(const char* name, unsigned v) { return std::string("dram.ddr.") + name + " = " + std::to_string(v); }
}  // namespace

std::vector<std::string> DramTiming::problems() const {
    std::vector<std::string> out;
    if (bytes_per_cycle < 1) out.push_back("dram.bytes_per_cycle must be >= 1");
    if (!(clock_period_ns > 0.0)) out.push_back("dram.clock_period_ns must be > 0");
    if (burst_words < 1) out.push_back("dram.burst_words must be >= 1");
    if (size_bytes < bytes_per_cycle) out.push_back("dram.size_bytes is smaller than one word");
    if (model != DramModel::ddr) return out;
    // Only what would make the DDR timing meaningless is refused; the rest of
    // JESD79-3's relations are the user's to keep.
    const DdrTiming& d = ddr;
    if (bytes_per_cycle % 2)
        out.push_back("dram.bytes_per_cycle = " + std::to_string(bytes_per_cycle) +
                      ": must be even for dram.model ddr (two transfers per cycle)");
    const struct {
        const char* name;
        unsigned v, lo, hi;
    } ranges[] = {{"cl", d.cl, 1, 64},
                  {"cwl", d.cwl, 1, 64},
                  {"trcd", d.trcd, 1, 256},
                  {"trp", d.trp, 1, 256},
                  {"tccd", d.tccd, 1, 64},
                  {"trefi", d.trefi, 1, 1u << 20},
                  {"banks", d.banks, 1, 64},
                  {"columns", d.columns, 2, 1u << 16},
                  {"burst_length", d.burst_length, 2, 64},
                  {"queue_depth", d.queue_depth, 1, 4096}};
    for (const auto& r : ranges)
        if (r.v < r.lo || r.v > r.hi)
            out.push_back(key(r.name, r.v) + ": must be in [" + std::to_string(r.lo) + ", " + std::to_string(r.hi) +
                          "]");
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
