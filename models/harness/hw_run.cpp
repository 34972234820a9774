#include "harness/hw_run.h"

#include "harness/hw_builder.h"
#include "sim/simcontext.h"

#include <chrono>
#include <stdexcept>

namespace bvh::hw {

HwReport collect_report(const HwBuilder& b) {
    return collect_report(b.component(), b.channels(), b.initiator_names(), b.scene_bytes(), 0);
}

HwResult run_hw(const std::vector<core::PrimRef>& prims, const HwConfig& cfg, mem::TransactionSink* sink,
                sim::ActivitySink* activity) {
    if (prims.empty()) throw std::invalid_argument("hardware builder: no primitives");
    const auto problems = cfg.problems(prims.size());
    if (!problems.empty()) throw std::invalid_argument("hardware builder: " + problems.front());
    const auto t0 = std::chrono::steady_clock::now();
    sim::fresh_simcontext();
    HwResult out;
    {
        HwBuilder builder("hw", cfg, static_cast<uint32_t>(prims.size()));
        builder.load_scene(prims);
        if (sink)
            for (const auto& ch : builder.channels()) ch->set_sink(sink);
        if (activity) builder.set_activity_sink(activity);
        sim::simulate_to_end(
            "hardware builder", builder.clock(), [&] { return builder.done(); }, [&] { return builder.state(); });
        out.bvh = builder.read_tree();
        out.report = collect_report(builder);
        out.report.primitives = static_cast<uint32_t>(prims.size());
    }
    out.report.host_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
}

}  // namespace bvh::hw
