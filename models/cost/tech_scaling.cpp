#include "cost/tech_scaling.h"

#include "parameters/parameter_table.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace bvh::cost {

static_assert(config::parameter("cost.tech_nm").lo == kMinNodeNm && config::parameter("cost.tech_nm").hi == kMaxNodeNm,
              "cost.tech_nm: parameters/parameters.def and the scaling rule's range disagree");

double supply_voltage(double nm) {
    struct Point {
        double nm, v;
    };
    static constexpr Point kTable[] = {{45.0, 0.9}, {65.0, 1.1}, {90.0, 1.2}};
    if (nm <= kTable[0].nm) return kTable[0].v;
    for (unsigned i = 1; i < 3; ++i)
        if (nm <= kTable[i].nm) {
            const Point a = kTable[i - 1], b = kTable[i];
            return a.v + (b.v - a.v) * (nm - a.nm) / (b.nm - a.nm);
        }
    return kTable[2].v;
}

double TechScaling::area_factor() const { return (nm / kPaperNodeNm) * (nm / kPaperNodeNm); }

double TechScaling::energy_factor() const {
    const double v = supply_voltage(nm) / supply_voltage(kPaperNodeNm);
    return nm / kPaperNodeNm * v * v;
}

std::string TechScaling::rule() const {
    char s[320];
    std::snprintf(s, sizeof s,
                  "%g nm: area x (%g/65)^2 = %.3f (Viitanen et al. 2017's rule); FP and SRAM energy x %.3f "
                  "(C V^2, C ~ node, %.2f V against 1.10 V); DRAM energy, leakage per mm2 and the clock not scaled",
                  nm, nm, area_factor(), energy_factor(), supply_voltage(nm));
    return s;
}

namespace {
void check(const TechScaling& t) {
    if (!(t.nm >= kMinNodeNm && t.nm <= kMaxNodeNm)) {
        char s[96];
        std::snprintf(s, sizeof s, "cost.tech_nm = %g: must be in [%g, %g]", t.nm, kMinNodeNm, kMaxNodeNm);
        throw std::invalid_argument(s);
    }
}
}  // namespace

AreaLibrary area_library_at(const TechScaling& t) {
    check(t);
    AreaLibrary lib;
    const double f = t.area_factor();
    for (double& a : lib.fp_mm2) a *= f;
    lib.register_file_mm2 *= f;
    lib.buffer_mm2 *= f;
    return lib;
}

EnergyLibrary energy_library_at(const TechScaling& t) {
    check(t);
    EnergyLibrary lib;
    lib.tech_energy_factor = t.energy_factor();
    return lib;
}

}  // namespace bvh::cost
