// The registry of a HwReport's statistics, made from the one list that
// declares them (results/hw_report_stats.def): each one's JSON path, unit,
// kind and description. A level's JSON block, the summary's lists and the
// report's "hardware_statistics" block (which scripts read) walk it.
#pragma once

#include "results/hw_results.h"

#include <nlohmann/json.hpp>

#include <ostream>
#include <vector>

namespace bvh::report {

enum class StatKind { counter, ratio, figure, list };
// The summary's lists a statistic can join ("5 nodes split, 3 subtrees handed off").
enum class SummaryList { none, upper_work, upper_stalls, tree_writer };

struct HwStat {
    const char* name;  // the HwReport member
    const char* path;  // in a level's JSON block, dotted; "" when the JSON has no key for it
    const char* unit;
    StatKind kind;
    SummaryList summary;
    const char* word;  // the summary's words after the number
    bool from_unit;    // read from a unit by collect_report: the estimate level does not estimate it
    const char* description;
    nlohmann::json (*get)(const hw::HwReport&);
};

const std::vector<HwStat>& hw_stats();
const char* to_string(StatKind k);

// Every statistic that has a path, written into a level's JSON block beside its other keys.
void add_stats_json(nlohmann::json& level, const hw::HwReport& r);
// "v word, v word": the statistics of one summary list, in the list's order.
std::ostream& print_summary_list(std::ostream& out, const hw::HwReport& r, SummaryList list);
bool summary_list_empty(SummaryList list);
// path -> {"unit", "kind", "description"} of every statistic in the JSON.
nlohmann::json hw_stats_json();

}  // namespace bvh::report
