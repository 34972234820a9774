// The timing of one DRAM channel, behind the TLM target (memory/dram_channel.h)
// so that nothing else in the model knows which timing a channel has. A model
// is plain C++: the channel hands it each request (in arrival order, with the
// cycle the initiator issued it) and annotates the delay it returns; it never
// waits. Chosen by DramTiming::model: fixed latency (memory/fixed_latency_timing.h)
// or a DDR controller (memory/ddr_controller.h).
#pragma once

#include "memory/dram_timing.h"

#include <cstdint>
#include <memory>

namespace bvh::mem {

struct DramRequest {
    uint64_t cycle = 0;  // when the initiator issued it, in DRAM cycles
    uint64_t address = 0;
    uint64_t bytes = 0;
    bool write = false;
    unsigned initiator = 0;
};

struct DramAccess {
    uint64_t start = 0, end = 0;     // the data bus: first cycle of the first transfer, one past the last
    uint64_t done = 0;               // when the initiator has its response
    uint64_t bus_cycles = 0;         // data-bus cycles the access occupies (its share of "busy")
    uint64_t turnaround_cycles = 0;  // of its delay, what a change of direction cost
};

// What a DDR controller counts (zero for the simple model), for the report and
// an energy model: commands, bursts, row-buffer outcomes, stalls.
struct DramCommandCounts {
    uint64_t activates = 0, precharges = 0;  // precharges per bank (a refresh's precharge-all counts each open bank)
    uint64_t read_bursts = 0, write_bursts = 0, refreshes = 0;
    uint64_t row_hits = 0, row_misses = 0, row_conflicts = 0;  // per burst: row open, bank closed, other row open
    uint64_t refresh_stall_cycles = 0;                         // cycles a burst's data came later because of a refresh
    uint64_t queue_stall_cycles = 0;  // cycles requests waited for a free slot in their initiator's queue

    // What happened since `earlier` (a snapshot of the same counts).
    DramCommandCounts& operator-=(const DramCommandCounts& earlier) {
        activates -= earlier.activates, precharges -= earlier.precharges;
        read_bursts -= earlier.read_bursts, write_bursts -= earlier.write_bursts, refreshes -= earlier.refreshes;
        row_hits -= earlier.row_hits, row_misses -= earlier.row_misses, row_conflicts -= earlier.row_conflicts;
        refresh_stall_cycles -= earlier.refresh_stall_cycles, queue_stall_cycles -= earlier.queue_stall_cycles;
        return *this;
    }
};

class ChannelTiming {
public:
    virtual ~ChannelTiming() = default;
    // Serves one request after every request served before (arrival order,
    // even when its cycle is earlier than theirs) and counts it.
    virtual DramAccess serve(const DramRequest& r, DramCommandCounts& counts) = 0;
    // Refreshes due by `cycle` that no request has made the model issue yet
    // (it issues them when the next request comes), for counts at a given time.
    virtual uint64_t refreshes_pending(uint64_t /*cycle*/) const { return 0; }
};

std::unique_ptr<ChannelTiming> make_channel_timing(const DramTiming& t);

}  // namespace bvh::mem
