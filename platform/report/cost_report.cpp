#include "report/cost_report.h"

#include "cost/tech_scaling.h"
#include "report/format.h"
#include "report/stat_table.h"
#include "results/cost_counts.h"

#include <iomanip>
#include <ostream>
#include <sstream>

namespace bvh::report {

namespace {
double mj(double nj) { return nj * 1e-6; }

using A = cost::AreaBreakdown;
// An area breakdown's totals in its JSON block, beside the per-class and per-unit areas.
const Stat<A> kArea[] = {{"register_files_4kb", member<&A::register_files>},
                         {"fp_total", member<&A::fp_total_mm2>},
                         {"registers", member<&A::registers_mm2>},
                         {"primitive_buffers", member<&A::buffers_mm2>},
                         {"primitive_buffer_count", member<&A::buffers>},
                         {"control", member<&A::control_mm2>},
                         {"wiring", member<&A::wiring_mm2>},
                         {"total", member<&A::total_mm2>}};
using D = cost::DramCommandCounts;
// A channel's commands as the energy model counted (or estimated) them.
const Stat<D> kDramCommands[] = {{"activates", member<&D::activates>},     {"precharges", member<&D::precharges>},
                                 {"read_bursts", member<&D::read_bursts>}, {"write_bursts", member<&D::write_bursts>},
                                 {"refreshes", member<&D::refreshes>},     {"cycles", member<&D::cycles>},
                                 {"estimated", member<&D::estimated>}};

nlohmann::json area_json(const cost::AreaBreakdown& a) {
    nlohmann::json j;
    for (unsigned i = 0; i < cost::kFpClasses; ++i) {
        const char* c = cost::to_string(static_cast<cost::FpClass>(i));
        j["fp_cores"][c] = a.cores.n[i];
        j["fp_mm2"][c] = a.fp_mm2[i];
    }
    for (const auto& u : a.units) j["units"][u.unit] = {{"fp_mm2", u.fp_mm2}, {"register_mm2", u.register_mm2}};
    add_stats(j, a, kArea);
    return j;
}

nlohmann::json dram_json(const cost::DramEnergy& d) {
    return {{"activate", mj(d.activate_nj)},     {"read", mj(d.read_nj)},
            {"write", mj(d.write_nj)},           {"refresh", mj(d.refresh_nj)},
            {"background", mj(d.background_nj)}, {"total", mj(d.total_nj())}};
}
}  // namespace

std::string priced_instantiation(const hw::HwReport& r) {
    const hw::HwConfig& c = r.config;
    std::string s = "R " + std::to_string(c.ram_pairs) + ", S " + std::to_string(c.subtree_builders) + ", P " +
                    std::to_string(c.subtree.partitioning_units) + ", T " + std::to_string(c.subtree.threads);
    // A scene that fits one subtree builder elaborates one (the `not elaborated`
    // rows): it is priced so; the upper builder is priced whole either way.
    return s + (r.left_out.empty() ? " as configured"
                                   : ": the subtree builders as elaborated for this scene, the whole upper builder");
}

trace::PowerRates power_rates(const hw::HwReport& r, const hw::CostFigures& f) {
    const cost::DramRank rank = hw::dram_rank(r.config);
    trace::PowerRates p;
    const double burst = double(rank.burst_bytes()), row_bytes = double(rank.row_bytes());
    p.read_nj_per_byte = cost::read_burst_energy_nj(rank) / burst;
    p.write_nj_per_byte = cost::write_burst_energy_nj(rank) / burst;
    p.activate_nj_per_byte = cost::activate_energy_nj(rank) / row_bytes;
    const double trefi_s = rank.device.trefi_ns * 1e-9;
    p.channel_standby_w = cost::background_power_w(rank) + cost::refresh_energy_nj(rank) * 1e-9 / trefi_s;
    const cost::EnergyBreakdown& e = f.priced(cost::DramChannels::all);
    p.logic_leakage_w = e.seconds > 0 ? e.leakage_nj * 1e-9 / e.seconds : 0.0;
    p.logic_build_w = e.seconds > 0 ? (e.fp_nj_total + e.buffers_nj) * 1e-9 / e.seconds : 0.0;
    return p;
}

void print_cost(std::ostream& out, const hw::HwReport& r, const hw::CostFigures& f) {
    const cost::AreaBreakdown& s = f.area.subtree_builder;
    const cost::EnergyBreakdown& e = f.energy;
    auto unit_nj = [&e](const char* name) {
        for (const auto& u : e.units)
            if (u.unit == name) return u.nj;
        return 0.0;
    };
    const cost::EnergyBreakdown& other = f.other;
    out << std::fixed << std::setprecision(2);
    row(out, "priced") << priced_instantiation(r) << "; DRAM: " << e.dram_channels_priced << " of "
                       << e.dram_channels_total << " channels ("
                       << (e.dram_channels == cost::DramChannels::all ? "all, used or not" : "those the build used")
                       << ")\n";
    const cost::TechScaling tech{r.tech_nm};
    row(out, "technology") << tech.rule() << '\n';
    std::ostringstream area_label;
    area_label << "area (" << r.tech_nm << " nm)";
    row(out, area_label.str().c_str()) << f.area.total_mm2 << " mm2: " << f.area.subtree_builders << " x "
                                       << s.total_mm2 << " per subtree builder + " << f.area.upper_builder.total_mm2
                                       << " upper builder (paper Table 4 method"
                                       << (r.tech_nm == cost::kPaperNodeNm ? "" : ", scaled from 65 nm") << ")\n";
    row(out, "") << "subtree builder: FP " << s.fp_total_mm2 << " (partitioning " << s.units[0].fp_mm2 << ", binning "
                 << s.units[1].fp_mm2 << ", SAH " << s.units[2].fp_mm2 << "), registers " << s.registers_mm2 << ", "
                 << s.buffers << " buffers " << s.buffers_mm2 << ", control " << s.control_mm2 << ", wiring "
                 << s.wiring_mm2 << '\n';
    out << std::setprecision(4);
    row(out, "energy per build") << mj(e.total_nj) << " mJ: FP cores " << mj(e.fp_nj_total) << ", primitive buffers "
                                 << mj(e.buffers_nj) << ", DRAM " << mj(e.dram.total_nj()) << ", leakage "
                                 << mj(e.leakage_nj) << '\n';
    row(out, "") << "without the DRAM's background " << mj(e.total_without_dram_background_nj()) << " mJ; "
                 << (other.dram_channels == cost::DramChannels::used ? "pricing only the " : "pricing all ")
                 << other.dram_channels_priced << " channels "
                 << (other.dram_channels == cost::DramChannels::used ? "the build used " : "") << mj(other.total_nj)
                 << " mJ (background " << mj(other.dram.background_nj) << ")\n";
    row(out, "") << "FP by unit: partitioning " << mj(unit_nj("partitioning_unit")) << ", binning "
                 << mj(unit_nj("binning_units")) << ", SAH " << mj(unit_nj("sah_calculator")) << ", upper builder "
                 << mj(unit_nj("upper_partitioning_unit") + unit_nj("upper_binning_units") +
                       unit_nj("upper_sah_calculator"))
                 << " mJ\n";
    row(out, "") << "DRAM: activates " << mj(e.dram.activate_nj) << ", reads " << mj(e.dram.read_nj) << ", writes "
                 << mj(e.dram.write_nj) << ", refresh " << mj(e.dram.refresh_nj) << ", background "
                 << mj(e.dram.background_nj) << " mJ (" << e.dram_channels_priced << " channels in active standby)"
                 << (e.dram_estimated ? " (commands estimated from bytes)" : "") << '\n';
    row(out, "power") << std::setprecision(2) << e.average_power_w << " W average over " << std::setprecision(3)
                      << e.seconds * 1e3 << " ms; " << std::setprecision(1) << e.nj_per_triangle
                      << " nJ per triangle\n";
    const double buf = e.buffer_pj_per_byte > 0 ? e.buffer_pj_per_byte : 1.0;
    row(out, "energy per byte") << "DRAM " << e.dram_pj_per_byte << " pJ (" << e.dram_pj_per_byte_dynamic
                                << " for the accesses alone), primitive buffer " << e.buffer_pj_per_byte
                                << " pJ: " << std::setprecision(0) << e.dram_pj_per_byte / buf << "x ("
                                << e.dram_pj_per_byte_dynamic / buf << "x)\n";
    out << std::defaultfloat;
}

nlohmann::json cost_json(const hw::HwReport& r, const hw::CostFigures& f) {
    const cost::EnergyBreakdown& e = f.energy;
    nlohmann::json j;
    j["area_mm2"] = {{"total", f.area.total_mm2},
                     {"subtree_builders", f.area.subtree_builders},
                     {"subtree_builder", area_json(f.area.subtree_builder)},
                     {"upper_builder", area_json(f.area.upper_builder)}};
    nlohmann::json en;
    en["total"] = mj(e.total_nj);
    for (unsigned i = 0; i < cost::kFpClasses; ++i) {
        const char* c = cost::to_string(static_cast<cost::FpClass>(i));
        en["fp_by_class"][c] = mj(e.fp_nj[i]);
        j["operations"][c] = e.ops.n[i];
    }
    for (const auto& u : e.units) en["units"][u.unit] = mj(u.nj);
    en["fp"] = mj(e.fp_nj_total);
    en["primitive_buffers"] = mj(e.buffers_nj);
    en["dram"] = dram_json(e.dram);
    en["dram"]["commands_estimated"] = e.dram_estimated;
    en["leakage"] = mj(e.leakage_nj);
    en["total_without_dram_background"] = mj(e.total_without_dram_background_nj());
    j["energy_mj"] = en;
    // What is priced: the instantiation (as configured, or as elaborated for
    // a scene that fits one subtree builder) and the DRAM channels.
    const hw::HwConfig& c = r.config;
    j["priced"] = {{"instantiation", r.left_out.empty() ? "configured" : "elaborated"},
                   {"ram_pairs", c.ram_pairs},
                   {"subtree_builders", c.subtree_builders},
                   {"partitioning_units", c.subtree.partitioning_units},
                   {"threads", c.subtree.threads},
                   {"buffer_capacity", c.subtree.buffer_capacity},
                   {"not_elaborated", r.left_out},
                   {"dram_channels", cost::to_string(e.dram_channels)},
                   {"dram_channels_priced", e.dram_channels_priced},
                   {"dram_channels_used", e.dram_channels_used},
                   {"dram_channels_total", e.dram_channels_total}};
    // Both pricings of the DRAM channels, whichever the figures above use.
    for (const cost::DramChannels ch : {cost::DramChannels::all, cost::DramChannels::used}) {
        const cost::EnergyBreakdown& x = f.priced(ch);
        j["energy_by_dram_channels"][cost::to_string(ch)] = {{"channels", x.dram_channels_priced},
                                                             {"total", mj(x.total_nj)},
                                                             {"dram", mj(x.dram.total_nj())},
                                                             {"dram_background", mj(x.dram.background_nj)},
                                                             {"average_power_w", x.average_power_w}};
    }
    for (const auto& c : r.activity.dram) j["dram_commands"].push_back(stats_json(c, kDramCommands));
    j["buffer_accesses"] = {{"reads", r.activity.buffer_reads}, {"writes", r.activity.buffer_writes}};
    const cost::TechScaling tech{r.tech_nm};
    j["technology"] = {{"tech_nm", r.tech_nm},
                       {"area_factor", tech.area_factor()},
                       {"energy_factor", tech.energy_factor()},
                       {"supply_v", cost::supply_voltage(r.tech_nm)},
                       {"rule", tech.rule()}};
    j["seconds"] = e.seconds;
    j["average_power_w"] = e.average_power_w;
    j["nj_per_triangle"] = e.nj_per_triangle;
    j["pj_per_byte"] = {{"primitive_buffer", e.buffer_pj_per_byte},
                        {"dram", e.dram_pj_per_byte},
                        {"dram_accesses_only", e.dram_pj_per_byte_dynamic}};
    return j;
}

cost::DramEnergy traversal_dram_energy(const vp::TraversalReport& t, const hw::HwConfig& cfg) {
    // The stub reads only the tree's channel: one rank's background for its time.
    const uint64_t cycles = hw::dram_cycles(cfg, t.end_cycle - t.start_cycle);
    return cost::dram_energy(cost::estimate_random_reads(t.reads, t.bytes_read, cycles, hw::dram_rank(cfg)),
                             hw::dram_rank(cfg));
}

void print_traversal_cost(std::ostream& out, const vp::TraversalReport& t, const hw::HwConfig& cfg) {
    const cost::DramEnergy d = traversal_dram_energy(t, cfg);
    out << std::fixed << std::setprecision(4);
    row(out, "") << "its DRAM energy " << mj(d.total_nj()) << " mJ (activates " << mj(d.activate_nj) << ", reads "
                 << mj(d.read_nj) << ", background " << mj(d.background_nj)
                 << "; one row opened per read, estimated), apart from the build's\n";
    out << std::defaultfloat;
}

nlohmann::json traversal_cost_json(const vp::TraversalReport& t, const hw::HwConfig& cfg) {
    nlohmann::json j = dram_json(traversal_dram_energy(t, cfg));
    j["commands_estimated"] = true;
    return j;
}

}  // namespace bvh::report
