#include "upper/upper_partitioning_unit.h"

#include "memory/prim_record.h"
#include "sim/host_memory.h"

#include <algorithm>

namespace bvh::hw {

UpperPartitioningUnit::UpperPartitioningUnit(const sc_core::sc_module_name& name, unsigned pair, const HwConfig& cfg,
                                             const sim::ClockDomain& clk, std::size_t slots, unsigned initiator_a,
                                             unsigned initiator_b)
    : sc_core::sc_module(name),
      mem_a("mem_a", initiator_a),
      mem_b("mem_b", initiator_b),
      m_pair(pair),
      m_cfg(cfg),
      m_clk(clk),
      m_rec(cfg.prim_record_bytes),
      m_band(mem::sideband_bytes(cfg.prim_record_bytes)),
      m_per_burst(cfg.prims_per_burst()),
      m_detailed(cfg.subtree.fidelity == Fidelity::detailed),
      m_slots(slots),
      m_quantum(clk.cycles(cfg.quantum_cycles)) {
    // Reserved once: the tokens point into these, so they must never reallocate.
    m_left.reserve(slots);
    m_right.reserve(slots);
    sim::advise_huge_pages(m_left);  // megabytes filled once per build (sim/host_memory.h)
    sim::advise_huge_pages(m_right);
    m_burst.resize(std::size_t(m_per_burst) * m_rec);
    SC_HAS_PROCESS(UpperPartitioningUnit);
    SC_THREAD(run);
}

sc_core::sc_time UpperPartitioningUnit::offset(uint64_t cycle) const {
    const uint64_t now = m_clk.now();
    return cycle > now ? m_clk.cycles(cycle - now) : sc_core::SC_ZERO_TIME;
}

void UpperPartitioningUnit::sync(uint64_t cycle) {
    if (m_detailed) m_clk.wait_until(cycle);
}

void UpperPartitioningUnit::append(Records& r, const core::PrimRef& p) const {
    if (r.data.size() < std::size_t(r.count + 1) * m_rec) r.data.resize(std::size_t(r.count + 1) * m_rec);
    if (r.band.size() < std::size_t(r.count + 1) * m_band) r.band.resize(std::size_t(r.count + 1) * m_band);
    mem::encode_prim(p, r.data.data() + std::size_t(r.count) * m_rec, m_rec,
                     r.band.data() + std::size_t(r.count) * m_band);
    ++r.count;
}

uint64_t UpperPartitioningUnit::write_burst(uint8_t side, uint32_t first, const Records& recs, uint64_t at) {
    ++m_stats.write_bursts;
    // The write buffer holds `write_buffer_bursts` bursts (§3.2.4: writes are
    // buffered into bursts): with all of them still in flight the unit waits
    // for the oldest, and the next primitive with it.
    while (!m_writes.empty() && m_writes.front() <= at) m_writes.pop_front();
    if (m_writes.size() >= m_cfg.write_buffer_bursts) {
        const uint64_t free_at = m_writes.front();
        m_writes.pop_front();
        m_stats.write_stall_cycles += free_at - at;
        m_write_stall += free_at - at;
        m_hold = std::max(m_hold, free_at);
        at = free_at;
    }
    const sc_core::sc_time done = port(side).write(uint64_t(first) * m_rec, recs.data.data(), recs.count * m_rec,
                                                   offset(at), m_band ? recs.band.data() : nullptr);
    const uint64_t done_at = m_clk.now() + (done.value() + m_clk.period().value() - 1) / m_clk.period().value();
    m_writes.insert(std::upper_bound(m_writes.begin(), m_writes.end(), done_at), done_at);
    return done_at;
}

template <class Visit>
uint64_t UpperPartitioningUnit::stream(uint8_t side, uint32_t lo, uint32_t hi, uint64_t t0, Visit&& visit) {
    const uint32_t n = hi - lo, bursts = (n + m_per_burst - 1) / m_per_burst;
    const unsigned ahead = m_cfg.read_ahead_bursts;
    m_ready.assign(bursts, 0);
    m_done_at.assign(bursts, 0);
    std::vector<std::vector<uint8_t>> data(std::min<uint32_t>(bursts, ahead),
                                           std::vector<uint8_t>(std::size_t(m_per_burst) * m_rec));
    std::vector<std::vector<uint8_t>> band(data.size(), std::vector<uint8_t>(std::size_t(m_per_burst) * m_band));
    uint32_t issued = 0;
    uint64_t t = t0;
    for (uint32_t b = 0; b < bursts; ++b) {
        // A read is issued as soon as its slot in the read buffer is free.
        while (issued < bursts && issued < b + ahead) {
            const uint64_t at = issued < ahead ? t0 : m_done_at[issued - ahead];
            const uint32_t first = lo + issued * m_per_burst, count = std::min(m_per_burst, hi - first);
            sync(at);
            const sc_core::sc_time done =
                port(side).read(uint64_t(first) * m_rec, data[issued % ahead].data(), count * m_rec, offset(at),
                                m_band ? band[issued % ahead].data() : nullptr);
            m_ready[issued] = m_clk.now() + (done.value() + m_clk.period().value() - 1) / m_clk.period().value();
            ++m_stats.read_bursts;
            ++issued;
        }
        if (m_ready[b] > t) m_stats.dram_stall_cycles += m_ready[b] - t;
        t = std::max(t, m_ready[b]);
        const uint32_t first = lo + b * m_per_burst, count = std::min(m_per_burst, hi - first);
        const uint8_t* raw = data[b % ahead].data();
        const uint8_t* raw_band = band[b % ahead].data();
        for (uint32_t k = 0; k < count; ++k) {
            sync(t);
            visit(mem::decode_prim(raw + std::size_t(k) * m_rec, m_rec, raw_band + std::size_t(k) * m_band), t);
            ++t;                         // one primitive per cycle
            if (m_hold > t) t = m_hold;  // its write buffer was full
        }
        m_done_at[b] = t;
        // Transaction level: keep within one quantum of simulation time.
        if (!m_detailed && t > m_clk.now()) m_quantum.set_and_sync(m_clk.cycles(t - m_clk.now()));
    }
    m_stats.prims += n;
    m_stats.busy_cycles += n;
    return t;
}

void UpperPartitioningUnit::run() {
    for (;;) {
        const UpperJob uj = in_job.read();
        const ThreadJob& job = *uj.job;
        ++m_stats.jobs;
        const Share share{job.lo[m_pair], job.hi[m_pair], m_clk.now() + m_cfg.subtree.thread_switch_cycles};
        m_left.clear();
        m_right.clear();
        PuDone done{0, static_cast<uint8_t>(m_pair), 0, 0};
        const uint64_t stalls_before = m_stats.dram_stall_cycles;
        m_write_stall = 0;
        uint64_t end = share.t0, writes_done = share.t0;
        const Work work = uj.handoff ? Work::handoff : static_cast<Work>(job.kind);
        switch (work) {
            case Work::setup:
            case Work::rebin:
                end = bin_only(job, share);
                done.left_count = share.hi - share.lo;
                break;
            case Work::partition: end = partition(job, share, writes_done, done.left_count); break;
            case Work::handoff: end = hand_off(uj, share); break;
            case Work::leaf: end = write_ids(job, share); break;
        }
        // The node is done when its last primitive is processed and written back.
        m_clk.wait_until(std::max(end, writes_done));
        if (m_activity) {
            static const char* const kNames[] = {"setup", "partition", "rebin", "leaf", "handoff"};
            m_activity->span(name(), kNames[int(work)], share.t0 - m_cfg.subtree.thread_switch_cycles, m_clk.now());
        }
        done.dram_stall = static_cast<uint32_t>(m_stats.dram_stall_cycles - stalls_before);
        done.dram_write_stall = static_cast<uint32_t>(m_write_stall);
        out_done->write(done);
    }
}

void UpperPartitioningUnit::keep(std::vector<core::PrimRef>& side, const core::PrimRef& p) {
    // Tokens point into these vectors, reserved once for `m_slots`: a push past
    // that would move them under the tokens in flight (and the right side's
    // slots start at m_slots).
    if (side.size() >= m_slots) {
        SC_REPORT_ERROR("bvh/upper", (std::string(name()) + ": a node's share holds more than the unit's " +
                                      std::to_string(m_slots) + " primitive slots")
                                         .c_str());
        return;  // when reports do not throw: the primitive is dropped, never a reallocation
    }
    side.push_back(p);
}

void UpperPartitioningUnit::send(const PrimTok& tok) {
    for (auto& out : out_prims) out->write(tok);
}

uint64_t UpperPartitioningUnit::bin_only(const ThreadJob& job, const Share& sh) {
    const uint64_t end = stream(job.side, sh.lo, sh.hi, sh.t0, [&](const core::PrimRef& p, uint64_t) {
        keep(m_left, p);
        if (m_detailed) send(PrimTok{0, false, {{&m_left.back(), 1, uint32_t(m_left.size() - 1)}, {}}, &job, 0});
    });
    if (m_detailed)
        send(PrimTok{0, true, {}, &job, 0});
    else
        send(PrimTok{0, true, {{m_left.data(), uint32_t(m_left.size()), 0}, {}}, &job, end});
    return end;
}

uint64_t UpperPartitioningUnit::partition(const ThreadJob& job, const Share& sh, uint64_t& writes_done,
                                          uint32_t& left_count) {
    const unsigned bins = m_cfg.subtree.build.bins;
    const std::size_t cap = m_slots;
    // Write buffers: the left one fills upwards from the lower register,
    // the right one downwards from the upper register.
    const uint8_t dst = 1 - job.side;
    uint32_t lower = sh.lo, upper = sh.hi;
    Records lbuf, ordered;
    uint32_t lbuf_first = sh.lo;
    auto flush_left = [&](uint64_t at) {
        if (!lbuf.count) return;
        writes_done = std::max(writes_done, write_burst(dst, lbuf_first, lbuf, at));
        lbuf_first += lbuf.count;
        lbuf.clear();
    };
    std::vector<core::PrimRef> rprims;  // the right burst, from the top down
    auto flush_right = [&](uint64_t at) {
        if (rprims.empty()) return;
        // The burst is the range below the last flush, in address order.
        ordered.clear();
        for (auto it = rprims.rbegin(); it != rprims.rend(); ++it) append(ordered, *it);
        writes_done = std::max(writes_done, write_burst(dst, upper, ordered, at));
        rprims.clear();
    };
    const uint64_t end = stream(job.side, sh.lo, sh.hi, sh.t0, [&](const core::PrimRef& p, uint64_t t) {
        const bool left = job.split.goes_left(p, bins);
        if (left)
            append(lbuf, p);
        else
            rprims.push_back(p);
        if (left) {
            ++lower;
            keep(m_left, p);
        } else {
            --upper;
            keep(m_right, p);
        }
        if (m_detailed) {
            PrimTok tok{0, false, {}, &job, 0};
            tok.run[!left] = left ? PrimRun{&m_left.back(), 1, uint32_t(m_left.size() - 1)}
                                  : PrimRun{&m_right.back(), 1, uint32_t(cap + m_right.size() - 1)};
            send(tok);
        }
        if (lbuf.count == m_per_burst) flush_left(t + 1);
        if (rprims.size() == m_per_burst) flush_right(t + 1);
    });
    flush_left(end);
    flush_right(end);
    if (m_detailed)
        send(PrimTok{0, true, {}, &job, 0});
    else
        send(PrimTok{
            0,
            true,
            {{m_left.data(), uint32_t(m_left.size()), 0}, {m_right.data(), uint32_t(m_right.size()), uint32_t(cap)}},
            &job,
            end});
    left_count = lower - sh.lo;
    return end;
}

uint64_t UpperPartitioningUnit::hand_off(const UpperJob& uj, const Share& sh) {
    const ThreadJob& job = *uj.job;
    auto run = std::make_shared<std::vector<core::PrimRef>>();
    run->reserve(sh.hi - sh.lo);
    std::size_t sent = 0;
    uint64_t first = 0;  // cycle the current run's first primitive was streamed
    const uint64_t end = stream(job.side, sh.lo, sh.hi, sh.t0, [&](const core::PrimRef& p, uint64_t t) {
        if (run->size() == sent) first = t;
        run->push_back(p);
        // Detailed level: a run per burst as it arrives; transaction level: one run.
        if (m_detailed && (run->size() - sent == m_per_burst)) {
            out_handoff->write(HandoffRun{uj.builder, LoadRun{run, sent, run->size(), false, job.node, 0, first}});
            sent = run->size();
        }
    });
    if (run->size() > sent)
        out_handoff->write(HandoffRun{uj.builder, LoadRun{run, sent, run->size(), false, job.node, end, first}});
    out_handoff->write(HandoffRun{uj.builder, LoadRun{nullptr, 0, 0, true, job.node, end}});
    return end;
}

uint64_t UpperPartitioningUnit::write_ids(const ThreadJob& job, const Share& sh) {
    IdTok tok{job.node, 0, {}};
    const uint64_t end = stream(job.side, sh.lo, sh.hi, sh.t0, [&](const core::PrimRef& p, uint64_t) {
        tok.ids[tok.count++] = p.id;
        if (tok.count == IdTok::kIds) {
            out_ids->write(tok);
            tok.count = 0;
        }
    });
    if (tok.count) out_ids->write(tok);
    return end;
}

}  // namespace bvh::hw
