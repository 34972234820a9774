#include "report/fidelity_levels.h"

namespace bvh::report {

double cycle_error_percent(uint64_t cycles, uint64_t detailed_cycles) {
    if (!detailed_cycles) return 0.0;
    return 100.0 * (double(cycles) - double(detailed_cycles)) / double(detailed_cycles);
}

}  // namespace bvh::report
