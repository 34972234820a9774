// The per-frame side of a `bvhsim --frames N` or `--animation` run: the frames
// handed to the platform (an animation's geometry at t = frame / fps), each
// frame's tree checked against the reference builder's for that frame's
// geometry, the software refit of the first frame's tree beside every rebuild,
// and the per-frame report (summary lines, JSON series, the trace's frames.csv).
// Frames are numbered from 1 wherever they are shown (`frame`: the summary, the
// JSON, frames.csv, the trace's instants, the progress line); the platform's
// callbacks number them from 0 (an index), and frame k (from 1) is at
// t = (k - 1) / fps.
#pragma once

#include "core/build_params.h"
#include "core/bvh.h"
#include "core/canonical_tree.h"
#include "scenes/animation/animated_scene.h"
#include "traversal/traversal_stub.h"
#include "vp/platform_top.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace bvh::cli {

struct FrameRecord {
    unsigned frame = 0;   // from 1
    double t = 0;         // seconds into the animation (0 for a static scene)
    uint64_t cycles = 0;  // START to interrupt
    double ms = 0;
    double mb = 0, upload_mb = 0;   // the builder's DRAM traffic, the host's upload
    double sah = 0, refit_sah = 0;  // the rebuilt tree's, frame 1's tree refitted to this frame
    bool equal_to_reference = false;
    std::string difference;  // the first, when not equal
    // Nodes visited per ray: the rebuilt tree by the traversal stub on the
    // platform; the refitted tree in software with the same rays (its counts
    // are the stub's for the same tree: tests/platform checks it).
    double nodes_per_ray = 0, refit_nodes_per_ray = 0;
    uint64_t rays = 0, checked = 0, mismatches = 0;
    std::string first_mismatch;
};

class FrameLog {
public:
    // `animation` null: the static scene rebuilt `count` times.
    FrameLog(const core::BuildParams& params, const vp::TraversalConfig* traversal,
             const scenes::AnimatedScene* animation, double fps, unsigned count);

    // For vp::run_platform: frame k's geometry and the per-tree checks.
    vp::FrameSource source();
    // After the run: each frame's cycles, traffic and traversal.
    void finish(const vp::PlatformResult& run, double clock_ns);

    // The first frame whose tree is not the reference's or whose traversal
    // disagrees with brute force; empty when every frame is right.
    std::string failure() const;

    void print(std::ostream& out) const;      // summary lines
    nlohmann::json json() const;              // the series and its summary
    void write_csv(std::ostream& out) const;  // one row per frame

    const std::vector<FrameRecord>& frames() const { return m_frames; }
    bool per_frame() const { return m_animation || m_count > 1; }

private:
    void on_tree(unsigned frame, const core::Bvh& tree, const std::vector<core::PrimRef>& prims,
                 const scenes::Scene& geometry);

    core::BuildParams m_params;
    std::optional<vp::TraversalConfig> m_traversal;
    const scenes::AnimatedScene* m_animation;
    double m_fps;
    unsigned m_count;
    std::vector<FrameRecord> m_frames;
    core::Bvh m_first_tree;                                 // frame 1's, refitted for each frame
    std::optional<core::CanonicalTree> m_static_reference;  // a static scene's reference, built once
    uint64_t m_run_cycles = 0;                              // first START to last interrupt
    double m_clock_ns = 0;
};

}  // namespace bvh::cli
