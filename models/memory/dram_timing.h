// Timing and size of one DRAM channel. Paper §4: each DRAM "is capable of
// delivering one 192-bit word per cycle and also operates at 500MHz"; the rest
// is not given and is an assumption, stated next to its default.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace bvh::mem {

struct DramTiming {
    unsigned bytes_per_cycle = 24;  // one 192-bit word per cycle (paper §4: just over 11 GB/s)
    double clock_period_ns = 2.0;   // 500 MHz (paper §4)
    // Cycles from a request to its first word. Assumption: 20 cycles = 40 ns,
    // about a DDR3 row miss (tRCD + CL) plus the controller.
    unsigned latency_cycles = 20;
    // Largest transaction, in words; a longer one gets TLM_BURST_ERROR_RESPONSE
    // and initiators cut their streams into bursts of this size. Assumption: 16
    // words = 384 bytes, a few DDR bursts of one open row.
    unsigned burst_words = 16;
    // Dead cycles on the data bus when it changes direction. Assumption: 4 (tWTR-like).
    unsigned turnaround_cycles = 4;
    uint64_t size_bytes = uint64_t(1) << 30;  // address space of the channel (1 GiB)

    std::vector<std::string> problems() const;
};

}  // namespace bvh::mem
