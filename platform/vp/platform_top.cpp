#include "vp/platform_top.h"

#include "sim/simcontext.h"
#include "upper/hw_builder.h"

#include <chrono>
#include <memory>
#include <stdexcept>

namespace bvh::vp {

std::vector<std::string> platform_initiators(const hw::HwConfig& cfg) {
    std::vector<std::string> n = hw::initiator_names(cfg);
    n.push_back("traversal_stub");
    return n;
}

namespace {

struct Top : sc_core::sc_module {
    hw::HwBuilder builder;
    std::unique_ptr<TraversalStub> stub;
    std::function<void(hw::HwBuilder&)> between;
    hw::HwReport build_report;
    bool built = false;
    std::chrono::steady_clock::time_point built_at;
    sc_core::sc_event start_traversal;

    Top(const sc_core::sc_module_name& n, const hw::HwConfig& cfg, const scenes::Scene& scene,
        const TraversalConfig* tc)
        : sc_core::sc_module(n), builder("hw", cfg, static_cast<uint32_t>(scene.triangle_count())) {
        if (tc) {
            stub = std::make_unique<TraversalStub>("traversal_stub", *tc, builder.clock(),
                                                   static_cast<unsigned>(platform_initiators(cfg).size() - 1),
                                                   builder.tree_base(), scene.vertices, scene.indices);
            stub->mem.socket.bind(builder.channel(cfg.tree_channel).target_socket);
            stub->start_on(start_traversal);
        }
        SC_HAS_PROCESS(Top);
        SC_THREAD(watch);
    }
    void watch() {
        sc_core::wait(builder.done_event());
        build_report = hw::collect_report(builder);
        built = true;
        built_at = std::chrono::steady_clock::now();
        if (between) between(builder);
        start_traversal.notify(sc_core::SC_ZERO_TIME);
    }
};

}  // namespace

PlatformResult run_platform(const scenes::Scene& scene, const hw::HwConfig& cfg, const TraversalConfig* traversal,
                            mem::TransactionSink* transactions, sim::ActivitySink* activity,
                            const std::function<void(hw::HwBuilder&)>& between) {
    const std::vector<core::PrimRef> prims = core::make_prim_refs(scene.vertices, scene.indices);
    if (prims.empty()) throw std::invalid_argument("hardware builder: no primitives");
    const auto problems = cfg.problems(prims.size());
    if (!problems.empty()) throw std::invalid_argument("hardware builder: " + problems.front());
    const auto t0 = std::chrono::steady_clock::now();
    sim::fresh_simcontext();
    PlatformResult out;
    {
        Top top("platform", cfg, scene, traversal);
        top.between = between;
        top.builder.load_scene(prims);
        if (transactions)
            for (const auto& ch : top.builder.channels()) ch->set_sink(transactions);
        if (activity) top.builder.set_activity_sink(activity);
        try {
            sc_core::sc_start();
        } catch (const sc_core::sc_report& e) {
            throw std::runtime_error(std::string("simulation failed: ") + e.what());
        }
        if (!top.built)
            throw std::runtime_error("hardware builder stopped unfinished at cycle " +
                                     std::to_string(top.builder.clock().now()) + ":" + top.builder.state());
        if (top.stub && !top.stub->finished()) throw std::runtime_error("traversal stub stopped unfinished");
        out.build.bvh = top.builder.read_tree();
        out.build.report = top.build_report;
        out.build.report.primitives = static_cast<uint32_t>(prims.size());
        // Host time of the build alone; the traversal's (and its brute force) apart.
        out.build.report.host_seconds = std::chrono::duration<double>(top.built_at - t0).count();
        if (top.stub) {
            out.traversal = top.stub->report();
            out.traversal.host_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - top.built_at).count();
            out.traversed = true;
        }
    }
    return out;
}

}  // namespace bvh::vp
