// The whole builder (upper builder, DRAM, S subtree builders, tree writer)
// against the reference builder, with the tree read back from DRAM.
#include "core/bvh_validate.h"
#include "core/canonical_tree.h"
#include "core/reference_builder.h"
#include "scenes/builtin_scenes.h"
#include "scenes/gltf_loader.h"
#include "upper/hw_run.h"

#include <gtest/gtest.h>

#include <filesystem>

using namespace bvh;

namespace {

std::string shared(const std::string& file) { return std::string(BVHSIM_SHARED_SCENES) + "/" + file; }

std::vector<core::PrimRef> prims_of(const std::string& scene) {
    const bool file = scene.size() > 4 && scene.substr(scene.size() - 4) == ".glb";
    const scenes::Scene s = file ? scenes::load_gltf(shared(scene)) : scenes::load_scene(scene);
    return core::make_prim_refs(s.vertices, s.indices);
}

hw::HwConfig config(unsigned S, unsigned R, hw::Fidelity f) {
    hw::HwConfig c;
    c.subtree_builders = S;
    c.ram_pairs = R;
    c.subtree.fidelity = f;
    return c;
}

void expect_reference_tree(const std::vector<core::PrimRef>& prims, const hw::HwConfig& cfg,
                           const core::CanonicalTree& ref) {
    const hw::HwResult r = hw::run_hw(prims, cfg);
    const core::ValidationReport v = core::validate(r.bvh, prims, cfg.subtree.build);
    ASSERT_TRUE(v.ok()) << v.errors.front();
    ASSERT_EQ(core::first_difference(ref, core::canonical_form(r.bvh)), "")
        << "S=" << cfg.subtree_builders << " R=" << cfg.ram_pairs << " " << hw::to_string(cfg.subtree.fidelity);
}

}  // namespace

TEST(HwBuilder, SmokeLegocar) {
    if (!std::filesystem::exists(shared("legocar_tinybvh.glb"))) GTEST_SKIP();
    const auto prims = prims_of("legocar_tinybvh.glb");
    const core::CanonicalTree ref = core::canonical_form(core::build_reference(prims, core::BuildParams{}));
    expect_reference_tree(prims, config(2, 2, hw::Fidelity::transaction), ref);
}
