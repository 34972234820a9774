// Bandwidth trace dumps (DESIGN.md "Outputs"), written into one folder:
//   transactions.csv  every DRAM transaction, streamed to disk as it happens
//   bandwidth.csv     bytes and GB/s per channel per window of `window` cycles;
//                     with set_power(), each channel's DRAM power and the
//                     builder logic's power in the window (PowerRates)
//   activity.json     Chrome/Perfetto trace events: unit activity spans, instant
//                     events (START, the interrupt, per frame), the bandwidth of
//                     each channel as counter tracks; named processes and
//                     threads; timestamps exact to the picosecond
//   dram_channel_C.stl        per channel C, every request of transactions.csv in
//                             DRAMSys's trace-player format ("CYCLE: (BYTES) read|write
//                             0xADDRESS", absolute STL; '#' comment header with the clock)
//   ramulator_channel_C.trace per channel C, the same requests in Ramulator 2's
//                             LoadStoreTrace format ("LD|ST 0xADDRESS"; no times, sizes
//                             or comments in that format: one request per line, in order)
// Both hold the requests in the order the channel served them (the order of
// transactions.csv), at the cycle each was requested, in DRAM clock cycles.
// Files are written as process::AtomicFile (temporary names renamed by finish());
// a run that fails, never calls finish or is killed by SIGTERM/SIGINT leaves
// nothing behind.
#pragma once

#include "memory/transaction_record.h"
#include "process/atomic_file.h"
#include "sim/activity.h"

#include <array>
#include <cstdint>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace bvh::trace {

// What a window's power is made of (report/cost_report.h power_rates() fills
// it from the cost model). A channel's DRAM power: its bytes at the TN-41-01
// burst energies, one activate per row's worth of bytes (the builder streams;
// cost/dram_energy.h's estimate rule), and its standby and refresh all the
// time (every channel, as the default --dram-channels all prices them). The
// logic's: leakage all the time, and the build's FP and buffer energy spread
// evenly over each build (START to the interrupt): the cost model counts the
// units' operations per build, not per cycle (a binning unit or SAH
// calculator carries its cycles in tokens), so a window inside a build gets
// the build's average dynamic power, in proportion to its overlap.
struct PowerRates {
    double read_nj_per_byte = 0.0, write_nj_per_byte = 0.0, activate_nj_per_byte = 0.0;
    double channel_standby_w = 0.0;  // background and refresh, per channel
    double logic_leakage_w = 0.0, logic_build_w = 0.0;
};

class TraceWriter : public mem::TransactionSink, public sim::ActivitySink {
public:
    // Throws std::runtime_error naming the folder when it cannot be written.
    // dram_clock_ns: the DRAM channels' clock, whose cycles the records carry
    // (0: clock_ns); the .stl headers and replay clock state it.
    TraceWriter(const std::string& dir, std::vector<std::string> initiators, unsigned channels, double clock_ns,
                uint64_t window_cycles, double dram_clock_ns = 0);
    ~TraceWriter() override;

    void record(const mem::TransactionRecord& r) override;
    void span(const std::string& unit, const char* what, uint64_t begin, uint64_t end) override;
    void instant(const std::string& unit, const std::string& what, uint64_t cycle) override;
    // Adds the power columns to bandwidth.csv (dram_power_W, logic_power_W).
    void set_power(const PowerRates& p) { m_power = p, m_has_power = true; }
    void finish();  // throws std::runtime_error on a write error

    uint64_t transactions() const { return m_count; }
    // Bytes per (window, channel): [0] read, [1] written.
    const std::map<uint64_t, std::vector<std::array<uint64_t, 2>>>& windows() const { return m_windows; }

private:
    std::string path(const char* name) const;
    unsigned tid_of(const std::string& unit);
    // dram: cycles of the DRAM clock (the records, the bandwidth windows), else the builder's.
    uint64_t picos(uint64_t cycles, bool dram = false) const;
    std::string micros(uint64_t cycles, bool dram = false) const;  // a trace-event time, exact
    std::string nanos(uint64_t cycles, bool dram = false) const;   // the CSV files' times, exact
    void event_separator();

    std::string m_dir;
    std::vector<std::string> m_initiators;
    unsigned m_channels;
    double m_clock_ns, m_dram_clock_ns;
    uint64_t m_window;
    std::unique_ptr<process::AtomicFile> m_csv_file, m_json_file, m_bandwidth_file;
    std::vector<std::unique_ptr<process::AtomicFile>> m_stl_files, m_ramulator_files;  // one each per channel
    std::ostream *m_csv = nullptr, *m_json = nullptr;
    bool m_first_event = true;
    uint64_t m_count = 0;
    std::map<uint64_t, std::vector<std::array<uint64_t, 2>>> m_windows;
    std::map<std::string, unsigned> m_tids;
    PowerRates m_power;
    bool m_has_power = false;
    std::vector<std::pair<uint64_t, uint64_t>> m_builds;           // the host's build spans, in picoseconds
    double build_overlap(uint64_t from_ps, uint64_t to_ps) const;  // the fraction inside a build
};

}  // namespace bvh::trace
