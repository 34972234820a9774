// Waveforms of a run (--vcd FILE, --vcd-window FROM:TO) as a Value Change
// Dump (IEEE 1364 §18; GTKWave and Surfer open it): each unit's busy signal,
// each FIFO's occupancy and each DRAM channel's data-bus busy, for a window of
// the builder's clock cycles.
//
// Written after the run from what the model records, not with sc_trace: the
// units carry their cycles in tokens (a binning unit or SAH calculator has no
// process of its own) and report a span of activity when it ends, so no
// SystemC signal holds a unit's busy state at simulated time, and signals
// driven for sc_trace would add processes and events to the schedule. The
// sources: the activity spans (sim/activity.h, as the Perfetto trace's), the
// FIFOs' own occupancy at each update (sim/fifo_probe.h, no process added),
// and the DRAM transactions' data cycles. Timescale 1 ps, exact.
#pragma once

#include "memory/transaction_record.h"
#include "process/atomic_file.h"
#include "sim/activity.h"
#include "sim/fifo_probe.h"

#include <cstdint>
#include <iosfwd>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace bvh::trace {

// The largest window, in cycles: 2^20 (2.1 ms at the standard 500 MHz). The
// file, and the changes held in memory until the run ends (about 16 bytes
// each), grow with the window's value changes: the cloth's first 2^20 cycles
// (81 signals) are 386234 changes, a 4.2 MB file, 4 bytes per cycle. A signal
// changes a few times per cycle at most, so even hundreds of FIFOs (S = 16,
// P = 16) stay within a few GB. Assumption: a window of a few milliseconds is
// what one looks at in a waveform viewer; longer is what activity.json is for.
constexpr uint64_t kMaxVcdWindowCycles = uint64_t(1) << 20;

struct VcdWindow {
    uint64_t from = 0, to = 100000;  // builder cycles, [from, to)
};
// "FROM:TO" in cycles; throws std::invalid_argument naming the window and the
// problem (not two whole numbers, FROM not below TO, longer than the limit).
VcdWindow parse_vcd_window(const std::string& text);

class VcdWriter : public mem::TransactionSink, public sim::ActivitySink, public sim::FifoObserver {
public:
    // Opens `path` (an AtomicFile: nothing is left unless finish() succeeds).
    VcdWriter(const std::string& path, VcdWindow window, double clock_ns, double dram_clock_ns, unsigned channels);
    ~VcdWriter() override;

    void record(const mem::TransactionRecord& r) override;
    void span(const std::string& unit, const char* what, uint64_t begin, uint64_t end) override;
    sim::FifoObserver* fifo_observer() override { return this; }
    void occupancy(const char* fifo, unsigned depth, const sc_core::sc_time& t, unsigned tokens) override;
    // Writes the file; throws std::runtime_error on a write error.
    void finish();

    struct Counts {
        unsigned units = 0, fifos = 0, channels = 0;
        uint64_t changes = 0;  // value changes written within the window
    };
    const Counts& counts() const { return m_counts; }
    const VcdWindow& window() const { return m_window; }
    bool written() const { return m_written; }

private:
    struct Signal {
        std::string scope, name;  // scope: dot-separated path
        unsigned width = 1;
        uint64_t initial = 0;                                // the value at the window's start
        std::vector<std::pair<uint64_t, uint64_t>> changes;  // (ps, value) in the window, time order
    };
    Signal& fifo(const std::string& name, unsigned depth);
    void add_busy(std::map<std::string, std::vector<std::pair<uint64_t, int>>>& edges, const std::string& key,
                  uint64_t begin_ps, uint64_t end_ps);
    // finish()'s steps: the signals (busy ones from their edges), the file's
    // scopes and variables (their ids returned), the values in time order.
    void add_busy_signals(std::vector<Signal>& signals,
                          const std::map<std::string, std::vector<std::pair<uint64_t, int>>>& edges, const char* top,
                          const char* var) const;
    std::vector<Signal> collect_signals();
    std::vector<std::string> write_definitions(std::ostream& out, const std::vector<Signal>& signals,
                                               const std::vector<std::size_t>& order,
                                               const std::vector<std::vector<std::string>>& paths) const;
    void write_values(std::ostream& out, const std::vector<Signal>& signals, const std::vector<std::size_t>& order,
                      const std::vector<std::string>& ids);

    std::string m_path;
    std::unique_ptr<process::AtomicFile> m_file;
    VcdWindow m_window;
    uint64_t m_clock_ps, m_dram_clock_ps, m_from_ps, m_to_ps;
    unsigned m_channels;
    // Busy edges (+1 at a span's start, -1 at its end) per unit and per channel.
    std::map<std::string, std::vector<std::pair<uint64_t, int>>> m_unit_edges, m_bus_edges;
    std::map<std::string, Signal> m_fifos;
    Counts m_counts;
    bool m_written = false;
};

// Both sinks of a run under --trace and --vcd: each event goes to each.
class SinkTee : public mem::TransactionSink, public sim::ActivitySink {
public:
    void add(mem::TransactionSink* t, sim::ActivitySink* a) {
        m_tx.push_back(t);
        m_act.push_back(a);
    }
    bool empty() const { return m_tx.empty(); }
    void record(const mem::TransactionRecord& r) override {
        for (auto* t : m_tx) t->record(r);
    }
    void span(const std::string& unit, const char* what, uint64_t begin, uint64_t end) override {
        for (auto* a : m_act) a->span(unit, what, begin, end);
    }
    void instant(const std::string& unit, const std::string& what, uint64_t cycle) override {
        for (auto* a : m_act) a->instant(unit, what, cycle);
    }
    sim::FifoObserver* fifo_observer() override {
        for (auto* a : m_act)
            if (sim::FifoObserver* o = a->fifo_observer()) return o;
        return nullptr;
    }

private:
    std::vector<mem::TransactionSink*> m_tx;
    std::vector<sim::ActivitySink*> m_act;
};

}  // namespace bvh::trace
