#include "results/build_cost.h"

#include "cost/tech_scaling.h"
#include "results/cost_counts.h"

namespace bvh::hw {

CostFigures cost_figures(const HwReport& r) { return cost_figures(r, r.dram_channels_priced); }

CostFigures cost_figures(const HwReport& r, cost::DramChannels channels) {
    const cost::Instantiation in = cost_instantiation(r.config);
    CostFigures f;
    const cost::TechScaling tech{r.tech_nm};
    f.area = cost::instantiation_area(in, cost::area_library_at(tech));
    cost::ActivityCounts counts = r.activity;
    counts.primitives = r.primitives;
    const cost::DramRank rank = dram_rank(r.config);
    f.energy = cost::energy_of(counts, in, f.area.total_mm2, rank, cost::energy_library_at(tech), channels);
    f.other =
        cost::priced_dram(f.energy, counts, rank,
                          channels == cost::DramChannels::all ? cost::DramChannels::used : cost::DramChannels::all);
    return f;
}

std::vector<CostFigures> cost_figures(const std::vector<HwReport>& levels) {
    std::vector<CostFigures> out;
    out.reserve(levels.size());
    for (const HwReport& r : levels) out.push_back(cost_figures(r));
    return out;
}

}  // namespace bvh::hw
