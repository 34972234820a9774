#include "report/paper_comparison.h"

#include "config/run_config.h"
#include "report/paper_data.h"

#include <cmath>
#include <iomanip>
#include <ostream>

namespace bvh::report {

namespace {
// Table 1 (ms, MB) and Table 2 (% of sweep) of every paper scene with a
// stand-in and a Table 1 row, read from the copies CMake made of
// paper_figures.json and paper_standins.json (report/paper_data.h): the same
// files the scripts read, so no figure is typed in twice.
std::vector<PaperFigures> load_figures() {
    const nlohmann::json paper = nlohmann::json::parse(paper_figures_json());
    const nlohmann::json standins = nlohmann::json::parse(paper_standins_json());
    const nlohmann::json& t1 = paper.at("table1_build").at("scenes");
    const nlohmann::json& t2 = paper.at("table2_sah_percent_of_sweep").at("ours");
    std::vector<PaperFigures> out;
    for (const auto& s : standins.at("standins")) {
        const std::string name = s.at("paper").get<std::string>();
        if (!t1.contains(name)) continue;  // Table 2 only (the Armadillo): nothing to compare a build with
        const nlohmann::json& row = t1.at(name);
        PaperFigures f;
        f.paper_scene =
            name + (row.contains("triangles_text") ? " (" + row.at("triangles_text").get<std::string>() + ")" : "");
        f.our_scene = s.at("scene").get<std::string>();
        f.same_model = s.at("same_model").get<bool>();
        f.ms = row.at("hardware_ms").get<double>();
        f.megabytes = row.at("hardware_mb").get<double>();
        f.sah_percent = t2.contains(name) ? t2.at(name).get<double>() : std::nan("");
        out.push_back(f);
    }
    return out;
}

double diff(double ours, double paper) { return 100.0 * (ours - paper) / paper; }
}  // namespace

const std::vector<PaperFigures>& paper_figures() {
    static const std::vector<PaperFigures> figures = load_figures();
    return figures;
}

std::optional<PaperFigures> paper_figures_for(const std::string& scene_name) {
    for (const auto& f : paper_figures())
        if (scene_name == f.our_scene) return f;
    return std::nullopt;
}

std::vector<std::string> differences_from_standard(const hw::HwConfig& c) {
    config::RunConfig ours, standard;
    ours.hw = c;
    ours.hw.subtree.fidelity = standard.hw.subtree.fidelity;  // the level does not change the hardware
    if (ours.hw.handoff_threshold == ours.hw.subtree.capacity()) ours.hw.handoff_threshold = 0;  // the same hand-off
    const nlohmann::json a = config::to_json(ours).flatten(), b = config::to_json(standard).flatten();
    std::vector<std::string> out;
    for (const auto& [pointer, value] : b.items()) {
        std::string key = pointer.substr(1);
        for (char& ch : key)
            if (ch == '/') ch = '.';
        // What runs around the hardware, not the hardware: builder, level, traversal, trace.
        if (key == "builder" || key == "fidelity" || key.rfind("traversal.", 0) == 0 || key.rfind("trace.", 0) == 0)
            continue;
        if (a.at(pointer) != value)
            out.push_back(key + " " + a.at(pointer).dump() + " (standard " + value.dump() + ")");
    }
    return out;
}

bool is_standard_instantiation(const hw::HwConfig& c) { return differences_from_standard(c).empty(); }

void print_paper_comparison(std::ostream& out, const PaperFigures& p, double ms, double megabytes,
                            std::optional<double> sah_percent) {
    out << std::fixed << "  " << std::left << std::setw(20) << "vs the paper" << std::right << p.paper_scene
        << (p.same_model ? "" : " (stand-in)") << ": build " << std::setprecision(2) << ms << " ms vs " << p.ms
        << " ms (" << std::showpos << std::setprecision(0) << diff(ms, p.ms) << std::noshowpos << " %), DRAM "
        << std::setprecision(2) << megabytes << " MiB vs " << std::setprecision(0) << p.megabytes << " MB ("
        << std::showpos << diff(megabytes, p.megabytes) << std::noshowpos << " %; the paper's MB read as MiB)";
    if (sah_percent && std::isfinite(p.sah_percent))
        out << ", SAH " << std::setprecision(1) << *sah_percent << " % vs " << p.sah_percent << " % of sweep";
    out << std::defaultfloat << '\n';
}

void print_not_compared(std::ostream& out, const PaperFigures& p, const std::vector<std::string>& differences) {
    out << "  " << std::left << std::setw(20) << "vs the paper" << std::right << p.paper_scene
        << ": not compared, not the standard instantiation (";
    for (std::size_t i = 0; i < differences.size(); ++i) out << (i ? ", " : "") << differences[i];
    out << ")\n";
}

nlohmann::json paper_comparison_json(const PaperFigures& p, double ms, double megabytes,
                                     std::optional<double> sah_percent) {
    nlohmann::json j = {{"paper_scene", p.paper_scene},
                        {"same_model", p.same_model},
                        {"paper_ms", p.ms},
                        {"ms", ms},
                        {"ms_difference_percent", diff(ms, p.ms)},
                        {"paper_megabytes", p.megabytes},
                        {"megabytes", megabytes},
                        {"megabytes_difference_percent", diff(megabytes, p.megabytes)},
                        {"megabytes_unit", "MiB (2^20 bytes): the paper's MB read as binary"},
                        {"paper_sah_percent_of_sweep",
                         std::isfinite(p.sah_percent) ? nlohmann::json(p.sah_percent) : nlohmann::json()}};
    if (sah_percent) j["sah_percent_of_sweep"] = *sah_percent;
    return j;
}

}  // namespace bvh::report
