// Area, energy and power of a build of the whole builder (models/cost/), for
// people and as JSON: the instantiation's area at 65 nm (paper Tables 3-4
// method), the build's energy per unit class and for the DRAM, the average
// power and the energy per triangle; the traversal stub's DRAM energy apart.
#pragma once

#include "cost/area_model.h"
#include "cost/energy_model.h"
#include "harness/hw_run.h"
#include "traversal/traversal_config.h"

#include <nlohmann/json.hpp>

#include <iosfwd>

namespace bvh::report {

struct CostFigures {
    cost::InstantiationArea area;
    cost::EnergyBreakdown energy;
};
CostFigures cost_figures(const hw::HwReport& r);

void print_cost(std::ostream& out, const hw::HwReport& r);
nlohmann::json cost_json(const hw::HwReport& r);

// The traversal stub's reads of the tree: DRAM energy only (its compute is
// not a unit of the paper's and is not priced).
cost::DramEnergy traversal_dram_energy(const vp::TraversalReport& t, const hw::HwConfig& cfg);
void print_traversal_cost(std::ostream& out, const vp::TraversalReport& t, const hw::HwConfig& cfg);
nlohmann::json traversal_cost_json(const vp::TraversalReport& t, const hw::HwConfig& cfg);

}  // namespace bvh::report
