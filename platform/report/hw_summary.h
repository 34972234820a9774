// The hardware model's figures, for people and as JSON: one SubtreeReport per
// fidelity level, and the error of each level against the detailed one
// (report/fidelity_levels.h).
#pragma once

#include "results/subtree_results.h"

#include <nlohmann/json.hpp>

#include <iosfwd>
#include <vector>

namespace bvh::report {

// `levels` holds the runs in the order they were made; the first one is the
// one whose figures are shown in full.
void print_subtree(std::ostream& out, const std::vector<hw::SubtreeReport>& levels);
nlohmann::json subtree_json(const std::vector<hw::SubtreeReport>& levels);

// The units' activity, as the subtree builder's block and the whole builder's
// (its subtree builders summed) both show it: "partitioning_unit 12.9 %, ..."
// and one JSON object per unit.
void print_unit_activity(std::ostream& out, const std::vector<hw::UnitActivity>& units);
nlohmann::json units_json(const std::vector<hw::UnitActivity>& units);

}  // namespace bvh::report
