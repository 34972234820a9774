#include "trace/trace_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace bvh::trace {

namespace fs = std::filesystem;

namespace {
// Trace-event processes: the builder's units and the platform's initiators on
// one, the channels' bandwidth counters on the other.
constexpr int kUnitsPid = 1, kChannelsPid = 2;

// `value` / 10^digits as a decimal with exactly `digits` decimals.
std::string fixed_point(uint64_t value, unsigned digits) {
    uint64_t unit = 1;
    for (unsigned i = 0; i < digits; ++i) unit *= 10;
    const std::string frac = std::to_string(value % unit);
    return std::to_string(value / unit) + "." + std::string(digits - frac.size(), '0') + frac;
}

std::string json_string(const std::string& s) {
    std::string o = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') o += '\\';
        o += c;
    }
    return o + "\"";
}
}  // namespace

TraceWriter::TraceWriter(const std::string& dir, std::vector<std::string> initiators, unsigned channels,
                         double clock_ns, uint64_t window_cycles, double dram_clock_ns)
    : m_dir(dir),
      m_initiators(std::move(initiators)),
      m_channels(channels),
      m_clock_ns(clock_ns),
      m_dram_clock_ns(dram_clock_ns > 0 ? dram_clock_ns : clock_ns),
      m_window(window_cycles ? window_cycles : 1) {
    std::error_code ec;
    fs::create_directories(m_dir, ec);
    if (ec || !fs::is_directory(m_dir)) throw std::runtime_error(m_dir + ": cannot create the trace folder");
    m_csv_file = std::make_unique<process::AtomicFile>(path("transactions.csv"));
    m_json_file = std::make_unique<process::AtomicFile>(path("activity.json"));
    m_bandwidth_file = std::make_unique<process::AtomicFile>(path("bandwidth.csv"));
    m_csv = &m_csv_file->stream();
    m_json = &m_json_file->stream();
    *m_csv << "request_cycle,start_cycle,end_cycle,start_ns,channel,initiator,op,address,bytes\n";
    *m_json << "{\"displayTimeUnit\": \"ns\", \"traceEvents\": [\n";
    *m_json << "{\"name\": \"process_name\", \"ph\": \"M\", \"pid\": " << kUnitsPid
            << ", \"args\": {\"name\": \"builder and platform units\"}},\n";
    *m_json << "{\"name\": \"process_name\", \"ph\": \"M\", \"pid\": " << kChannelsPid
            << ", \"args\": {\"name\": \"DRAM channels\"}}";
    m_first_event = false;
    // The DRAM simulators' request traces, one of each per channel.
    const double dram_ns = m_dram_clock_ns;
    std::ostringstream mhz;
    mhz << 1e3 / dram_ns;
    for (unsigned c = 0; c < m_channels; ++c) {
        const std::string n = std::to_string(c);
        m_stl_files.push_back(std::make_unique<process::AtomicFile>(path(("dram_channel_" + n + ".stl").c_str())));
        m_ramulator_files.push_back(
            std::make_unique<process::AtomicFile>(path(("ramulator_channel_" + n + ".trace").c_str())));
        m_stl_files.back()->stream()
            << "# bvhsim DRAM channel " << n << ": every request of transactions.csv on this channel, in the order\n"
            << "# the channel served them (DRAMSys absolute STL trace: cycle: (bytes) read|write 0xaddress).\n"
            << "# Times are cycles of the DRAM clock, period " << dram_ns << " ns (" << mhz.str()
            << " MHz): replay with \"clkMhz\": " << mhz.str() << ".\n"
            << "# Addresses are channel-local bytes; lengths are the requests' bytes (DRAMSys needs a length\n"
            << "# converter for those that are not one burst).\n";
    }
}

// Times are printed from whole picoseconds (SystemC's default time resolution,
// so a clock period is whole picoseconds): two events a cycle apart never share
// a timestamp and the spans nest as simulated, however long the run.
// The units' spans are cycles of the builder's clock; the DRAM records (and so
// the bandwidth windows) cycles of the DRAM clock.
uint64_t TraceWriter::picos(uint64_t cycles, bool dram) const {
    return cycles * static_cast<uint64_t>(std::llround((dram ? m_dram_clock_ns : m_clock_ns) * 1e3));
}

// Trace-event times are microseconds.
std::string TraceWriter::micros(uint64_t cycles, bool dram) const { return fixed_point(picos(cycles, dram), 6); }

std::string TraceWriter::nanos(uint64_t cycles, bool dram) const { return fixed_point(picos(cycles, dram), 3); }

void TraceWriter::event_separator() {
    *m_json << (m_first_event ? "" : ",\n");
    m_first_event = false;
}

TraceWriter::~TraceWriter() = default;  // uncommitted files remove themselves

std::string TraceWriter::path(const char* name) const { return (fs::path(m_dir) / name).string(); }

void TraceWriter::record(const mem::TransactionRecord& r) {
    ++m_count;
    const std::string& who = r.initiator < m_initiators.size() ? m_initiators[r.initiator] : "?";
    *m_csv << r.request_cycle << ',' << r.start_cycle << ',' << r.end_cycle << ',' << nanos(r.start_cycle, true) << ','
           << r.channel << ',' << who << ',' << (r.write ? 'W' : 'R') << ",0x" << std::hex << r.address << std::dec
           << ',' << r.bytes << '\n';
    if (r.channel < m_channels) {
        m_stl_files[r.channel]->stream() << r.request_cycle << ": (" << r.bytes << ") " << (r.write ? "write" : "read")
                                         << " 0x" << std::hex << r.address << std::dec << '\n';
        m_ramulator_files[r.channel]->stream()
            << (r.write ? "ST" : "LD") << " 0x" << std::hex << r.address << std::dec << '\n';
    }
    // Spread the bytes over the data cycles they occupy, window by window.
    const uint64_t cycles = r.end_cycle > r.start_cycle ? r.end_cycle - r.start_cycle : 1;
    uint64_t left = r.bytes;
    for (uint64_t c = r.start_cycle; left;) {
        const uint64_t w = c / m_window, w_end = (w + 1) * m_window;
        const uint64_t in_window = std::min(w_end, r.start_cycle + cycles) - c;
        const uint64_t share = c + in_window >= r.start_cycle + cycles ? left : r.bytes * in_window / cycles;
        auto& v = m_windows[w];
        if (v.empty()) v.resize(m_channels, {0, 0});
        if (r.channel < m_channels) v[r.channel][r.write] += share;
        left -= share;
        c += in_window;
    }
}

unsigned TraceWriter::tid_of(const std::string& unit) {
    auto it = m_tids.find(unit);
    if (it != m_tids.end()) return it->second;
    const unsigned tid = static_cast<unsigned>(m_tids.size()) + 1;
    m_tids[unit] = tid;
    event_separator();
    *m_json << "{\"name\": \"thread_name\", \"ph\": \"M\", \"pid\": " << kUnitsPid << ", \"tid\": " << tid
            << ", \"args\": {\"name\": " << json_string(unit) << "}}";
    return tid;
}

void TraceWriter::span(const std::string& unit, const char* what, uint64_t begin, uint64_t end) {
    // platform_top.cpp's span of each frame's build (START to the interrupt).
    if (unit == "host" && std::string(what) == "build") m_builds.emplace_back(picos(begin), picos(end));
    const unsigned tid = tid_of(unit);
    event_separator();
    *m_json << "{\"name\": " << json_string(what) << ", \"ph\": \"X\", \"pid\": " << kUnitsPid << ", \"tid\": " << tid
            << ", \"ts\": " << micros(begin) << ", \"dur\": " << micros(end - begin) << "}";
}

void TraceWriter::instant(const std::string& unit, const std::string& what, uint64_t cycle) {
    const unsigned tid = tid_of(unit);
    event_separator();
    *m_json << "{\"name\": " << json_string(what) << ", \"ph\": \"i\", \"s\": \"p\", \"pid\": " << kUnitsPid
            << ", \"tid\": " << tid << ", \"ts\": " << micros(cycle) << "}";
}

double TraceWriter::build_overlap(uint64_t from_ps, uint64_t to_ps) const {
    uint64_t in = 0;
    for (const auto& [b, e] : m_builds) {
        const uint64_t lo = std::max(b, from_ps), hi = std::min(e, to_ps);
        if (hi > lo) in += hi - lo;
    }
    return to_ps > from_ps ? std::min(1.0, double(in) / double(to_ps - from_ps)) : 0.0;
}

void TraceWriter::finish() {
    std::ostream& bw = m_bandwidth_file->stream();
    bw << "window_start_cycle,window_start_ns,channel,read_bytes,write_bytes,read_GBps,write_GBps"
       << (m_has_power ? ",dram_power_W,logic_power_W" : "") << '\n';
    const double seconds = double(m_window) * m_dram_clock_ns * 1e-9;
    for (const auto& [w, v] : m_windows)
        for (unsigned c = 0; c < m_channels; ++c) {
            bw << w * m_window << ',' << nanos(w * m_window, true) << ',' << c << ',' << v[c][0] << ',' << v[c][1]
               << ',' << double(v[c][0]) / seconds * 1e-9 << ',' << double(v[c][1]) / seconds * 1e-9;
            if (m_has_power) {
                const PowerRates& p = m_power;
                const double dram_nj = double(v[c][0]) * p.read_nj_per_byte + double(v[c][1]) * p.write_nj_per_byte +
                                       double(v[c][0] + v[c][1]) * p.activate_nj_per_byte;
                const double in_build = build_overlap(picos(w * m_window, true), picos((w + 1) * m_window, true));
                const auto precision = bw.precision(9);  // W to the nW
                bw << ',' << dram_nj * 1e-9 / seconds + p.channel_standby_w << ','
                   << p.logic_leakage_w + in_build * p.logic_build_w;
                bw.precision(precision);
            }
            bw << '\n';
            // Counter track per channel in the activity trace.
            event_separator();
            *m_json << "{\"name\": \"dram_" << c << " GB/s\", \"ph\": \"C\", \"pid\": " << kChannelsPid << ", "
                    << "\"ts\": " << micros(w * m_window, true)
                    << ", \"args\": {\"read\": " << double(v[c][0]) / seconds * 1e-9
                    << ", \"write\": " << double(v[c][1]) / seconds * 1e-9 << "}}";
        }
    *m_json << "\n]}\n";
    // All or none: check every stream before the first rename.
    std::vector<std::ostream*> streams{m_csv, m_json, &bw};
    for (auto* files : {&m_stl_files, &m_ramulator_files})
        for (auto& f : *files) streams.push_back(&f->stream());
    for (std::ostream* o : streams)
        if (!o->flush()) throw std::runtime_error(m_dir + ": writing the trace failed");
    m_csv_file->commit();
    m_json_file->commit();
    m_bandwidth_file->commit();
    for (auto* files : {&m_stl_files, &m_ramulator_files})
        for (auto& f : *files) f->commit();
}

}  // namespace bvh::trace
