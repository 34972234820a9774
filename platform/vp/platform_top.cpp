#include "vp/platform_top.h"

#include "builder/builder_component.h"
#include "memory/dram_channel.h"
#include "memory/tree_layout.h"
#include "progress/progress.h"
#include "sim/fifo_probe.h"
#include "sim/run_progress.h"
#include "sim/simcontext.h"
#include "vp/dram_channels.h"
#include "vp/host_stub.h"
#include "vp/memory_router.h"

#include <array>
#include <chrono>
#include <cstdio>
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
    const hw::HwConfig cfg;
    MemoryMap map;
    // The detailed level serves DRAM in simulated-time order (memory/time_order.h).
    std::unique_ptr<mem::TimeOrder> time_order;
    std::vector<std::unique_ptr<mem::DramChannel>> channels;
    MemoryRouter router{"router"};
    hw::BuilderComponent builder;
    HostStub host;
    std::unique_ptr<TraversalStub> stub;
    Corrupter between;
    hw::HwReport build_report;
    bool built = false;
    std::chrono::steady_clock::time_point t0, built_at;
    uint64_t scene_bytes, upload_bytes = 0;
    std::vector<mem::DramCommandCounts> commands_at_start;  // when frame 0 started (the upload is not the build's)

    // The geometry of the frames in flight: frame k's lives in slot k % 3 from
    // its upload until its traversal ends, which is before frame k + 2's START,
    // so before frame k + 3's upload reuses the slot.
    struct Slot {
        scenes::Scene scene;
        std::vector<core::PrimRef> prims;
    };
    const FrameSource source;
    std::array<Slot, 3> slots;
    const scenes::Scene& scene0;
    const std::vector<core::PrimRef>& prims0;
    std::vector<FrameFigures> frames;
    uint64_t builder_read = 0, builder_written = 0, host_written = 0;  // at the last interrupt
    core::Bvh first_tree;

    Top(const sc_core::sc_module_name& n, const hw::HwConfig& c, const scenes::Scene& scene,
        const std::vector<core::PrimRef>& prims, const TraversalConfig* tc, const FrameSource& src)
        : sc_core::sc_module(n),
          cfg(c),
          map{c.dram.size_bytes},
          builder("builder", c, static_cast<uint32_t>(prims.size())),
          host("host", builder.config(), map, prims, src.count, builder.clock()),
          scene_bytes(uint64_t(prims.size()) * c.prim_record_bytes),
          source(src),
          scene0(scene),
          prims0(prims) {
        const hw::HwConfig& e = builder.config();
        add_dram_channels(e, map, router, time_order, channels);
        channels[e.tree_channel]->set_footprint_limit(host.tree_offset(0));
        router.initiator_socket.bind(builder.reg_socket);
        router.map(map.registers, 0x1000, e.channels(), "builder registers");
        for (auto& m : builder.mem) m.bind(router.target_socket);
        host.mem.socket.bind(router.target_socket);
        host.irq_from(*builder.irq.operator->());
        if (tc) {
            const TraversalConfig& t = *tc;  // with its own quantum (traversal_config.h says why)
            stub = std::make_unique<TraversalStub>(
                "traversal_stub", t, builder.clock(), static_cast<unsigned>(platform_initiators(e).size() - 1), 0,
                scene.vertices, scene.indices, e.dram.burst_words * e.dram.bytes_per_cycle);
            stub->mem.socket.bind(router.target_socket);
            stub->expect_passes(src.count);  // every frame's tree
        }
        if (source.scene)
            host.prims_for_frame = [this](unsigned frame) -> const std::vector<core::PrimRef>& {
                Slot& s = slots[frame % 3];
                s.scene = frame == 0 ? scene0 : source.scene(frame);
                s.prims = core::make_prim_refs(s.scene.vertices, s.scene.indices);
                return s.prims;
            };
        host.on_frame_start = [this](unsigned frame) {
            progress_at_start(frame);
            if (stub) stub->set_build_running(true);
            if (frame != 0) return;
            for (const auto& ch : channels) commands_at_start.push_back(ch->commands_now());
        };
        host.on_frame_done = [this](unsigned frame, uint64_t tree) { frame_done(frame, tree); };
        // Two tree buffers: frame k's build overwrites frame k-2's tree, so it
        // waits until the traversal of that tree is over.
        host.before_start = [this](unsigned frame) {
            while (stub && frame >= 2 && stub->passes().size() < frame - 1) sc_core::wait(stub->done_event());
        };
    }
    // The progress line (when asked): the phase (upload, build of frame k,
    // traversal), named by the host's own steps, and, in the build, its cycles
    // (from START) and the share of the tree written, read by the display's
    // own thread from counters the model stores (sim/run_progress.h). No
    // process of the simulation draws it, so it changes no result.
    progress::Progress* progress = nullptr;
    sim::RunProgress run_progress;
    std::string level;
    uint64_t total_prims = 0;
    unsigned frame_count = 1;
    std::string of_frame(unsigned frame) const {
        return frame_count > 1 ? " of frame " + std::to_string(frame + 1) : std::string();
    }
    void follow_progress() {
        if (!progress) return;
        builder.set_progress(&run_progress);
        if (stub) stub->set_progress(&run_progress);
        progress->follow([this] {
            using P = sim::RunProgress;
            std::string d;
            if (run_progress.building.load(std::memory_order_relaxed)) {
                const uint64_t ids = P::load(run_progress.ids), at = P::load(run_progress.cycle),
                               from = P::load(run_progress.build_start);
                d = "cycle " + std::to_string(at > from ? at - from : 0) + " of the build, " +
                    std::to_string(total_prims ? 100 * (ids % (total_prims + 1)) / total_prims : 0) +
                    " % of the tree written";
            }
            if (run_progress.traversing.load(std::memory_order_relaxed))
                d += (d.empty() ? "" : "; traversal ") + std::to_string(P::load(run_progress.tree_reads)) +
                     " tree reads";
            return d;
        });
    }
    void progress_at_start(unsigned frame) {
        if (!progress) return;
        sim::RunProgress::store(run_progress.build_start, builder.clock().now());
        run_progress.building.store(true, std::memory_order_relaxed);
        progress->phase("build" + of_frame(frame), level);
    }
    void progress_at_done(unsigned frame) {
        if (!progress) return;
        run_progress.building.store(false, std::memory_order_relaxed);
        if (stub) run_progress.traversing.store(true, std::memory_order_relaxed);
        if (frame + 1 < frame_count)
            progress->phase("upload" + of_frame(frame + 1), level);
        else if (stub)
            progress->phase("traversal", level);
    }
    // The geometry frame k was built from.
    const Slot* slot(unsigned frame) const { return source.scene ? &slots[frame % 3] : nullptr; }

    void frame_done(unsigned frame, uint64_t tree) {
        // This frame's traffic: the counters since the last interrupt.
        FrameFigures fig;
        fig.start_cycle = host.frames().back().start_cycle;
        fig.done_cycle = host.frames().back().done_cycle;
        uint64_t rd = 0, wr = 0, up = 0;
        const std::size_t last_builder = 2 * builder.config().ram_pairs + 1;
        for (const auto& ch : channels) {
            const auto& pi = ch->stats().per_initiator;
            if (!pi.empty()) up += pi[0].written;
            for (std::size_t i = 1; i < pi.size() && i <= last_builder; ++i) {
                rd += pi[i].read;
                wr += pi[i].written;
            }
        }
        fig.bytes_read = rd - builder_read;
        fig.bytes_written = wr - builder_written;
        fig.upload_bytes = up - host_written;
        builder_read = rd;
        builder_written = wr;
        host_written = up;
        frames.push_back(fig);
        const hw::HwConfig& e = builder.config();
        if (frame == 0 || source.on_tree) {
            mem::DramChannel& tc = *channels[e.tree_channel];
            const uint64_t base = host.tree_offset(frame);
            core::Bvh bvh =
                mem::read_tree([&](uint64_t off, void* d, uint64_t n) { tc.backdoor_read(base + off, d, n); });
            if (source.on_tree)
                source.on_tree(frame, bvh, slot(frame) ? slot(frame)->prims : prims0,
                               slot(frame) ? slot(frame)->scene : scene0);
            if (frame == 0) first_tree = std::move(bvh);
        }
        if (frame == 0) {
            const auto& f = host.frames().front();
            build_report = hw::collect_report(builder, channels, platform_initiators(e), scene_bytes, f.start_cycle,
                                              &commands_at_start);
            upload_bytes = up;
            built = true;
            built_at = std::chrono::steady_clock::now();
            if (between) between(*channels[e.tree_channel], host.tree_offset(0));
        }
        progress_at_done(frame);
        if (stub) {
            stub->set_build_running(false);
            const scenes::Scene& g = slot(frame) ? slot(frame)->scene : scene0;
            stub->enqueue(tree, &g.vertices, &g.indices);
        }
    }
};

// The host's side of the run on its own track (each frame's upload and build,
// START and the interrupt as instants) and the traversal's span, so the trace
// covers every DRAM initiator, not only the builder's units.
void trace_host_and_traversal(sim::ActivitySink& activity, const std::vector<HostStub::Frame>& frames,
                              const TraversalStub* stub) {
    uint64_t upload_from = 0;
    for (std::size_t k = 0; k < frames.size(); ++k) {
        const std::string frame = "frame " + std::to_string(k + 1);
        activity.span("host", "upload and registers", upload_from, frames[k].start_cycle);
        activity.span("host", "build", frames[k].start_cycle, frames[k].done_cycle);
        activity.instant("host", "START " + frame, frames[k].start_cycle);
        activity.instant("host", "interrupt " + frame, frames[k].done_cycle);
        upload_from = frames[k].done_cycle;
    }
    if (stub)
        for (const TraversalReport& p : stub->passes())
            activity.span("traversal_stub", "trace rays", p.start_cycle, p.end_cycle);
}

// The host thread's failure with its own type; a SystemC report from it (a
// failed DRAM or register access) worded as a simulation failure, as
// sim::simulate_to_end words one.
[[noreturn]] void rethrow_host_failure(const std::exception_ptr& failure) {
    try {
        std::rethrow_exception(failure);
    } catch (const sc_core::sc_report& e) {
        throw std::runtime_error(std::string("hardware builder simulation failed: ") + e.get_msg_type() + ": " +
                                 e.get_msg());
    }
}

// What the platform refuses before it elaborates: the scene, the builder's
// configuration, the frames and the memory map.
void check_platform_inputs(const std::vector<core::PrimRef>& prims, const hw::HwConfig& cfg, unsigned frames) {
    if (prims.empty()) throw std::invalid_argument("hardware builder: no primitives");
    const auto problems = cfg.problems(prims.size());
    if (!problems.empty()) throw std::invalid_argument("hardware builder: " + problems.front());
    if (frames < 1) throw std::invalid_argument("frames must be >= 1");
    // The channels lie one after another from 0, the registers at map.registers.
    if (cfg.dram.size_bytes > MemoryMap{}.registers / cfg.channels())
        throw std::invalid_argument("dram.size_bytes = " + std::to_string(cfg.dram.size_bytes) + ": " +
                                    std::to_string(cfg.channels()) +
                                    " channels of that size overlap the builder's "
                                    "register block at " +
                                    std::to_string(MemoryMap{}.registers));
}

// The platform's other initiators, apart from the builder's: the host's
// first upload (as host_bytes_written) and the whole traversal.
std::vector<hw::InitiatorTraffic> other_initiators(const Top& top) {
    const std::vector<std::string> names = platform_initiators(top.builder.config());
    hw::InitiatorTraffic host{names.front(), 0, top.upload_bytes}, trav{names.back(), 0, 0};
    for (const auto& ch : top.channels)
        if (ch->stats().per_initiator.size() == names.size()) {
            trav.bytes_read += ch->stats().per_initiator.back().read;
            trav.bytes_written += ch->stats().per_initiator.back().written;
        }
    return {host, trav};
}

}  // namespace

PlatformResult run_platform(const scenes::Scene& scene, const hw::HwConfig& cfg, const TraversalConfig* traversal,
                            mem::TransactionSink* transactions, sim::ActivitySink* activity, const Corrupter& between,
                            unsigned frames, progress::Progress* progress) {
    FrameSource source;
    source.count = frames;
    return run_platform(scene, cfg, traversal, transactions, activity, between, source, progress);
}

PlatformResult run_platform(const scenes::Scene& scene, const hw::HwConfig& cfg, const TraversalConfig* traversal,
                            mem::TransactionSink* transactions, sim::ActivitySink* activity, const Corrupter& between,
                            const FrameSource& source, progress::Progress* progress) {
    const unsigned frames = source.count;
    const std::vector<core::PrimRef> prims = core::make_prim_refs(scene.vertices, scene.indices);
    check_platform_inputs(prims, cfg, frames);
    const auto t0 = std::chrono::steady_clock::now();
    sim::fresh_simcontext();
    PlatformResult out;
    {
        Top top("platform", cfg, scene, prims, traversal, source);
        top.between = between;
        top.progress = progress;
        top.level = to_string(cfg.subtree.fidelity);
        top.frame_count = frames;
        if (progress) progress->phase(frames > 1 ? "upload of frame 1" : "upload", top.level);
        top.total_prims = prims.size();
        top.follow_progress();
        // The display must stop reading `top` before it goes, also on an error.
        struct Unfollow {
            progress::Progress* p;
            ~Unfollow() {
                if (p) p->follow({});
            }
        } unfollow{progress};
        top.t0 = t0;
        // The trees (two buffers) must fit their channel beside the scene.
        const uint64_t two_trees = top.host.tree_offset(1) + mem::TreeLayout::bytes(prims.size());
        if (two_trees > cfg.dram.size_bytes)
            throw std::invalid_argument("hardware builder: the scene and two trees need " + std::to_string(two_trees) +
                                        " bytes in the tree channel; dram.size_bytes is " +
                                        std::to_string(cfg.dram.size_bytes));
        if (transactions)
            for (const auto& ch : top.channels) ch->set_sink(transactions);
        if (activity) top.builder.set_activity_sink(activity);
        if (activity && activity->fifo_observer()) sim::observe_fifos(*activity->fifo_observer());
        try {
            sim::simulate_to_end(
                "hardware builder", top.builder.clock(), [&] { return top.built && top.host.finished(); },
                [&] { return top.builder.state(); });
        } catch (...) {
            if (top.host.failure()) rethrow_host_failure(top.host.failure());  // what stopped it
            throw;
        }
        if (top.host.failure()) rethrow_host_failure(top.host.failure());
        if (top.stub && !top.stub->finished()) throw std::runtime_error("traversal stub stopped unfinished");
        if (activity) trace_host_and_traversal(*activity, top.host.frames(), top.stub.get());
        out.build.bvh = std::move(top.first_tree);  // read at frame 0's interrupt: frame 2 reuses its buffer
        out.build.report = top.build_report;
        out.build.report.primitives = static_cast<uint32_t>(prims.size());
        out.build.report.host_seconds = std::chrono::duration<double>(top.built_at - t0).count();
        out.host_bytes_written = top.upload_bytes;
        out.host_upload_cycles = top.host.frames().front().start_cycle;
        for (const auto& f : top.host.frames()) out.frame_cycles.push_back(f.done_cycle - f.start_cycle);
        out.frames = top.frames;
        if (top.stub)
            for (std::size_t k = 0; k < out.frames.size() && k < top.stub->passes().size(); ++k)
                out.frames[k].traversal = top.stub->passes()[k];
        out.platform_initiators = other_initiators(top);
        if (top.stub) {
            out.traversal = top.stub->report();
            out.traversal.host_seconds =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - top.built_at).count();
            out.traversed = true;
        }
    }
    return out;
}

}  // namespace bvh::vp
