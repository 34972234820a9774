// The DDR controller timing (dram.model "ddr"): one rank of DDR3 banks behind
// an open-page controller, computed in O(1) per burst from the channel's state
// at each request, as an LT model (nothing waits; the delay is annotated).
//
// - A request is cut into bursts of DdrTiming::burst_length transfers (BL8:
//   96 bytes, 4 cycles of the 96-bit channel); a burst only partly covered by
//   the request still moves whole (a write uses the data mask).
// - Address mapping, row : bank : column with the column lowest: burst b of the
//   channel is column burst b % C of bank (b / C) % B, row b / (C * B), with C
//   bursts per row (columns / burst_length = 128) and B banks. A stream of
//   consecutive bursts stays in one open row for 12 KB (row hits), then moves
//   to the next bank, whose activate overlaps the data still streaming from the
//   previous one; the two write streams of a partition (lower and upper
//   register) sit in different rows and mostly in different banks.
// - Open page: a row stays open until a burst needs another row of its bank
//   (precharge, then activate: a conflict) or a refresh closes every bank.
// - Commands: row commands (PRE, ACT) in request order, column commands (READ,
//   WRITE) in request order, and the row commands of a request may go ahead of
//   the column commands of earlier ones (bank look-ahead). tRCD, tRP, tRAS, tRC,
//   tRRD, tFAW, CL/CWL, tCCD, tWR, tRTP, tWTR (write to read) and tRTW (read to
//   write) hold; the data bus carries one burst at a time. The command bus is
//   not modelled as a resource (at most three commands per 4-cycle burst).
// - Refresh: REF n is due at n * tREFI; when a burst's first command would come
//   at or after that, every open bank is precharged, REF is issued (never
//   postponed) and nothing starts until tRFC after it.
// - Queue: a request from an initiator is not seen before the request
//   queue_depth earlier from the same initiator has completed.
// - A request that arrives with an earlier cycle than the last one is served
//   after it, in arrival order; its cycle is only a lower bound on its commands.
#pragma once

#include "memory/channel_timing.h"

#include <array>
#include <cstdint>
#include <vector>

namespace bvh::mem {

class DdrController : public ChannelTiming {
public:
    explicit DdrController(const DramTiming& t);
    DramAccess serve(const DramRequest& r, DramCommandCounts& counts) override;
    uint64_t refreshes_pending(uint64_t cycle) const override;

    struct Location {
        unsigned bank = 0;
        uint64_t row = 0, column_burst = 0;
    };
    // Where a channel address lies (the mapping above).
    Location locate(uint64_t address) const;
    uint64_t burst_bytes() const { return m_burst_bytes; }

private:
    // Cycles as signed numbers so that "never" is far in the past.
    using Cycle = int64_t;
    static constexpr Cycle kNever = INT64_MIN / 4;
    enum class RowState { hit, miss, conflict };
    struct Bank {
        bool open = false;
        uint64_t row = 0;
        Cycle act_ok = kNever;  // earliest ACT (tRP after PRE, tRC after ACT)
        Cycle pre_ok = kNever;  // earliest PRE (tRAS after ACT, tRTP after READ, tWR after write data)
        Cycle col_ok = kNever;  // earliest READ/WRITE (tRCD after ACT)
    };
    struct Plan {
        RowState state = RowState::hit;
        Cycle pre = kNever, act = kNever, col = 0, data = 0;
        Cycle turnaround = 0;
        Cycle first() const { return state == RowState::conflict ? pre : state == RowState::miss ? act : col; }
    };
    Plan plan(const Location& at, bool write, Cycle earliest) const;
    void commit(const Location& at, bool write, const Plan& p, DramCommandCounts& counts);
    // Every refresh due at or before `cycle`.
    void refresh_until(Cycle cycle, DramCommandCounts& counts);

    const DdrTiming m_d;
    const uint64_t m_burst_bytes, m_bursts_per_row;
    const Cycle m_burst_cycles;
    std::vector<Bank> m_banks;
    Cycle m_last_row_cmd = kNever;                                // row commands stay in order
    std::array<Cycle, 4> m_acts{kNever, kNever, kNever, kNever};  // the last four ACTs (tFAW), oldest at m_act_next
    unsigned m_act_next = 0;
    Cycle m_last_act = kNever;                                               // tRRD
    Cycle m_last_col = kNever, m_last_read = kNever, m_last_write = kNever;  // column commands
    Cycle m_bus_free = 0;                                                    // first cycle the data bus is free
    Cycle m_refresh_due;                                                     // when the next REF is due
    Cycle m_refresh_end = 0;  // no command before this (tRFC after the last REF)
    // Per initiator: completion cycles of its last queue_depth requests (a ring).
    struct Queue {
        std::vector<Cycle> done;
        unsigned next = 0;
    };
    std::vector<Queue> m_queues;
};

}  // namespace bvh::mem
