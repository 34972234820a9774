// One DRAM channel as a TLM-2.0 LT target (DESIGN.md "Memory"). Without a
// TimeOrder (the transaction level) b_transport serves a request when it
// arrives and adds the channel's timing to the annotated delay without
// waiting: requests are served in arrival order. With one (the detailed level,
// memory/time_order.h) the calling thread waits until the request's time and
// the end of that time step, and the step's requests are served in a fixed
// order, so the result does not depend on process order or run-ahead. The timing is a
// model chosen by DramTiming::model (memory/channel_timing.h: the DDR controller
// or the simple fixed-latency bus); in both the data bus carries one transfer
// at a time, so no window exceeds the peak bandwidth. transport_dbg moves data
// in zero time; DMI is never granted, so
// every byte is seen and counted per initiator. The backing store
// (memory/backing_store.h) is reserved address space that the host fills on
// first touch, so a multi-gigabyte channel costs only what is used.
#pragma once

#include "memory/backing_store.h"
#include "memory/channel_timing.h"
#include "memory/dram_timing.h"
#include "memory/time_order.h"
#include "memory/transaction_record.h"

#include <tlm_utils/multi_passthrough_target_socket.h>
#include <systemc>
#include <tlm>

#include <cstdint>
#include <memory>
#include <vector>

namespace bvh::mem {

class DramChannel : public sc_core::sc_module {
public:
    // Several initiators may bind (e.g. a partitioning unit and the tree writer).
    tlm_utils::multi_passthrough_target_socket<DramChannel> target_socket{"target_socket"};

    struct InitiatorBytes {
        uint64_t read = 0, written = 0;
        uint64_t busy_cycles = 0;  // data-bus cycles of its transfers (DRAM clock)
    };
    struct Stats {
        uint64_t transactions = 0;
        uint64_t bytes_read = 0, bytes_written = 0;
        // "Busy": data-bus cycles (DRAM clock) occupied by transfers; a DDR
        // burst counts whole even when the request covers part of it.
        uint64_t busy_cycles = 0;
        uint64_t turnaround_cycles = 0;  // delay from direction changes
        uint64_t errors = 0;
        DramCommandCounts commands;                 // the DDR controller's counts (zero for the simple model)
        std::vector<InitiatorBytes> per_initiator;  // indexed by InitiatorTag::id
    };

    // Initiator tags a channel counts (InitiatorTag::id below this); a request
    // with a higher one is answered with TLM_GENERIC_ERROR_RESPONSE.
    static constexpr unsigned kMaxInitiators = 1024;

    DramChannel(const sc_core::sc_module_name& name, unsigned index, const DramTiming& timing);

    void set_sink(TransactionSink* sink) { m_sink = sink; }
    // Serve timed requests in simulated-time order through `order` (shared by
    // all channels of the simulation; before the simulation starts). Every
    // initiator must then call from an SC_THREAD.
    void set_time_order(TimeOrder* order) { m_order = order; }
    bool time_ordered() const { return m_order != nullptr; }
    const Stats& stats() const { return m_stats; }
    // The command counts as of the current simulation time: refreshes due by
    // now are counted even if no request has come since (the model issues them lazily).
    DramCommandCounts commands_now() const;
    const DramTiming& timing() const { return m_timing; }
    unsigned index() const { return m_index; }
    uint64_t pages_touched() const { return m_store.pages_touched(); }  // 64 KiB pages written
    // One past the highest byte ever written (timed or debug): the footprint.
    uint64_t high_water() const { return m_high_water; }
    // The same counting only writes below `limit` (set before the run): the
    // footprint without a region above it, such as the tree.
    void set_footprint_limit(uint64_t limit) { m_limit = limit; }
    uint64_t high_water_below_limit() const { return m_high_water_below; }
    // Backdoor for a host that places data before simulation starts; `side`:
    // bytes / 8 side-band bytes (memory/sideband.h), or none.
    void backdoor_write(uint64_t addr, const void* data, uint64_t bytes, const uint8_t* side = nullptr);
    void backdoor_read(uint64_t addr, void* data, uint64_t bytes, uint8_t* side = nullptr);

private:
    friend class TimeOrder;
    void b_transport(int, tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
    // Times, copies and counts one valid request (either order).
    void serve(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay, unsigned who);
    // Time order: this time step's queue, sorted (the tie rule), then its threads released.
    void serve_queue();
    unsigned int transport_dbg(int, tlm::tlm_generic_payload& gp);
    bool get_direct_mem_ptr(int, tlm::tlm_generic_payload&, tlm::tlm_dmi&) { return false; }
    bool in_range(const tlm::tlm_generic_payload& gp) const;
    void copy(tlm::tlm_generic_payload& gp);
    void note_write(uint64_t addr, uint64_t bytes);

    const unsigned m_index;
    const DramTiming m_timing;
    const sc_core::sc_time m_period;
    std::unique_ptr<ChannelTiming> m_model;
    BackingStore m_store;
    BackingStore m_side;  // side-band bits: byte a / 8 of this store holds those of data bytes a..a+7
    TransactionSink* m_sink = nullptr;
    TimeOrder* m_order = nullptr;
    struct Queued {
        unsigned who;
        tlm::tlm_generic_payload* gp;
        sc_core::sc_time* delay;  // the waiting b_transport's own
    };
    std::vector<Queued> m_queue;  // this round's requests, in arrival order
    sc_core::sc_event m_served;   // this round's requests are served
    uint64_t m_high_water = 0;
    uint64_t m_limit = ~uint64_t(0), m_high_water_below = 0;
    Stats m_stats;
};

}  // namespace bvh::mem
