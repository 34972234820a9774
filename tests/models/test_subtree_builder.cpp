// The whole subtree builder against the reference builder (DESIGN.md
// invariant 1), and its timing held to inequalities.
#include "core/bvh_validate.h"
#include "core/canonical_tree.h"
#include "core/reference_builder.h"
#include "core/tree_metrics.h"
#include "subtree/subtree_run.h"
#include "../core/test_util.h"

#include <gtest/gtest.h>

using namespace bvh;

namespace {

hw::SubtreeConfig config(unsigned P, unsigned T, unsigned B, hw::Fidelity f) {
    hw::SubtreeConfig c;
    c.partitioning_units = P;
    c.threads = T;
    c.build.bins = B;
    c.fidelity = f;
    return c;
}

void expect_same_tree(const std::vector<core::PrimRef>& prims, const hw::SubtreeConfig& cfg) {
    const core::CanonicalTree ref = core::canonical_form(core::build_reference(prims, cfg.build));
    const hw::SubtreeResult r = hw::run_subtree(prims, cfg);
    const core::ValidationReport v = core::validate(r.bvh, prims, cfg.build);
    EXPECT_TRUE(v.ok()) << (v.ok() ? "" : v.errors.front());
    EXPECT_EQ(core::first_difference(ref, core::canonical_form(r.bvh)), "")
        << "P=" << cfg.partitioning_units << " T=" << cfg.threads << " B=" << cfg.build.bins << " "
        << hw::to_string(cfg.fidelity);
}

}  // namespace

TEST(SubtreeBuilder, SmokeRandomSoup) {
    const auto prims = test::random_soup(3000, 1);
    for (auto f : {hw::Fidelity::transaction, hw::Fidelity::detailed}) expect_same_tree(prims, config(4, 8, 16, f));
}
