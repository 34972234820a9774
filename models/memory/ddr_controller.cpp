#include "memory/ddr_controller.h"

#include <algorithm>

namespace bvh::mem {

DdrController::DdrController(const DramTiming& t)
    : m_d(t.ddr),
      m_burst_bytes(uint64_t(t.ddr.burst_length) * (t.bytes_per_cycle / 2)),
      m_bursts_per_row(t.ddr.columns / t.ddr.burst_length),
      m_burst_cycles(t.ddr.burst_length / 2),
      m_banks(t.ddr.banks),
      m_refresh_due(t.ddr.trefi) {}

DdrController::Location DdrController::locate(uint64_t address) const {
    const uint64_t burst = address / m_burst_bytes, in_bank = burst / m_bursts_per_row;
    return Location{static_cast<unsigned>(in_bank % m_banks.size()), in_bank / m_banks.size(),
                    burst % m_bursts_per_row};
}

DdrController::Plan DdrController::plan(const Location& at, bool write, Cycle earliest) const {
    Plan p;
    const Bank& b = m_banks[at.bank];
    const Cycle t = std::max(earliest, m_refresh_end);
    Cycle col_ready;
    if (b.open && b.row == at.row) {
        p.state = RowState::hit;
        col_ready = std::max(t, b.col_ok);
    } else {
        Cycle row_cmd = std::max(t, m_last_row_cmd);
        Cycle act = std::max(row_cmd, b.act_ok);
        if (b.open) {
            p.state = RowState::conflict;
            p.pre = std::max(row_cmd, b.pre_ok);
            act = std::max(act, p.pre + Cycle(m_d.trp));
        } else {
            p.state = RowState::miss;
        }
        act = std::max({act, m_last_act + Cycle(m_d.trrd), m_acts[m_act_next] + Cycle(m_d.tfaw)});
        p.act = act;
        col_ready = act + Cycle(m_d.trcd);
    }
    const Cycle latency = write ? m_d.cwl : m_d.cl;
    // In order behind the last column command, and the data behind the last burst on the bus.
    Cycle col = std::max({col_ready, m_last_col + Cycle(m_d.tccd), m_bus_free - latency});
    // A change of direction: write data must be tWTR over before a READ, a READ tRTW before a WRITE.
    const Cycle turn =
        write ? m_last_read + Cycle(m_d.trtw) : m_last_write + Cycle(m_d.cwl) + m_burst_cycles + Cycle(m_d.twtr);
    if (turn > col) {
        p.turnaround = turn - col;
        col = turn;
    }
    p.col = col;
    p.data = col + latency;
    return p;
}

void DdrController::commit(const Location& at, bool write, const Plan& p, DramCommandCounts& counts) {
    Bank& b = m_banks[at.bank];
    if (p.state == RowState::conflict) {
        ++counts.precharges;
        b.act_ok = std::max(b.act_ok, p.pre + Cycle(m_d.trp));
        m_last_row_cmd = p.pre;
    }
    if (p.state == RowState::hit) {
        ++counts.row_hits;
    } else {
        ++(p.state == RowState::miss ? counts.row_misses : counts.row_conflicts);
        ++counts.activates;
        b.open = true;
        b.row = at.row;
        b.act_ok = std::max(b.act_ok, p.act + Cycle(m_d.trc));
        b.pre_ok = p.act + Cycle(m_d.tras);
        b.col_ok = p.act + Cycle(m_d.trcd);
        m_last_row_cmd = m_last_act = p.act;
        m_acts[m_act_next] = p.act;
        m_act_next = (m_act_next + 1) % m_acts.size();
    }
    m_last_col = p.col;
    if (write) {
        ++counts.write_bursts;
        m_last_write = p.col;
        b.pre_ok = std::max(b.pre_ok, p.col + Cycle(m_d.cwl) + m_burst_cycles + Cycle(m_d.twr));
    } else {
        ++counts.read_bursts;
        m_last_read = p.col;
        b.pre_ok = std::max(b.pre_ok, p.col + Cycle(m_d.trtp));
    }
    m_bus_free = p.data + m_burst_cycles;
}

void DdrController::refresh_until(Cycle cycle, DramCommandCounts& counts) {
    while (m_refresh_due <= cycle) {
        // Precharge every open bank (as soon as each may be), then REF tRP later.
        Cycle ref = std::max({m_refresh_due, m_last_row_cmd, m_refresh_end});
        Cycle pre_all = ref;
        bool any_open = false;
        for (const Bank& b : m_banks)
            if (b.open) any_open = true, pre_all = std::max(pre_all, b.pre_ok);
        if (any_open) {
            for (Bank& b : m_banks)
                if (b.open) {
                    ++counts.precharges;
                    b.open = false;
                    b.act_ok = std::max(b.act_ok, pre_all + Cycle(m_d.trp));
                }
            ref = pre_all + Cycle(m_d.trp);
        }
        ++counts.refreshes;
        m_refresh_end = ref + Cycle(m_d.trfc);
        m_last_row_cmd = ref;
        m_refresh_due += m_d.trefi;
        // An idle channel (every bank closed, the last REF over): each further
        // REF due by `cycle` is issued when due, so count them at once.
        if (m_refresh_due <= cycle && m_refresh_end <= m_refresh_due) {
            const Cycle n = (cycle - m_refresh_due) / Cycle(m_d.trefi) + 1,
                        last = m_refresh_due + (n - 1) * Cycle(m_d.trefi);
            counts.refreshes += uint64_t(n);
            m_refresh_end = last + Cycle(m_d.trfc);
            m_last_row_cmd = last;
            m_refresh_due += n * Cycle(m_d.trefi);
        }
    }
}

uint64_t DdrController::refreshes_pending(uint64_t cycle) const {
    return Cycle(cycle) >= m_refresh_due ? uint64_t((Cycle(cycle) - m_refresh_due) / Cycle(m_d.trefi) + 1) : 0;
}

DramAccess DdrController::serve(const DramRequest& r, DramCommandCounts& counts) {
    if (m_queues.size() <= r.initiator) m_queues.resize(r.initiator + 1);
    Queue& q = m_queues[r.initiator];
    if (q.done.empty()) q.done.assign(m_d.queue_depth, kNever);
    Cycle earliest = Cycle(r.cycle);
    if (q.done[q.next] > earliest) {
        counts.queue_stall_cycles += uint64_t(q.done[q.next] - earliest);
        earliest = q.done[q.next];
    }
    DramAccess a;
    a.start = a.end = a.done = uint64_t(earliest);
    if (r.bytes) {
        const uint64_t first = r.address / m_burst_bytes, last = (r.address + r.bytes - 1) / m_burst_bytes;
        for (uint64_t burst = first; burst <= last; ++burst) {
            const Location at = locate(burst * m_burst_bytes);
            Plan p = plan(at, r.write, earliest);
            if (p.first() >= m_refresh_due) {
                const Cycle without = p.data;
                while (p.first() >= m_refresh_due) {
                    refresh_until(p.first(), counts);
                    p = plan(at, r.write, earliest);
                }
                counts.refresh_stall_cycles += uint64_t(std::max<Cycle>(0, p.data - without));
            }
            commit(at, r.write, p, counts);
            if (burst == first) a.start = uint64_t(p.data);
            a.turnaround_cycles += uint64_t(p.turnaround);
        }
        a.end = a.done = uint64_t(m_bus_free);
        a.bus_cycles = (last - first + 1) * uint64_t(m_burst_cycles);
    }
    q.done[q.next] = Cycle(a.done);
    q.next = (q.next + 1) % m_d.queue_depth;
    return a;
}

}  // namespace bvh::mem
