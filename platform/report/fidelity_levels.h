// The fidelity levels of one run, written once for the subtree builder's and
// the whole builder's reports: which run is the detailed level (the accuracy
// reference), each other level's cycle error against it, and the summary's
// `fidelity` rows, and the keys every level's JSON has.
#pragma once

#include "report/format.h"
#include "results/hw_results.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <iomanip>
#include <optional>
#include <ostream>
#include <vector>

namespace bvh::report {

inline hw::Fidelity fidelity_of(const hw::SubtreeReport& r) { return r.config.fidelity; }
inline hw::Fidelity fidelity_of(const hw::HwReport& r) { return r.config.subtree.fidelity; }

// Signed cycle error in percent; 0 when the detailed run took no cycles.
double cycle_error_percent(uint64_t cycles, uint64_t detailed_cycles);

template <class Report>
const Report* detailed_level(const std::vector<Report>& levels) {
    for (const auto& r : levels)
        if (fidelity_of(r) == hw::Fidelity::detailed) return &r;
    return nullptr;
}

// The error of `level` (one of `levels`) against the detailed level; none
// for the detailed level itself or when no level is detailed.
template <class Report>
std::optional<double> error_vs_detailed(const Report& level, const std::vector<Report>& levels) {
    const Report* d = detailed_level(levels);
    if (!d || &level == d) return std::nullopt;
    return cycle_error_percent(level.cycles, d->cycles);
}

// One row per level: its cycles, its error against the detailed level, host time.
template <class Report>
void print_fidelity_rows(std::ostream& out, const std::vector<Report>& levels) {
    for (const auto& l : levels) {
        row(out, &l == &levels.front() ? "fidelity" : "")
            << std::left << std::setw(12) << to_string(fidelity_of(l)) << std::right << l.cycles << " cycles, ";
        if (const auto e = error_vs_detailed(l, levels))
            out << "error " << std::showpos << std::setprecision(3) << *e << std::noshowpos << " % vs detailed, ";
        out << "host " << figure(l.host_seconds, 2) << " s\n";
    }
}

// The JSON array of the levels: each level's fidelity, cycles, milliseconds,
// host time and error against the detailed level are written here; `add_own`
// (const Report&, nlohmann::json&) adds the report's own keys.
template <class Report, class AddOwn>
nlohmann::json levels_json(const std::vector<Report>& levels, AddOwn add_own) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& r : levels) {
        nlohmann::json j;
        j["fidelity"] = to_string(fidelity_of(r));
        j["cycles"] = r.cycles;
        j["milliseconds"] = r.milliseconds;
        j["host_seconds"] = r.host_seconds;
        if (const auto e = error_vs_detailed(r, levels)) j["error_percent_vs_detailed"] = *e;
        add_own(r, j);
        out.push_back(std::move(j));
    }
    return out;
}

}  // namespace bvh::report
