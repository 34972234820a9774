// The virtual platform with a processor instead of the host stub (issue 22):
// the DRAM channels and the builder's registers on the router as in
// platform_top.h, a RISC-V core (cpu/riscv_core.h) on the same router, and
// its firmware (platform/firmware/: the builder's driver and a traversal
// kernel). Before the core starts, the platform puts the scene's primitive
// records, the traversal stub's rays and the mesh into DRAM (a boot loader's
// work, zero simulated time) and the addresses into the boot block; the
// firmware programs the builder, sleeps in wfi until its interrupt and traces
// the rays through the tree it built. tlm_global_quantum is set to the
// builder's quantum (upper.quantum_cycles), so the builder runs as on the
// standard platform; the build's figures are the builder's alone, the core's
// own DRAM traffic is in `cpu`.
#pragma once

#include "cpu/riscv_core.h"
#include "results/hw_results.h"
#include "scenes/scene.h"
#include "traversal/traversal_config.h"

#include <cstdint>
#include <string>
#include <vector>

namespace bvh::vp {

struct CpuResult {
    cpu::CoreReport core;
    std::string isa = "rv64imafdc";
    double clock_ns = 0;
    unsigned cpi = 0;
    uint64_t rays = 0, hits = 0, nodes_visited = 0, triangles_tested = 0, checksum = 0;
    uint64_t stub_hits = 0;                // the traversal stub's walk (software_traversal.h) over the same tree
    uint64_t checked = 0, mismatches = 0;  // every check_every-th ray against brute force
    bool hits_match = false;               // hits == stub_hits, no mismatch, and the checksum the firmware's
    std::string builder_quantum;           // what the builder followed
};

struct CpuPlatformResult {
    hw::HwResult build;
    CpuResult cpu;
};

// The built-in firmware, or the test firmware that writes a COUNT the builder
// refuses; empty when this bvhsim was configured without the cross compiler.
const std::vector<uint8_t>& firmware_image(bool bad_count = false);
bool cpu_available();

// Throws std::invalid_argument for a scene that does not fit, std::runtime_error
// for a simulation failure (the component's error report named) or a firmware
// that exits with an error code.
CpuPlatformResult run_cpu_platform(const scenes::Scene& scene, const hw::HwConfig& cfg, const TraversalConfig& rays,
                                   const std::vector<uint8_t>& firmware, const cpu::CoreTiming& timing = {});

}  // namespace bvh::vp
