// The paper's own figures (Doyle et al. 2013, Table 1 and Table 2, standard
// instantiation at 500 MHz) for the scenes that stand in for its test scenes
// (../shared/scenes/README.md), printed beside ours. Read from
// ../shared/paper/paper_figures.json and report/paper_standins.json, as CMake
// copied them at configure time (report/paper_data.h).
#pragma once

#include "params/hw_config.h"

#include <nlohmann/json.hpp>

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace bvh::report {

// Bytes in one of the paper's MB, the one unit of every comparison with its
// traffic (the summary, the JSON's paper_comparison, paper_tables.py,
// calibrate.py, the README): read as binary, MiB. The paper calls 192 bits x
// 500 MHz = 12.0e9 B/s "just over 11 GB/s" (11.18 GiB/s), and its Dragon
// footprint of "about 40MB" for twice the scene is 41.8e6 B = 39.9 MiB with
// 24-byte records.
constexpr double kPaperMbBytes = 1024.0 * 1024.0;

struct PaperFigures {
    std::string paper_scene;       // the paper's name with its size ("Dragon (871k)")
    std::string our_scene;         // scene name (file name or built-in) that stands in
    bool same_model = false;       // the very model the paper used, not a stand-in
    double ms = 0, megabytes = 0;  // Table 1: build time, bandwidth usage (reads and writes)
    double sah_percent = 0;        // Table 2: SAH cost as % of a sweep build (NaN: not in Table 2)
};

// Every paper scene with a stand-in and a Table 1 row, in the map's order.
const std::vector<PaperFigures>& paper_figures();
// The paper's figures for a scene, if it stands in for one of the paper's.
std::optional<PaperFigures> paper_figures_for(const std::string& scene_name);
// What in `c` differs from the paper's standard instantiation (§4, the
// defaults of every hardware key: "subtree.threads 4 (standard 8)"); the
// fidelity level and the hand-off threshold written as the capacity do not count.
std::vector<std::string> differences_from_standard(const hw::HwConfig& c);
// True when `c` is the paper's standard instantiation.
bool is_standard_instantiation(const hw::HwConfig& c);

// `megabytes`: ours in the paper's unit (kPaperMbBytes).
void print_paper_comparison(std::ostream& out, const PaperFigures& p, double ms, double megabytes,
                            std::optional<double> sah_percent);
// The one line shown instead for another instantiation: what differs.
void print_not_compared(std::ostream& out, const PaperFigures& p, const std::vector<std::string>& differences);
nlohmann::json paper_comparison_json(const PaperFigures& p, double ms, double megabytes,
                                     std::optional<double> sah_percent);

}  // namespace bvh::report
