// A build priced: one run of the cost model (models/cost/) on what a build
// reports, with its instantiation as elaborated, at its technology node.
// The run pipeline prices each level once; the reports format the figures.
#pragma once

#include "cost/area_model.h"
#include "cost/energy_model.h"
#include "results/hw_results.h"

#include <vector>

namespace bvh::hw {

// One run of the cost model: the area, the energy with the DRAM channels
// priced as asked, and `other`, the same energy with the other pricing
// (all channels or those used; cost::priced_dram), which the summary and the
// JSON show beside it.
struct CostFigures {
    cost::InstantiationArea area;
    cost::EnergyBreakdown energy, other;
    const cost::EnergyBreakdown& priced(cost::DramChannels c) const {
        return energy.dram_channels == c ? energy : other;
    }
};
// Priced as the report says (HwReport::dram_channels_priced), or with the
// DRAM channels given. The instantiation priced is r.config: as elaborated,
// so a scene that fits one subtree builder is priced with one (the summary's
// `priced` row and the JSON's cost.priced say which).
CostFigures cost_figures(const HwReport& r);
CostFigures cost_figures(const HwReport& r, cost::DramChannels channels);
// Each level priced once (the run pipeline does this after the build; the
// summary, the JSON and the trace's power format the same figures).
std::vector<CostFigures> cost_figures(const std::vector<HwReport>& levels);

}  // namespace bvh::hw
