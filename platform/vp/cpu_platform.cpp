#include "vp/cpu_platform.h"

#include "boot_block.h"
#include "builder/builder_component.h"
#include "memory/dram_channel.h"
#include "memory/prim_record.h"
#include "memory/tree_layout.h"
#include "sim/simcontext.h"
#include "traversal/ray_query.h"
#include "traversal/software_traversal.h"
#include "traversal/traversal_stub.h"
#include "vp/dram_channels.h"
#include "vp/host_stub.h"
#include "vp/memory_router.h"

#include <chrono>
#include <cstring>
#include <stdexcept>

namespace bvh::vp {

namespace {
const char* const kUnavailable =
    "--cpu riscv: this bvhsim was configured without the RISC-V CPU platform (no riscv64-unknown-elf-gcc, picolibc "
    "or libunicorn-dev at configure time; scripts/setup_deps.sh installs them)";
}

#ifndef BVHSIM_CPU
// Configured without the cross compiler or Unicorn (platform/firmware/CMakeLists.txt).
const std::vector<uint8_t>& firmware_image(bool) {
    static const std::vector<uint8_t> none;
    return none;
}
bool cpu_available() { return false; }
CpuPlatformResult run_cpu_platform(const scenes::Scene&, const hw::HwConfig&, const TraversalConfig&,
                                   const std::vector<uint8_t>&, const cpu::CoreTiming&) {
    throw std::invalid_argument(kUnavailable);
}
#else

namespace {

struct CpuTop : sc_core::sc_module {
    MemoryMap map;
    std::unique_ptr<mem::TimeOrder> time_order;
    std::vector<std::unique_ptr<mem::DramChannel>> channels;
    MemoryRouter router{"router"};
    hw::BuilderComponent builder;
    std::unique_ptr<cpu::RiscvCore> core;
    std::vector<mem::DramCommandCounts> commands_at_start;
    hw::HwReport build_report;
    core::Bvh tree;
    bool built = false;
    uint64_t tree_offset = 0, scene_bytes = 0;
    std::chrono::steady_clock::time_point t0, built_at;

    CpuTop(const sc_core::sc_module_name& n, const hw::HwConfig& c, uint32_t prims,
           const std::vector<uint8_t>& firmware, const cpu::CoreTiming& timing)
        : sc_core::sc_module(n), map{c.dram.size_bytes}, builder("builder", c, prims) {
        const hw::HwConfig& e = builder.config();
        add_dram_channels(e, map, router, time_order, channels);
        router.initiator_socket.bind(builder.reg_socket);
        router.map(map.registers, 0x1000, e.channels(), "builder registers");
        for (auto& m : builder.mem) m.bind(router.target_socket);
        // The core's initiator id follows the builder's (as the traversal stub's would).
        core = std::make_unique<cpu::RiscvCore>("cpu", firmware, timing,
                                                static_cast<unsigned>(hw::initiator_names(e).size()),
                                                uint64_t(e.channels()) * e.dram.size_bytes, map.registers);
        core->bus.socket.bind(router.target_socket);
        core->irq_from(*builder.irq.operator->());
        core->on_bus_write = [this](uint64_t a, uint64_t v) {
            if (a == map.registers + hw::BuilderComponent::kRegCtrl && (v & 1) && commands_at_start.empty())
                for (const auto& ch : channels) commands_at_start.push_back(ch->commands_now());
        };
        SC_HAS_PROCESS(CpuTop);
        SC_METHOD(on_interrupt);
        sensitive << builder.irq->posedge_event();
        dont_initialize();
    }
    // The build's figures and the tree, at its interrupt (as platform_top.cpp's frame 0).
    void on_interrupt() {
        if (built) return;
        const hw::HwConfig& e = builder.config();
        std::vector<std::string> names = hw::initiator_names(e);
        names.push_back("cpu");
        build_report = hw::collect_report(builder, channels, names, scene_bytes, builder.started_at_cycle(),
                                          commands_at_start.empty() ? nullptr : &commands_at_start);
        mem::DramChannel& tc = *channels[e.tree_channel];
        tree = mem::read_tree([&](uint64_t off, void* d, uint64_t n) { tc.backdoor_read(tree_offset + off, d, n); });
        built = true;
        built_at = std::chrono::steady_clock::now();
    }
};

// What the CPU platform refuses before it elaborates: the scene, the
// builder's configuration and a memory map that would overlap the core's RAM.
void check_cpu_inputs(const std::vector<core::PrimRef>& prims, const hw::HwConfig& cfg) {
    if (prims.empty()) throw std::invalid_argument("hardware builder: no primitives");
    const auto problems = cfg.problems(prims.size());
    if (!problems.empty()) throw std::invalid_argument("hardware builder: " + problems.front());
    if (uint64_t(cfg.channels()) * cfg.dram.size_bytes > BVH_CPU_RAM_BASE)
        throw std::invalid_argument("--cpu riscv: " + std::to_string(cfg.channels()) + " channels of dram.size_bytes " +
                                    std::to_string(cfg.dram.size_bytes) + " overlap the core's local RAM at " +
                                    std::to_string(BVH_CPU_RAM_BASE));
}

// The rays of the traversal stub, in DRAM for the firmware: origin and direction, six doubles each.
std::vector<double> ray_words_of(const scenes::Scene& scene, const TraversalConfig& rays) {
    core::Aabb truth;
    for (const auto& v : scene.vertices) truth.extend(v);
    std::vector<double> ray_words;
    for_each_traversal_ray(rays, truth, [&](const Ray& r) {
        for (int a = 0; a < 3; ++a) ray_words.push_back(r.origin[a]);
        for (int a = 0; a < 3; ++a) ray_words.push_back(r.dir[a]);
    });
    return ray_words;
}

// Where the core's data lies in the tree channel, above the tree.
struct CoreData {
    uint64_t rays = 0, vertices = 0, indices = 0, results = 0;
};

// The records, as the host stub places them (a boot loader: no simulated
// time); the tree above the scene share in its channel (as
// HostStub::tree_offset(0)), then the core's data: the rays, the mesh and room
// for the results.
CoreData load_memory(CpuTop& top, const std::vector<core::PrimRef>& prims, const mem::ScenePlacement& place,
                     const std::vector<double>& ray_words, const scenes::Scene& scene) {
    const hw::HwConfig& e = top.builder.config();
    const unsigned rec = e.prim_record_bytes, band = mem::sideband_bytes(rec);
    top.scene_bytes = uint64_t(prims.size()) * rec;
    std::vector<uint8_t> raw(rec), side(band ? band : 1);
    for (std::size_t i = 0; i < prims.size(); ++i) {
        mem::encode_prim(prims[i], raw.data(), rec, side.data());
        top.channels[2 * place.pair_of(i)]->backdoor_write(place.index_of(i) * rec, raw.data(), rec,
                                                           band ? side.data() : nullptr);
    }
    top.tree_offset = mem::TreeLayout::align(uint64_t(place.max_count()) * rec);
    uint64_t at = top.tree_offset + mem::TreeLayout::align(mem::TreeLayout::bytes(prims.size()));
    auto region = [&](uint64_t bytes) {
        const uint64_t a = at;
        at += mem::TreeLayout::align(bytes);
        return a;
    };
    const uint64_t ray_count = ray_words.size() / 6;
    CoreData d;
    d.rays = region(ray_words.size() * 8);
    d.vertices = region(scene.vertices.size() * 12);
    d.indices = region(scene.indices.size() * 4);
    d.results = region(ray_count * 16);
    if (at > e.dram.size_bytes)
        throw std::invalid_argument("--cpu riscv: the scene, the tree, the rays and the mesh need " +
                                    std::to_string(at) + " bytes in the tree channel; dram.size_bytes is " +
                                    std::to_string(e.dram.size_bytes));
    mem::DramChannel& tc = *top.channels[e.tree_channel];
    tc.set_footprint_limit(top.tree_offset);
    tc.backdoor_write(d.rays, ray_words.data(), ray_words.size() * 8);
    tc.backdoor_write(d.vertices, scene.vertices.data(), scene.vertices.size() * 12);
    tc.backdoor_write(d.indices, scene.indices.data(), scene.indices.size() * 4);
    return d;
}

// The firmware's boot block: the memory map, the scene's share per RAM pair,
// its box, and where the tree and the core's data lie.
bvh_boot_block boot_block_for(const CpuTop& top, const std::vector<core::PrimRef>& prims,
                              const mem::ScenePlacement& place, const CoreData& d, uint64_t ray_count,
                              uint64_t triangles) {
    const hw::HwConfig& e = top.builder.config();
    bvh_boot_block boot{};
    boot.magic = BVH_BOOT_MAGIC;
    boot.pairs = e.ram_pairs;
    boot.registers = top.map.registers;
    for (unsigned r = 0; r < e.ram_pairs; ++r) {
        boot.scene[r] = top.map.channel(2 * r);
        boot.scratch[r] = top.map.channel(2 * r + 1);
        boot.count[r] = static_cast<uint32_t>(place.count(r));
    }
    const core::Aabb box = core::bounds_of(prims.data(), prims.size());
    const auto f6 = core::to_floats(box);
    std::memcpy(boot.root_box, f6.data(), sizeof boot.root_box);
    const uint64_t base = top.map.channel(e.tree_channel);
    boot.tree = base + top.tree_offset;
    boot.rays = base + d.rays;
    boot.vertices = base + d.vertices;
    boot.indices = base + d.indices;
    boot.results = base + d.results;
    boot.ray_count = static_cast<uint32_t>(ray_count);
    boot.triangles = static_cast<uint32_t>(triangles);
    return boot;
}

// The firmware's per-ray results against the stub's walk and brute force.
void check_ray_results(CpuResult& c, mem::DramChannel& tc, uint64_t res_at, const std::vector<double>& ray_words,
                       const scenes::Scene& scene, const TraversalConfig& rays, const core::Bvh& bvh) {
    const uint64_t ray_count = ray_words.size() / 6, triangles = scene.indices.size() / 3;
    std::vector<uint8_t> results(ray_count * 16);
    tc.backdoor_read(res_at, results.data(), results.size());
    uint64_t fnv = 0xcbf29ce484222325ull, hits = 0;
    for (uint64_t k = 0; k < ray_count; ++k) {
        uint32_t tri;
        double t;
        std::memcpy(&tri, &results[16 * k], 4);
        std::memcpy(&t, &results[16 * k + 8], 8);
        hits += tri != ~0u;
        for (int q = 0; q < 4; ++q) fnv = (fnv ^ ((tri >> (8 * q)) & 0xffu)) * 0x100000001b3ull;
        if (k % std::max(1u, rays.check_every)) continue;
        ++c.checked;
        const Ray r = Ray::make(glm::dvec3(ray_words[6 * k], ray_words[6 * k + 1], ray_words[6 * k + 2]),
                                glm::dvec3(ray_words[6 * k + 3], ray_words[6 * k + 4], ray_words[6 * k + 5]));
        Hit want;
        for (uint32_t id = 0; id < triangles; ++id) closest_hit(r, scene.vertices, scene.indices, id, want);
        const bool got_hit = tri != ~0u;
        if (got_hit != want.hit() || (want.hit() && std::abs(t - want.t) > 1e-9 * want.t)) ++c.mismatches;
    }
    c.stub_hits = trace_in_software(bvh, scene.vertices, scene.indices, rays).hits;
    c.hits_match = c.hits == c.stub_hits && hits == c.hits && fnv == c.checksum && c.mismatches == 0;
}

// The core's own DRAM traffic, apart from the builder's.
void add_core_traffic(cpu::CoreReport& core, const CpuTop& top) {
    const unsigned id = static_cast<unsigned>(hw::initiator_names(top.builder.config()).size());
    uint64_t rd = 0, wr = 0;
    for (const auto& ch : top.channels)
        if (ch->stats().per_initiator.size() > id) {
            rd += ch->stats().per_initiator[id].read;
            wr += ch->stats().per_initiator[id].written;
        }
    core.dram_bytes_read = rd;
    core.dram_bytes_written = wr;
}

}  // namespace

CpuPlatformResult run_cpu_platform(const scenes::Scene& scene, const hw::HwConfig& cfg, const TraversalConfig& rays,
                                   const std::vector<uint8_t>& firmware, const cpu::CoreTiming& timing) {
    if (firmware.empty()) throw std::invalid_argument(kUnavailable);
    const std::vector<core::PrimRef> prims = core::make_prim_refs(scene.vertices, scene.indices);
    check_cpu_inputs(prims, cfg);
    const std::vector<double> ray_words = ray_words_of(scene, rays);
    const uint64_t ray_count = ray_words.size() / 6, triangles = scene.indices.size() / 3;

    const auto t0 = std::chrono::steady_clock::now();
    sim::fresh_simcontext();
    // The builder follows the platform's quantum: its configured one, so it builds as on the standard platform.
    const sc_core::sc_time builder_quantum =
        sc_core::sc_time(cfg.subtree.clock_period_ns, sc_core::SC_NS) * double(cfg.quantum_cycles);
    tlm::tlm_global_quantum::instance().set(builder_quantum);
    struct ResetQuantum {
        ~ResetQuantum() { tlm::tlm_global_quantum::instance().set(sc_core::SC_ZERO_TIME); }
    } reset_quantum;
    sc_core::sc_report_handler::set_actions("bvh/quantum", sc_core::SC_DO_NOTHING);  // said in the JSON instead
    CpuPlatformResult out;
    {
        CpuTop top("platform", cfg, static_cast<uint32_t>(prims.size()), firmware, timing);
        const hw::HwConfig& e = top.builder.config();
        const mem::ScenePlacement place = e.placement(prims.size());
        const CoreData at = load_memory(top, prims, place, ray_words, scene);
        bvh_boot_block boot = boot_block_for(top, prims, place, at, ray_count, triangles);
        std::memcpy(top.core->ram() + (BVH_CPU_BOOT_BLOCK - BVH_CPU_RAM_BASE), &boot, sizeof boot);
        top.t0 = t0;

        sim::simulate_to_end(
            "hardware builder", top.builder.clock(), [&] { return top.built && top.core->finished(); },
            [&] { return top.builder.state(); });
        std::memcpy(&boot, top.core->ram() + (BVH_CPU_BOOT_BLOCK - BVH_CPU_RAM_BASE), sizeof boot);
        const cpu::CoreReport& core = top.core->report();
        if (core.exit_code != BVH_FW_OK)
            throw std::runtime_error("RISC-V firmware exited with code " + std::to_string(core.exit_code) +
                                     " (platform/firmware/boot_block.h BVH_FW_*)");
        out.build.bvh = std::move(top.tree);
        out.build.report = top.build_report;
        out.build.report.primitives = static_cast<uint32_t>(prims.size());
        out.build.report.host_seconds = std::chrono::duration<double>(top.built_at - t0).count();

        CpuResult& c = out.cpu;
        c.core = core;
        c.clock_ns = timing.clock_ns;
        c.cpi = timing.cpi;
        c.builder_quantum = std::to_string(e.quantum_cycles) + " cycles (" + top.builder.quantum_source() + ")";
        c.rays = ray_count;
        c.hits = boot.hits;
        c.nodes_visited = boot.nodes_visited;
        c.triangles_tested = boot.triangles_tested;
        c.checksum = boot.checksum;
        check_ray_results(c, *top.channels[e.tree_channel], at.results, ray_words, scene, rays, out.build.bvh);
        add_core_traffic(c.core, top);
    }
    return out;
}

#endif

}  // namespace bvh::vp
