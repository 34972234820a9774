// The whole builder's figures (upper builder, DRAM, subtree builders) for
// people and as JSON, one HwReport per fidelity level.
#pragma once

#include "report/cost_report.h"
#include "results/hw_results.h"
#include "traversal/traversal_config.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <iosfwd>
#include <vector>

namespace bvh::report {

// `costs`: each level's cost figures, priced once by the caller
// (results/build_cost.h cost_figures); without them each call prices the levels itself.
void print_hw(std::ostream& out, const std::vector<hw::HwReport>& levels, const std::vector<hw::CostFigures>& costs);
nlohmann::json hw_json(const std::vector<hw::HwReport>& levels, const std::vector<hw::CostFigures>& costs);
void print_hw(std::ostream& out, const std::vector<hw::HwReport>& levels);
nlohmann::json hw_json(const std::vector<hw::HwReport>& levels);
// DRAM traffic by initiator, one object each: the builder's in `hw_json`, the
// platform's other initiators (host, traversal stub) beside them.
nlohmann::json initiators_json(const std::vector<hw::InitiatorTraffic>& initiators);

// The traversal of the first frame's tree. With `frames` > 1 the line and the
// block say so, and the host time is what the platform measures: from the first
// frame's interrupt to the end of the run, every frame's traversal with the
// later frames' builds beside them (JSON `host_seconds_rest_of_run`, not
// `host_seconds`), not this traversal's alone.
void print_traversal(std::ostream& out, const vp::TraversalReport& t, std::size_t frames = 1);
nlohmann::json traversal_json(const vp::TraversalReport& t, std::size_t frames = 1);

}  // namespace bvh::report
