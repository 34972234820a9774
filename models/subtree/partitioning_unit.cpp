#include "subtree/partitioning_unit.h"

#include <algorithm>

namespace bvh::hw {

PartitioningUnit::PartitioningUnit(const sc_core::sc_module_name& name, unsigned index,
                                   const SubtreeConfig& cfg, const sim::ClockDomain& clk,
                                   BufferPair& buffers)
    : sc_core::sc_module(name), m_index(index), m_cfg(cfg), m_clk(clk), m_buf(buffers) {
    SC_HAS_PROCESS(PartitioningUnit);
    SC_THREAD(run);
}

void PartitioningUnit::work(uint64_t cycles) {
    m_stats.busy_cycles += cycles;
    m_clk.wait_cycles(cycles);
}

void PartitioningUnit::send(const PrimTok& t) {
    for (auto& out : out_prims) out->write(t);
}

void PartitioningUnit::run() {
    for (;;) {
        const uint64_t idle_from = m_clk.now();
        const PuJob j = in_job.read();
        if (m_stats.jobs) m_stats.wait_cycles += m_clk.now() - idle_from;
        ++m_stats.jobs;
        // Switch to the thread's context (its address registers). The buffer's
        // read latency is pipelined away: it delays the data (binning_unit.cpp
        // adds it), not the one-word-per-cycle stream.
        m_stats.switch_cycles += m_cfg.thread_switch_cycles;
        m_clk.wait_cycles(m_cfg.thread_switch_cycles);
        const ThreadJob& job = *j.job;
        const uint32_t lo = job.lo[m_index], n = job.hi[m_index] - lo;
        PuDone done{j.thread, static_cast<uint8_t>(m_index), 0};
        switch (job.kind) {
            case JobKind::setup:
            case JobKind::rebin:
                stream(j, job.side, lo, n);
                done.left_count = n;
                break;
            case JobKind::partition:
                done.left_count = partition(j);
                break;
            case JobKind::leaf:
                write_ids(j);
                break;
        }
        out_done->write(done);
    }
}

void PartitioningUnit::stream(const PuJob& j, uint8_t side, uint32_t lo, uint32_t n) {
    const uint32_t cap = m_buf.capacity();
    m_stats.prims_binned_only += n;
    if (m_cfg.fidelity == Fidelity::detailed) {
        for (uint32_t i = 0; i < n; ++i) {
            const core::PrimRef* p = &m_buf.read(side, lo + i);
            send(PrimTok{j.thread, false, {{p, 1, side * cap + lo + i}, {}}, j.job});
            work(1);
        }
        send(PrimTok{j.thread, true, {}, j.job});
    } else {
        const core::PrimRef* p = m_buf.read_run(side, lo, n);
        send(PrimTok{j.thread, true, {{p, n, side * cap + lo}, {}}, j.job});
        work(n);
    }
}

uint32_t PartitioningUnit::partition(const PuJob& j) {
    const ThreadJob& job = *j.job;
    const unsigned src = job.side, dst = 1 - job.side, bins = m_cfg.build.bins;
    const uint32_t cap = m_buf.capacity();
    const uint32_t lo = job.lo[m_index], hi = job.hi[m_index];
    uint32_t lower = lo, upper = hi;  // the two address registers
    m_stats.prims_partitioned += hi - lo;
    if (m_cfg.fidelity == Fidelity::detailed) {
        for (uint32_t i = lo; i < hi; ++i) {
            const core::PrimRef p = m_buf.read(src, i);
            const bool left = job.split.goes_left(p, bins);
            const uint32_t addr = left ? lower++ : --upper;
            m_buf.write(dst, addr, p);
            PrimTok t{j.thread, false, {}, j.job};
            t.run[!left] = PrimRun{m_buf.at(dst, addr), 1, dst * cap + addr};
            send(t);
            work(1);
        }
        send(PrimTok{j.thread, true, {}, j.job});
    } else {
        const core::PrimRef* in = m_buf.read_run(src, lo, hi - lo);
        core::PrimRef* out = m_buf.write_run(dst, lo, hi - lo);
        for (uint32_t i = 0; i < hi - lo; ++i) {
            const bool left = job.split.goes_left(in[i], bins);
            out[(left ? lower++ : --upper) - lo] = in[i];
        }
        send(PrimTok{j.thread, true, {{lower > lo ? m_buf.at(dst, lo) : nullptr, lower - lo, dst * cap + lo},
                                      {hi > upper ? m_buf.at(dst, upper) : nullptr, hi - upper, dst * cap + upper}},
                     j.job});
        work(hi - lo);
    }
    return lower - lo;
}

void PartitioningUnit::write_ids(const PuJob& j) {
    const ThreadJob& job = *j.job;
    const uint32_t lo = job.lo[m_index], n = job.hi[m_index] - lo;
    m_stats.ids_written += n;
    const uint32_t per_token = m_cfg.fidelity == Fidelity::detailed ? 1 : IdTok::kIds;
    const uint64_t from = m_clk.now();
    for (uint32_t i = 0; i < n; i += per_token) {
        IdTok t{job.node, std::min(per_token, n - i), {}, job.subtree};
        for (uint32_t k = 0; k < t.count; ++k) t.ids[k] = m_buf.read(job.side, lo + i + k).id;
        out_ids->write(t);
        if (m_cfg.fidelity == Fidelity::detailed) work(1);
    }
    // Transaction level: the one-ID-per-cycle work overlaps the waits for a
    // full output FIFO, as at the detailed level, so the unit is done n cycles
    // after it began or when its last token got in, whichever is later; not
    // both one after the other (a 4096-primitive leaf took 12 % too long).
    if (m_cfg.fidelity == Fidelity::transaction) {
        m_stats.busy_cycles += n;
        m_clk.wait_until(from + n);
    }
}

}  // namespace bvh::hw
