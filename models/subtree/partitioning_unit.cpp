#include "subtree/partitioning_unit.h"

#include <algorithm>

namespace bvh::hw {

PartitioningUnit::PartitioningUnit(const sc_core::sc_module_name& name, unsigned index, const SubtreeConfig& cfg,
                                   const sim::ClockDomain& clk, BufferPair& buffers)
    : sc_core::sc_module(name),
      m_index(index),
      m_cfg(cfg),
      m_clk(clk),
      m_buf(buffers),
      m_split_bins(buffers.capacity()) {
    SC_HAS_PROCESS(PartitioningUnit);
    if (m_cfg.fidelity == Fidelity::detailed) {
        SC_THREAD(run);
    } else {
        SC_METHOD(step);  // starts at once and waits for the first job, as the thread would
    }
}

void PartitioningUnit::work(uint64_t cycles) {
    m_stats.busy_cycles += cycles;
    m_clk.wait_cycles(cycles);
}

void PartitioningUnit::send(const PrimTok& t) {
    for (auto& out : out_prims) out->write(t);
}

void PartitioningUnit::step() {
    // Each case is one stretch of the thread's loop in run(); a wait ends the
    // activation with next_trigger and the next one resumes at the next case.
    for (;;) {
        switch (m_step) {
            case Step::idle: {
                if (!in_job->nb_read(m_job)) {
                    sc_core::next_trigger(in_job->data_written_event());
                    return;
                }
                if (m_stats.jobs) m_stats.wait_cycles += m_clk.now() - m_idle_from;
                ++m_stats.jobs;
                const unsigned sw = m_cfg.thread_switch_cycles;
                m_stats.switch_cycles += sw;
                const ThreadJob& job = *m_job.job;
                const uint32_t lo = job.lo[m_index], n = job.hi[m_index] - lo;
                m_done = PuDone{m_job.thread, static_cast<uint8_t>(m_index), 0};
                if (job.kind == JobKind::leaf) {
                    // The IDs go into a FIFO the tree writer reads: they leave
                    // after the switch, so the method waits it out first.
                    m_stats.ids_written += n;
                    m_ids_next = 0;
                    m_step = Step::ids;
                    if (sw) {
                        m_ids_from = m_clk.now() + sw;
                        sc_core::next_trigger(m_clk.cycles(sw));
                        return;
                    }
                    m_ids_from = m_clk.now();
                    break;
                }
                // Setup, rebin, partition: the buffer pair is this unit's alone
                // and the binning units take a run stamped with the cycle it
                // enters them, so the job is done now as it would be after the
                // switch, and one wait covers the switch and the job.
                const uint64_t at = m_clk.now() + sw;
                const uint64_t cycles = job.kind == JobKind::partition ? partition(m_job, &m_done.left_count, at)
                                                                       : stream(m_job, job.side, lo, n, at);
                if (job.kind != JobKind::partition) m_done.left_count = n;
                m_stats.busy_cycles += cycles;
                m_step = Step::finishing;
                if (sw + cycles) {
                    sc_core::next_trigger(m_clk.cycles(sw + cycles));
                    return;
                }
                break;
            }
            case Step::ids: {
                if (!write_ids_step()) return;  // waiting for room in the ID FIFO
                const ThreadJob& job = *m_job.job;
                const uint32_t n = job.hi[m_index] - job.lo[m_index];
                // The one-ID-per-cycle work overlaps the waits for a full output
                // FIFO, as at the detailed level, so the unit is done n cycles
                // after it began or when its last token got in, whichever is
                // later; not both one after the other (a 4096-primitive leaf took
                // 12 % too long).
                m_stats.busy_cycles += n;
                m_step = Step::finishing;
                if (m_ids_from + n > m_clk.now()) {
                    sc_core::next_trigger(m_clk.cycles(m_ids_from + n - m_clk.now()));
                    return;
                }
                break;
            }
            case Step::finishing: {
                if (!out_done->nb_write(m_done)) {
                    sc_core::next_trigger(out_done->data_read_event());
                    return;
                }
                m_idle_from = m_clk.now();
                m_step = Step::idle;
                break;
            }
        }
    }
}

bool PartitioningUnit::write_ids_step() {
    const ThreadJob& job = *m_job.job;
    const uint32_t lo = job.lo[m_index], n = job.hi[m_index] - lo;
    for (; m_ids_next < n; m_ids_next += IdTok::kIds) {
        // A token read from the buffer once, kept while the FIFO is full.
        if (!m_ids_held) {
            m_ids_tok = IdTok{job.node, std::min(IdTok::kIds, n - m_ids_next), {}, job.subtree};
            for (uint32_t k = 0; k < m_ids_tok.count; ++k)
                m_ids_tok.ids[k] = m_buf.read(job.side, lo + m_ids_next + k).id;
        }
        m_ids_held = !out_ids->nb_write(m_ids_tok);
        if (m_ids_held) {
            sc_core::next_trigger(out_ids->data_read_event());
            return false;
        }
    }
    return true;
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
                stream(j, job.side, lo, n, 0);
                done.left_count = n;
                break;
            case JobKind::partition: partition(j, &done.left_count, 0); break;
            case JobKind::leaf: write_ids(j); break;
        }
        out_done->write(done);
    }
}

uint64_t PartitioningUnit::stream(const PuJob& j, uint8_t side, uint32_t lo, uint32_t n, uint64_t at) {
    const uint32_t cap = m_buf.capacity();
    m_stats.prims_binned_only += n;
    if (m_cfg.fidelity == Fidelity::detailed) {
        for (uint32_t i = 0; i < n; ++i) {
            const core::PrimRef* p = &m_buf.read(side, lo + i);
            send(PrimTok{j.thread, false, {{p, 1, side * cap + lo + i}, {}}, j.job});
            work(1);
        }
        send(PrimTok{j.thread, true, {}, j.job});
        return 0;
    }
    const core::PrimRef* p = m_buf.read_run(side, lo, n);
    send(PrimTok{j.thread, true, {{p, n, side * cap + lo}, {}}, j.job, 0, at});
    return n;
}

uint64_t PartitioningUnit::partition(const PuJob& j, uint32_t* left_count, uint64_t at) {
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
        *left_count = lower - lo;
        return 0;
    }
    const uint32_t n = hi - lo;
    const core::PrimRef* in = m_buf.read_run(src, lo, n);
    core::PrimRef* out = m_buf.write_run(dst, lo, n);
    // goes_left for the whole run at once (bin_run: the same bins), then each
    // primitive to whichever register it goes to without a branch on the side.
    uint8_t* split_bins = m_split_bins.data();
    job.split.mapping.bin_run(job.split.axis, in, n, bins, split_bins);
    for (uint32_t i = 0; i < n; ++i) {
        const bool left = split_bins[i] < job.split.bin;
        const uint32_t at = left ? lower : upper - 1;
        lower += left;
        upper -= !left;
        out[at - lo] = in[i];
    }
    send(PrimTok{j.thread,
                 true,
                 {{lower > lo ? m_buf.at(dst, lo) : nullptr, lower - lo, dst * cap + lo},
                  {hi > upper ? m_buf.at(dst, upper) : nullptr, hi - upper, dst * cap + upper}},
                 j.job,
                 0,
                 at});
    *left_count = lower - lo;
    return hi - lo;
}

void PartitioningUnit::write_ids(const PuJob& j) {
    const ThreadJob& job = *j.job;
    const uint32_t lo = job.lo[m_index], n = job.hi[m_index] - lo;
    m_stats.ids_written += n;
    for (uint32_t i = 0; i < n; ++i) {
        out_ids->write(IdTok{job.node, 1, {m_buf.read(job.side, lo + i).id}, job.subtree});
        work(1);
    }
}

}  // namespace bvh::hw
