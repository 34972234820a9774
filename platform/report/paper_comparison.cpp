#include "report/paper_comparison.h"

#include "config/run_config.h"

#include <cmath>
#include <iomanip>
#include <ostream>

namespace bvh::report {

namespace {
// Table 1 (ms, MB) and Table 2 (% of sweep). Only the Dragon is the same model;
// the others are the stand-ins of ../shared/scenes/README.md (and the built-in
// procedural cloth for the Cloth).
const PaperFigures kFigures[] = {
    {"Dragon (871k)", "stanford_dragon_871k.glb", true, 30.0, 380.0, 101.0},
    {"Toasters (11k)", "legocar_tinybvh.glb", false, 1.0, 2.0, 99.0},
    {"Cloth (92k)", "cloth", false, 3.0, 25.0, 101.0},
    {"Conference (282k)", "stk_ravenbridge_mansion.glb", false, 11.0, 120.0, 114.0},
};

double diff(double ours, double paper) { return 100.0 * (ours - paper) / paper; }
}  // namespace

std::optional<PaperFigures> paper_figures_for(const std::string& scene_name) {
    for (const auto& f : kFigures)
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
        << std::setprecision(1) << megabytes << " MB vs " << p.megabytes << " MB (" << std::showpos
        << std::setprecision(0) << diff(megabytes, p.megabytes) << std::noshowpos << " %)";
    if (sah_percent)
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
                        {"paper_sah_percent_of_sweep", p.sah_percent}};
    if (sah_percent) j["sah_percent_of_sweep"] = *sah_percent;
    return j;
}

}  // namespace bvh::report
