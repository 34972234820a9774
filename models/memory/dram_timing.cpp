#include "memory/dram_timing.h"

namespace bvh::mem {

std::vector<std::string> DramTiming::problems() const {
    std::vector<std::string> out;
    if (bytes_per_cycle < 1) out.push_back("dram.bytes_per_cycle must be >= 1");
    if (!(clock_period_ns > 0.0)) out.push_back("dram.clock_period_ns must be > 0");
    if (burst_words < 1) out.push_back("dram.burst_words must be >= 1");
    if (size_bytes < bytes_per_cycle) out.push_back("dram.size_bytes is smaller than one word");
    return out;
}

}  // namespace bvh::mem
