#include "cli/frame_log.h"

#include "core/reference_builder.h"
#include "core/refit.h"
#include "core/tree_metrics.h"
#include "report/format.h"
#include "scenes/printable_text.h"
#include "traversal/software_traversal.h"

#include <algorithm>
#include <iomanip>

namespace bvh::cli {
namespace {

struct Spread {
    double min = 0, median = 0, max = 0;
};

Spread spread(std::vector<double> v) {
    if (v.empty()) return {};
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    const double median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    return {v.front(), median, v.back()};
}

template <class F>
Spread spread_of(const std::vector<FrameRecord>& frames, F&& field) {
    std::vector<double> v;
    for (const auto& f : frames) v.push_back(field(f));
    return spread(v);
}

nlohmann::json spread_json(const Spread& s) { return {{"min", s.min}, {"median", s.median}, {"max", s.max}}; }

std::string spread_text(const Spread& s, int decimals) {
    return report::figure(s.min, decimals) + " / " + report::figure(s.median, decimals) + " / " +
           report::figure(s.max, decimals);
}

}  // namespace

FrameLog::FrameLog(const core::BuildParams& params, const vp::TraversalConfig* traversal,
                   const scenes::AnimatedScene* animation, double fps, unsigned count)
    : m_params(params), m_animation(animation), m_fps(fps), m_count(count) {
    if (traversal) m_traversal = *traversal;
}

vp::FrameSource FrameLog::source() {
    vp::FrameSource s;
    s.count = m_count;
    if (m_animation) s.scene = [this](unsigned frame) { return m_animation->at(double(frame) / m_fps); };
    // A single static frame is checked by the command as before (one reference build, not two).
    if (!per_frame()) return s;
    s.on_tree = [this](unsigned frame, const core::Bvh& tree, const std::vector<core::PrimRef>& prims,
                       const scenes::Scene& geometry) { on_tree(frame, tree, prims, geometry); };
    return s;
}

void FrameLog::on_tree(unsigned frame, const core::Bvh& tree, const std::vector<core::PrimRef>& prims,
                       const scenes::Scene& geometry) {
    FrameRecord r;
    r.frame = frame + 1;  // numbered from 1, as everywhere frames are shown (README "Animations")
    r.t = m_animation ? double(frame) / m_fps : 0.0;
    // DESIGN.md invariant 1, frame by frame: a static scene's reference is the same every frame.
    const core::CanonicalTree got = core::canonical_form(tree);
    core::CanonicalTree want;
    if (!m_animation && m_static_reference) {
        want = *m_static_reference;
    } else {
        want = core::canonical_form(core::build_reference(prims, m_params));
        if (!m_animation) m_static_reference = want;
    }
    r.equal_to_reference = got == want;
    if (!r.equal_to_reference) r.difference = core::first_difference(want, got);
    r.sah = core::measure_tree(tree, m_params).sah_cost;
    if (frame == 0) m_first_tree = tree;
    const core::Bvh refitted = frame == 0 ? tree : core::refit(m_first_tree, prims);
    r.refit_sah = core::measure_tree(refitted, m_params).sah_cost;
    if (m_traversal)
        r.refit_nodes_per_ray =
            vp::trace_in_software(refitted, geometry.vertices, geometry.indices, *m_traversal).nodes_per_ray();
    m_frames.push_back(r);
}

void FrameLog::finish(const vp::PlatformResult& run, double clock_ns) {
    m_clock_ns = clock_ns;
    for (std::size_t k = 0; k < m_frames.size() && k < run.frames.size(); ++k) {
        const vp::FrameFigures& f = run.frames[k];
        FrameRecord& r = m_frames[k];
        r.cycles = f.done_cycle - f.start_cycle;
        r.ms = f.milliseconds(clock_ns);
        r.mb = double(f.bytes_read + f.bytes_written) / 1e6;
        r.upload_mb = double(f.upload_bytes) / 1e6;
        r.rays = f.traversal.rays;
        r.checked = f.traversal.checked;
        r.mismatches = f.traversal.mismatches;
        r.first_mismatch = f.traversal.first_mismatch;
        r.nodes_per_ray = r.rays ? double(f.traversal.nodes_visited) / double(r.rays) : 0.0;
    }
    if (!run.frames.empty()) m_run_cycles = run.frames.back().done_cycle - run.frames.front().start_cycle;
}

std::string FrameLog::failure() const {
    for (const auto& f : m_frames) {
        if (!f.equal_to_reference)
            return "frame " + std::to_string(f.frame) +
                   ": the hw builder's tree differs from the reference builder's: " + f.difference;
        if (f.mismatches)
            return "frame " + std::to_string(f.frame) + ": traversal stub: " + std::to_string(f.mismatches) + " of " +
                   std::to_string(f.checked) + " checked rays disagree with brute force; " + f.first_mismatch;
    }
    if (per_frame() && m_frames.size() != m_count)
        return std::to_string(m_frames.size()) + " of " + std::to_string(m_count) + " frames' trees were checked";
    return {};
}

void FrameLog::print(std::ostream& out) const {
    if (m_frames.empty()) return;
    const Spread ms = spread_of(m_frames, [](const FrameRecord& f) { return f.ms; });
    const Spread mb = spread_of(m_frames, [](const FrameRecord& f) { return f.mb; });
    const Spread sah = spread_of(m_frames, [](const FrameRecord& f) { return f.sah; });
    const Spread refit = spread_of(m_frames, [](const FrameRecord& f) { return f.refit_sah; });
    out << "  frames              " << m_frames.size();
    if (m_animation)
        out << " at " << report::figure(m_fps, 2) << " fps of animation '"
            << scenes::printable(m_animation->animation()) << "' (t = 0 to " << report::figure(m_frames.back().t, 3)
            << " s; the clip ends at " << report::figure(m_animation->end_seconds(), 3)
            << " s, after which its last pose is held)";
    else
        out << " rebuilds of the same scene";
    out << "; every tree equal to the reference builder's for its frame\n";
    const double run_ms = double(m_run_cycles) * m_clock_ns * 1e-6;
    out << "  per frame           build " << spread_text(ms, 3) << " ms, DRAM " << spread_text(mb, 2)
        << " MB (min / median / max); sustains " << report::figure(ms.max > 0 ? 1000.0 / ms.max : 0.0, 1)
        << " frames/s (the slowest build), "
        << report::figure(run_ms > 0 ? 1000.0 * double(m_frames.size()) / run_ms : 0.0, 1)
        << " over the run (first START to last interrupt, uploads and traversals beside)\n";
    const FrameRecord& last = m_frames.back();
    out << "  rebuild vs refit    SAH rebuilt " << spread_text(sah, 2) << ", frame 1's tree refitted "
        << spread_text(refit, 2) << "; last frame " << report::figure(last.sah, 3) << " against "
        << report::figure(last.refit_sah, 3) << " (" << (last.refit_sah > last.sah ? "+" : "")
        << report::figure(last.sah > 0 ? 100.0 * (last.refit_sah / last.sah - 1.0) : 0.0, 1) << " %)\n";
    if (m_traversal) {
        const Spread npr = spread_of(m_frames, [](const FrameRecord& f) { return f.nodes_per_ray; });
        const Spread rnpr = spread_of(m_frames, [](const FrameRecord& f) { return f.refit_nodes_per_ray; });
        uint64_t checked = 0;
        for (const auto& f : m_frames) checked += f.checked;
        out << "                      nodes per ray rebuilt " << spread_text(npr, 1) << " (traversal stub), refitted "
            << spread_text(rnpr, 1) << " (software, same rays); " << checked
            << " rays checked against brute force over the frames, 0 mismatches\n";
    }
}

nlohmann::json FrameLog::json() const {
    nlohmann::json series = nlohmann::json::array();
    for (const auto& f : m_frames) {
        nlohmann::json j = {{"frame", f.frame},
                            {"t", f.t},
                            {"cycles", f.cycles},
                            {"ms", f.ms},
                            {"mb", f.mb},
                            {"upload_mb", f.upload_mb},
                            {"sah", f.sah},
                            {"refit_sah", f.refit_sah},
                            {"equal_to_reference", f.equal_to_reference}};
        if (m_traversal) {
            j["nodes_per_ray"] = f.nodes_per_ray;
            j["refit_nodes_per_ray"] = f.refit_nodes_per_ray;
            j["rays"] = f.rays;
            j["checked"] = f.checked;
            j["mismatches"] = f.mismatches;
        }
        series.push_back(j);
    }
    const Spread ms = spread_of(m_frames, [](const FrameRecord& f) { return f.ms; });
    const double run_ms = double(m_run_cycles) * m_clock_ns * 1e-6;
    nlohmann::json out = {{"count", m_frames.size()},
                          {"build_ms", spread_json(ms)},
                          {"mb", spread_json(spread_of(m_frames, [](const FrameRecord& f) { return f.mb; }))},
                          {"frames_per_second_slowest", ms.max > 0 ? 1000.0 / ms.max : 0.0},
                          {"frames_per_second_run", run_ms > 0 ? 1000.0 * double(m_frames.size()) / run_ms : 0.0},
                          {"series", series}};
    if (m_animation) {
        out["animation"] = m_animation->animation();
        out["fps"] = m_fps;
        out["clip_end_seconds"] = m_animation->end_seconds();
    }
    return out;
}

void FrameLog::write_csv(std::ostream& out) const {
    out << "frame,t,cycles,ms,mb,upload_mb,sah,refit_sah,nodes_per_ray,refit_nodes_per_ray,mismatches\n";
    out << std::setprecision(9);
    for (const auto& f : m_frames)
        out << f.frame << ',' << f.t << ',' << f.cycles << ',' << f.ms << ',' << f.mb << ',' << f.upload_mb << ','
            << f.sah << ',' << f.refit_sah << ',' << f.nodes_per_ray << ',' << f.refit_nodes_per_ray << ','
            << f.mismatches << '\n';
}

}  // namespace bvh::cli
