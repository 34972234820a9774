#include "core/bvh_validate.h"
#include "core/canonical_tree.h"
#include "core/reference_builder.h"
#include "report/tree_json.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cfloat>
#include <sstream>

using namespace bvh;

namespace {
std::vector<core::PrimRef> soup(std::size_t n) {
    std::vector<core::PrimRef> out;
    uint64_t s = 12345;
    auto next = [&s] {
        s = s * 6364136223846793005ull + 1442695040888963407ull;
        return float(s >> 40) / float(1 << 24);
    };
    for (uint32_t i = 0; i < n; ++i) {
        const glm::vec3 c(next() * 3.0f - 1.1f, next() * 1e-3f, next() * 7.7f);
        out.push_back({core::Aabb{c, c + glm::vec3(next(), next(), next()) * 0.01f}, i});
    }
    return out;
}
}  // namespace

TEST(TreeJson, RoundTripsBitExactly) {
    const auto prims = soup(3000);
    const core::Bvh bvh = core::build_reference(prims, core::BuildParams{});
    std::ostringstream out;
    report::write_tree_json(out, bvh, prims.size());
    std::size_t tris = 0;
    const core::Bvh back = report::read_tree_json(out.str(), &tris);
    EXPECT_EQ(tris, prims.size());
    EXPECT_EQ(core::first_difference(core::canonical_form(bvh), core::canonical_form(back)), "");
    EXPECT_TRUE(core::validate(back, prims, core::BuildParams{}).ok());
}

TEST(TreeJson, FollowsTheDocumentedSchema) {
    const auto prims = soup(50);
    const core::Bvh bvh = core::build_reference(prims, core::BuildParams{});
    std::ostringstream out;
    report::write_tree_json(out, bvh, prims.size());
    const auto j = nlohmann::json::parse(out.str());
    EXPECT_EQ(j["format"], "bvhsim-tree-1");
    EXPECT_EQ(j["triangles"], 50);
    EXPECT_EQ(j["root"], 0);
    ASSERT_EQ(j["nodes"].size(), bvh.nodes.size());
    const auto& root = j["nodes"][0];
    EXPECT_TRUE(root.contains("left") && root.contains("right") && !root.contains("prims"));
    EXPECT_EQ(root["min"].size(), 3u);
    std::size_t prims_seen = 0;
    for (const auto& n : j["nodes"])
        if (n.contains("prims")) prims_seen += n["prims"].size();
    EXPECT_EQ(prims_seen, 50u);
}

TEST(TreeJson, ExtremeFloatsSurvive) {
    core::Bvh bvh;
    bvh.nodes.push_back(
        core::BvhNode{core::Aabb{glm::vec3(-FLT_MAX, FLT_MIN / 4, 1e-30f), glm::vec3(FLT_MAX, 1e30f, 0.1f)}});
    bvh.nodes[0].count = 1;
    bvh.prim_ids = {0};
    std::ostringstream out;
    report::write_tree_json(out, bvh, 1);
    const core::Bvh back = report::read_tree_json(out.str());
    EXPECT_EQ(back.nodes[0].box, bvh.nodes[0].box);
}

TEST(TreeJson, RejectsOtherDocuments) {
    EXPECT_THROW(report::read_tree_json(R"({"format": "other", "root": 0, "nodes": []})"), std::runtime_error);
    EXPECT_ANY_THROW(report::read_tree_json("{not json"));
}
