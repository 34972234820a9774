#include "traversal/traversal_stub.h"

#include "memory/tree_layout.h"

#include <algorithm>
#include <cstring>
#include <sstream>

namespace bvh::vp {

TraversalStub::TraversalStub(const sc_core::sc_module_name& name, const TraversalConfig& cfg,
                             const sim::ClockDomain& clk, unsigned initiator, uint64_t tree_base,
                             const std::vector<glm::vec3>& vertices, const std::vector<uint32_t>& indices,
                             uint32_t max_read_bytes)
    : sc_core::sc_module(name),
      mem("mem", initiator),
      m_cfg(cfg),
      m_clk(clk),
      m_base(tree_base),
      m_max_read(std::max<uint32_t>(4, max_read_bytes / 4 * 4)),
      m_vertices(&vertices),
      m_indices(&indices),
      m_quantum(clk.cycles(cfg.quantum_cycles)) {
    SC_HAS_PROCESS(TraversalStub);
    SC_THREAD(run);
}

void TraversalStub::fetch(uint64_t offset, void* data, uint32_t bytes) {
    // A dependent load: the next one is issued when this one's data is back. A
    // large leaf's IDs take several reads, none longer than the channel's burst.
    auto* out = static_cast<uint8_t*>(data);
    for (uint32_t done = 0; done < bytes;) {
        const uint32_t n = std::min(m_max_read, bytes - done);
        m_quantum.set(mem.read(m_base + offset + done, out + done, n, m_quantum.get_local_time()));
        m_report.bytes_read += n;
        ++m_report.reads;
        if (m_progress) sim::RunProgress::store(m_progress->tree_reads, m_report.reads);
        done += n;
        // Keep within a quantum of simulation time, within one read while a build runs.
        if (m_quantum.need_sync() || (m_build_running && m_quantum.get_local_time() > sc_core::SC_ZERO_TIME))
            m_quantum.sync();
    }
}

void for_each_traversal_ray(const TraversalConfig& cfg, const core::Aabb& box,
                            const std::function<void(const Ray&)>& visit) {
    // Rays are made as they are traced, so their number costs time, not memory.
    const glm::dvec3 lo(box.lo), hi(box.hi), centre = (lo + hi) * 0.5;
    const glm::dvec3 ext = hi - lo;
    const double radius = std::max(1e-30, 0.5 * std::sqrt(ext.x * ext.x + ext.y * ext.y + ext.z * ext.z));
    // Camera on a diagonal, looking at the centre, its view covering the bounding sphere.
    const glm::dvec3 eye = centre + glm::dvec3(0.6, 0.5, 0.62) * (3.0 * radius);
    glm::dvec3 fwd = centre - eye;
    fwd /= std::sqrt(fwd.x * fwd.x + fwd.y * fwd.y + fwd.z * fwd.z);
    glm::dvec3 right(fwd.z, 0.0, -fwd.x);
    right /= std::max(1e-300, std::sqrt(right.x * right.x + right.z * right.z));
    const glm::dvec3 up(right.y * fwd.z - right.z * fwd.y, right.z * fwd.x - right.x * fwd.z,
                        right.x * fwd.y - right.y * fwd.x);
    for (unsigned y = 0; y < cfg.height; ++y)
        for (unsigned x = 0; x < cfg.width; ++x) {
            const double u = (x + 0.5) / cfg.width * 2.0 - 1.0, v = (y + 0.5) / cfg.height * 2.0 - 1.0;
            visit(Ray::make(eye, fwd + right * (0.4 * u) + up * (0.4 * v)));
        }
    // Random rays between points of the box (splitmix64: the same rays everywhere).
    uint64_t s = cfg.seed;
    auto next = [&s] {
        uint64_t z = (s += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return double((z ^ (z >> 31)) >> 11) * (1.0 / 9007199254740992.0);
    };
    for (unsigned i = 0; i < cfg.random_rays; ++i) {
        const glm::dvec3 a = lo + ext * glm::dvec3(next(), next(), next());
        const glm::dvec3 b = lo + ext * glm::dvec3(next(), next(), next());
        if (a == b) continue;
        visit(Ray::make(a, b - a));
    }
}

Hit TraversalStub::trace(const Ray& r) {
    Hit best;
    std::vector<uint32_t> stack{0};
    uint8_t rec[mem::TreeLayout::kNodeBytes];
    while (!stack.empty()) {
        const uint32_t i = stack.back();
        stack.pop_back();
        if (i >= m_nodes) break;  // a corrupt index: the check will tell
        fetch(mem::TreeLayout::kHeaderBytes + uint64_t(i) * mem::TreeLayout::kNodeBytes, rec, sizeof rec);
        ++m_report.nodes_visited;
        const mem::TreeLayout::NodeWords node = mem::TreeLayout::decode_node(rec);
        const uint32_t a = node.a, b = node.b;
        double t_near;
        if (!intersect_box(r, node.box, best.t, t_near)) continue;
        if (node.leaf()) {
            const uint32_t count = node.leaf_count();
            if (uint64_t(a) + count > m_prims) continue;
            std::vector<uint32_t> ids(count);
            fetch(m_ids_offset + uint64_t(a) * 4, ids.data(), count * 4);
            for (uint32_t id : ids) {
                if (id >= m_indices->size() / 3) continue;
                ++m_report.triangles_tested;
                closest_hit(r, *m_vertices, *m_indices, id, best);
            }
        } else {
            stack.push_back(b);
            stack.push_back(a);
        }
    }
    return best;
}

Hit TraversalStub::brute_force(const Ray& r) const {
    Hit best;
    const std::size_t n = m_indices->size() / 3;
    for (uint32_t id = 0; id < n; ++id) closest_hit(r, *m_vertices, *m_indices, id, best);
    return best;
}

void TraversalStub::enqueue(uint64_t tree_address, const std::vector<glm::vec3>* vertices,
                            const std::vector<uint32_t>* indices) {
    m_queue.push_back({tree_address, vertices, indices});
    m_queued.notify(sc_core::SC_ZERO_TIME);
}

void TraversalStub::run() {
    if (m_expected == 0) {
        if (m_start) sc_core::wait(*m_start);
        trace_pass();
        m_finished = true;
        m_done.notify(sc_core::SC_ZERO_TIME);
        return;
    }
    for (unsigned p = 0; p < m_expected; ++p) {
        while (m_queue.empty()) sc_core::wait(m_queued);
        const Pending next = m_queue.front();
        m_queue.erase(m_queue.begin());
        m_base = next.tree;
        m_vertices = next.vertices;
        m_indices = next.indices;
        m_report = TraversalReport{};
        m_nodes = m_prims = m_ids_offset = 0;
        trace_pass();
        m_passes.push_back(m_report);
        if (p + 1 == m_expected) m_finished = true;
        m_done.notify(sc_core::SC_ZERO_TIME);
    }
}

void TraversalStub::trace_pass() {
    m_report.start_cycle = m_clk.now();
    uint32_t h[16];
    fetch(0, h, sizeof h);
    m_nodes = h[0] == mem::TreeLayout::kMagic ? h[2] : 0;
    m_prims = h[3];
    m_ids_offset = h[6];
    if (!m_nodes) {
        m_report.first_mismatch = "no valid tree header in DRAM";
        ++m_report.mismatches;
    }
    // Rays from the true scene bounds (the host knows its scene), not the tree's.
    core::Aabb truth;
    for (const auto& v : *m_vertices) truth.extend(v);
    uint64_t k = 0;
    for_each_traversal_ray(m_cfg, truth, [&](const Ray& ray) {
        if (!m_nodes) return;
        const Hit got = trace(ray);
        ++m_report.rays;
        m_report.hits += got.hit();
        if (k++ % std::max(1u, m_cfg.check_every)) return;
        ++m_report.checked;
        const Hit want = brute_force(ray);
        // Two triangles may share the closest distance (a shared edge): compare distances.
        const bool same = got.hit() == want.hit() && (!want.hit() || std::abs(got.t - want.t) <= 1e-9 * want.t);
        if (!same) {
            if (!m_report.mismatches) {
                std::ostringstream s;
                s << "ray " << k - 1 << ": tree gives "
                  << (got.hit() ? "triangle " + std::to_string(got.triangle) : "no hit") << ", brute force "
                  << (want.hit() ? "triangle " + std::to_string(want.triangle) : "no hit");
                m_report.first_mismatch = s.str();
            }
            ++m_report.mismatches;
        }
    });
    m_quantum.sync();
    m_report.end_cycle = m_clk.now();
}

}  // namespace bvh::vp
