#include "trace/vcd_writer.h"

#include <algorithm>
#include <cmath>
#include <ostream>
#include <stdexcept>
#include <tuple>

namespace bvh::trace {

namespace {

uint64_t to_ps(double ns) { return static_cast<uint64_t>(std::llround(ns * 1e3)); }

bool whole_number(const std::string& s, uint64_t& out) {
    if (s.empty() || s.size() > 19 || s.find_first_not_of("0123456789") != std::string::npos) return false;
    out = std::stoull(s);
    return true;
}

// VCD identifiers: printable ASCII from '!' to '~', shortest first.
std::string vcd_id(std::size_t n) {
    std::string s;
    do {
        s += static_cast<char>('!' + n % 94);
        n /= 94;
    } while (n);
    return s;
}

unsigned bits_for(uint64_t v) {
    unsigned b = 1;
    while (b < 64 && (v >> b)) ++b;
    return b;
}

std::string binary(uint64_t v, unsigned width) {
    std::string s;
    for (unsigned i = width; i-- > 0;) s += ((v >> i) & 1) ? '1' : '0';
    const auto first = s.find('1');
    return first == std::string::npos ? "0" : s.substr(first);
}

std::vector<std::string> split(const std::string& path) {
    std::vector<std::string> out;
    std::string cur;
    for (char c : path) {
        if (c == '.') {
            out.push_back(cur);
            cur.clear();
        } else {
            cur += (c == ' ' ? '_' : c);  // a VCD name has no spaces
        }
    }
    out.push_back(cur);
    return out;
}

}  // namespace

VcdWindow parse_vcd_window(const std::string& text) {
    const auto colon = text.find(':');
    VcdWindow w;
    const std::string shown = "--vcd-window " + text;
    if (colon == std::string::npos || !whole_number(text.substr(0, colon), w.from) ||
        !whole_number(text.substr(colon + 1), w.to))
        throw std::invalid_argument(shown + ": expected FROM:TO, two whole numbers of cycles (e.g. 0:20000)");
    if (w.from >= w.to) throw std::invalid_argument(shown + ": FROM must be below TO");
    if (w.to - w.from > kMaxVcdWindowCycles)
        throw std::invalid_argument(
            shown + ": a window of " + std::to_string(w.to - w.from) + " cycles, more than the limit of " +
            std::to_string(kMaxVcdWindowCycles) +
            " cycles (2^20: the file grows with the window; activity.json covers the whole run)");
    return w;
}

VcdWriter::VcdWriter(const std::string& path, VcdWindow window, double clock_ns, double dram_clock_ns,
                     unsigned channels)
    : m_path(path),
      m_file(std::make_unique<process::AtomicFile>(path)),
      m_window(window),
      m_clock_ps(to_ps(clock_ns)),
      m_dram_clock_ps(to_ps(dram_clock_ns > 0 ? dram_clock_ns : clock_ns)),
      m_from_ps(window.from * m_clock_ps),
      m_to_ps(window.to * m_clock_ps),
      m_channels(channels) {
    for (unsigned c = 0; c < channels; ++c) m_bus_edges["channel_" + std::to_string(c)];
}

VcdWriter::~VcdWriter() = default;  // an uncommitted file removes itself

// Edges clipped to the window; the key is registered even when none falls in it.
void VcdWriter::add_busy(std::map<std::string, std::vector<std::pair<uint64_t, int>>>& edges, const std::string& key,
                         uint64_t begin_ps, uint64_t end_ps) {
    auto& e = edges[key];
    const uint64_t b = std::max(begin_ps, m_from_ps), en = std::min(end_ps, m_to_ps);
    if (b >= en) return;
    e.emplace_back(b, +1);
    e.emplace_back(en, -1);
}

void VcdWriter::record(const mem::TransactionRecord& r) {
    if (r.channel >= m_channels) return;
    const uint64_t end = r.end_cycle > r.start_cycle ? r.end_cycle : r.start_cycle + 1;
    add_busy(m_bus_edges, "channel_" + std::to_string(r.channel), r.start_cycle * m_dram_clock_ps,
             end * m_dram_clock_ps);
}

void VcdWriter::span(const std::string& unit, const char*, uint64_t begin, uint64_t end) {
    add_busy(m_unit_edges, unit, begin * m_clock_ps, end * m_clock_ps);
}

VcdWriter::Signal& VcdWriter::fifo(const std::string& name, unsigned depth) {
    auto it = m_fifos.find(name);
    if (it != m_fifos.end()) return it->second;
    Signal& s = m_fifos[name];
    const auto dot = name.rfind('.');
    s.scope = dot == std::string::npos ? "" : name.substr(0, dot);
    s.name = dot == std::string::npos ? name : name.substr(dot + 1);
    s.width = bits_for(depth);
    return s;
}

void VcdWriter::occupancy(const char* name, unsigned depth, const sc_core::sc_time& t, unsigned tokens) {
    const uint64_t ps =
        t.value() * static_cast<uint64_t>(std::llround(sc_core::sc_get_time_resolution().to_seconds() * 1e12));
    Signal& s = fifo(name, depth);
    if (ps < m_from_ps) {
        s.initial = tokens;
    } else if (ps < m_to_ps) {
        if (!s.changes.empty() && s.changes.back().first == ps)
            s.changes.back().second = tokens;  // the last update of a time step holds
        else
            s.changes.emplace_back(ps, tokens);
    }
}

void VcdWriter::add_busy_signals(std::vector<Signal>& signals,
                                 const std::map<std::string, std::vector<std::pair<uint64_t, int>>>& edges,
                                 const char* top, const char* var) const {
    for (const auto& [key, e] : edges) {
        Signal s;
        s.scope = std::string(top) + "." + key;
        s.name = var;
        std::vector<std::pair<uint64_t, int>> sorted = e;
        std::sort(sorted.begin(), sorted.end());
        int n = 0;
        for (std::size_t i = 0; i < sorted.size();) {
            const uint64_t t = sorted[i].first;
            for (; i < sorted.size() && sorted[i].first == t; ++i) n += sorted[i].second;
            const uint64_t v = n > 0 ? 1 : 0;
            if (t == m_from_ps)
                s.initial = v;
            else if (t < m_to_ps)
                s.changes.emplace_back(t, v);
        }
        signals.push_back(std::move(s));
    }
}

std::vector<VcdWriter::Signal> VcdWriter::collect_signals() {
    // Every signal: its scope, name, width, initial value and changes.
    std::vector<Signal> signals;
    add_busy_signals(signals, m_unit_edges, "units", "busy");
    m_counts.units = static_cast<unsigned>(m_unit_edges.size());
    for (auto& [name, s] : m_fifos) {
        Signal f = s;
        f.scope = "fifos" + (f.scope.empty() ? std::string() : "." + f.scope);
        signals.push_back(std::move(f));
    }
    m_counts.fifos = static_cast<unsigned>(m_fifos.size());
    add_busy_signals(signals, m_bus_edges, "dram", "bus_busy");
    m_counts.channels = m_channels;
    return signals;
}

std::vector<std::string> VcdWriter::write_definitions(std::ostream& out, const std::vector<Signal>& signals,
                                                      const std::vector<std::size_t>& order,
                                                      const std::vector<std::vector<std::string>>& paths) const {
    out << "$version bvhsim (platform/trace/vcd_writer.cpp) $end\n"
        << "$comment window of builder cycles [" << m_window.from << ", " << m_window.to << ") at " << m_clock_ps
        << " ps per cycle; DRAM cycles of " << m_dram_clock_ps << " ps $end\n"
        << "$timescale 1 ps $end\n"
        << "$scope module bvhsim $end\n";
    std::vector<std::string> open;
    std::vector<std::string> ids(signals.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
        const std::size_t i = order[k];
        const auto& p = paths[i];
        std::size_t common = 0;
        while (common < open.size() && common < p.size() && open[common] == p[common]) ++common;
        while (open.size() > common) {
            out << "$upscope $end\n";
            open.pop_back();
        }
        for (std::size_t d = common; d < p.size(); ++d) {
            out << "$scope module " << p[d] << " $end\n";
            open.push_back(p[d]);
        }
        ids[i] = vcd_id(k);
        out << "$var wire " << signals[i].width << ' ' << ids[i] << ' ' << split(signals[i].name).back() << " $end\n";
    }
    while (!open.empty()) {
        out << "$upscope $end\n";
        open.pop_back();
    }
    out << "$upscope $end\n$enddefinitions $end\n";
    return ids;
}

void VcdWriter::write_values(std::ostream& out, const std::vector<Signal>& signals,
                             const std::vector<std::size_t>& order, const std::vector<std::string>& ids) {
    auto value = [&](std::size_t i, uint64_t v) {
        if (signals[i].width == 1)
            out << v << ids[i] << '\n';
        else
            out << 'b' << binary(v, signals[i].width) << ' ' << ids[i] << '\n';
    };
    out << '#' << m_from_ps << "\n$dumpvars\n";
    for (std::size_t k = 0; k < order.size(); ++k) value(order[k], signals[order[k]].initial);
    out << "$end\n";
    // The changes in time order, one time step each, a value only when it changes.
    std::vector<std::tuple<uint64_t, std::size_t, uint64_t>> changes;
    for (std::size_t i = 0; i < signals.size(); ++i)
        for (const auto& [t, v] : signals[i].changes) changes.emplace_back(t, i, v);
    std::sort(changes.begin(), changes.end(), [](const auto& a, const auto& b) {
        return std::tie(std::get<0>(a), std::get<1>(a)) < std::tie(std::get<0>(b), std::get<1>(b));
    });
    std::vector<uint64_t> now(signals.size());
    for (std::size_t i = 0; i < signals.size(); ++i) now[i] = signals[i].initial;
    uint64_t step = m_from_ps;
    for (const auto& [t, i, v] : changes) {
        if (now[i] == v) continue;
        if (t != step) out << '#' << t << '\n';
        step = t;
        now[i] = v;
        value(i, v);
        ++m_counts.changes;
    }
    out << '#' << m_to_ps << '\n';  // the window's end
}

void VcdWriter::finish() {
    const std::vector<Signal> signals = collect_signals();
    // Scopes nested by path, each signal under its own.
    std::vector<std::size_t> order(signals.size());
    std::vector<std::vector<std::string>> paths(signals.size());
    for (std::size_t i = 0; i < signals.size(); ++i) {
        order[i] = i;
        paths[i] = split(signals[i].scope);
    }
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return paths[a] < paths[b]; });
    std::ostream& out = m_file->stream();
    const std::vector<std::string> ids = write_definitions(out, signals, order, paths);
    write_values(out, signals, order, ids);
    if (!out.flush()) throw std::runtime_error(m_path + ": writing the waveform failed");
    m_file->commit();
    m_written = true;
}

}  // namespace bvh::trace
