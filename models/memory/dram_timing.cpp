#include "memory/dram_timing.h"

#include "config/parameter_table.h"

namespace bvh::mem {

const char* to_string(DramModel m) { return m == DramModel::simple ? "simple" : "ddr"; }

namespace {
std::string key(const char* name, unsigned v) { return std::string("dram.ddr.") + name + " = " + std::to_string(v); }
}  // namespace

std::vector<std::string> DramTiming::problems() const {
    std::vector<std::string> out;
    // The ranges are config/parameters.def's; what relates two keys is checked here.
    config::check_range(out, "dram.bytes_per_cycle", bytes_per_cycle);
    config::check_range(out, "dram.clock_period_ns", clock_period_ns);
    config::check_range(out, "dram.latency_cycles", latency_cycles);
    config::check_range(out, "dram.burst_words", burst_words);
    config::check_range(out, "dram.turnaround_cycles", turnaround_cycles);
    config::check_range(out, "dram.size_bytes", double(size_bytes));
    if (size_bytes < bytes_per_cycle) out.push_back("dram.size_bytes is smaller than one word");
    if (model != DramModel::ddr) return out;
    // Only what would make the DDR timing meaningless is refused; the rest of
    // JESD79-3's relations are the user's to keep.
    const DdrTiming& d = ddr;
    if (bytes_per_cycle % 2)
        out.push_back("dram.bytes_per_cycle = " + std::to_string(bytes_per_cycle) +
                      ": must be even for dram.model ddr (two transfers per cycle)");
    const struct {
        const char* path;
        unsigned v;
    } ranges[] = {{"dram.ddr.cl", d.cl},
                  {"dram.ddr.cwl", d.cwl},
                  {"dram.ddr.trcd", d.trcd},
                  {"dram.ddr.trp", d.trp},
                  {"dram.ddr.tras", d.tras},
                  {"dram.ddr.trc", d.trc},
                  {"dram.ddr.trrd", d.trrd},
                  {"dram.ddr.tfaw", d.tfaw},
                  {"dram.ddr.tccd", d.tccd},
                  {"dram.ddr.twr", d.twr},
                  {"dram.ddr.twtr", d.twtr},
                  {"dram.ddr.trtp", d.trtp},
                  {"dram.ddr.trtw", d.trtw},
                  {"dram.ddr.trefi", d.trefi},
                  {"dram.ddr.trfc", d.trfc},
                  {"dram.ddr.burst_length", d.burst_length},
                  {"dram.ddr.banks", d.banks},
                  {"dram.ddr.columns", d.columns},
                  {"dram.ddr.queue_depth", d.queue_depth}};
    for (const auto& r : ranges) config::check_range(out, r.path, r.v);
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
