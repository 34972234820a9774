#include "core/bvh_validate.h"

#include <sstream>

namespace bvh::core {

namespace {

class Checker {
public:
    Checker(const Bvh& bvh, const std::vector<PrimRef>& prims, const BuildParams& params, ValidationReport& r)
        : m_bvh(bvh), m_prims(prims), m_params(params), m_r(r) {}

    void run() {
        if (m_bvh.nodes.empty()) return fail("tree has no nodes");
        if (m_bvh.root >= m_bvh.nodes.size()) return fail("root index out of range");
        std::vector<uint8_t> node_seen(m_bvh.nodes.size(), 0);
        std::vector<uint32_t> prim_seen(m_prims.size(), 0);
        std::vector<uint32_t> stack{m_bvh.root};
        node_seen[m_bvh.root] = 1;
        while (!stack.empty()) {
            const uint32_t i = stack.back();
            stack.pop_back();
            const BvhNode& n = m_bvh.nodes[i];
            if (n.is_leaf()) {
                check_leaf(i, n, prim_seen);
                continue;
            }
            for (uint32_t c : {n.left, n.right}) {
                if (c >= m_bvh.nodes.size()) {
                    fail(node_msg(i) << "child index " << c << " out of range");
                    continue;
                }
                if (node_seen[c]++) {
                    fail(node_msg(i) << "child " << c << " reached twice (not a tree)");
                    continue;
                }
                if (!n.box.contains(m_bvh.nodes[c].box))
                    fail(node_msg(i) << "child " << c << " box not inside the parent box");
                stack.push_back(c);
            }
        }
        for (std::size_t p = 0; p < prim_seen.size(); ++p)
            if (prim_seen[p] != 1)
                fail(std::ostringstream() << "primitive " << p << " appears " << prim_seen[p] << " times");
        for (std::size_t i = 0; i < node_seen.size(); ++i)
            if (!node_seen[i]) fail(node_msg(i) << "not reachable from the root");
    }

private:
    void check_leaf(uint32_t i, const BvhNode& n, std::vector<uint32_t>& prim_seen) {
        if (n.count == 0) return fail(node_msg(i) << "empty leaf");
        if (uint64_t(n.first) + n.count > m_bvh.prim_ids.size())
            return fail(node_msg(i) << "primitive range out of bounds");
        bool identical = true;
        const PrimRef* first = nullptr;
        for (uint32_t k = 0; k < n.count; ++k) {
            const uint32_t id = m_bvh.prim_ids[n.first + k];
            if (id >= m_prims.size()) {
                fail(node_msg(i) << "primitive id " << id << " out of range");
                continue;
            }
            ++prim_seen[id];
            const PrimRef& p = m_prims[id];
            if (!n.box.contains(p.box)) fail(node_msg(i) << "primitive " << id << " outside the leaf box");
            if (!first)
                first = &p;
            else if (p.centre_half() != first->centre_half())
                identical = false;
        }
        if (n.count > m_params.max_leaf) {
            if (identical)
                ++m_r.oversize_leaves;
            else
                fail(node_msg(i) << n.count << " primitives with distinct centres in a leaf (max " << m_params.max_leaf
                                 << ")");
        }
    }

    std::ostringstream node_msg(std::size_t i) {
        std::ostringstream s;
        s << "node " << i << ": ";
        return s;
    }
    void fail(const std::string& msg) {
        if (m_r.errors.size() < ValidationReport::kMaxErrors)
            m_r.errors.push_back(msg);
        else if (m_r.errors.size() == ValidationReport::kMaxErrors)
            m_r.errors.push_back("... more errors");
    }
    void fail(const std::ostream& s) { fail(static_cast<const std::ostringstream&>(s).str()); }

    const Bvh& m_bvh;
    const std::vector<PrimRef>& m_prims;
    const BuildParams& m_params;
    ValidationReport& m_r;
};

}  // namespace

ValidationReport validate(const Bvh& bvh, const std::vector<PrimRef>& prims, const BuildParams& params) {
    ValidationReport r;
    Checker(bvh, prims, params, r).run();
    return r;
}

}  // namespace bvh::core
