// Tests of scenes/animation: the sampler's interpolation modes, node
// animation, morph targets and skins on small glTF files written here, worked
// out by hand; the refusals of malformed animation data; the shared animated
// scenes.
#include "scenes/animation/animated_scene.h"
#include "scenes/animation/animation_sampler.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>

namespace {

using json = nlohmann::json;
using bvh::scenes::AnimatedScene;
using bvh::scenes::SceneError;
using namespace bvh::scenes::anim;

constexpr int kU8 = 5121, kF32 = 5126;

std::string base64(const std::string& d) {
    static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < d.size(); i += 3) {
        const uint32_t n = uint32_t(uint8_t(d[i])) << 16 | (i + 1 < d.size() ? uint32_t(uint8_t(d[i + 1])) << 8 : 0) |
                           (i + 2 < d.size() ? uint32_t(uint8_t(d[i + 2])) : 0);
        out += t[n >> 18 & 63];
        out += t[n >> 12 & 63];
        out += i + 1 < d.size() ? t[n >> 6 & 63] : '=';
        out += i + 2 < d.size() ? t[n & 63] : '=';
    }
    return out;
}

// A glTF with one triangle (0,0,0) (1,0,0) (0,1,0) in node 0; accessors added
// by the tests, the buffer a data: URI.
struct Gltf {
    json doc;
    std::string bin;
    Gltf() {
        doc = {{"asset", {{"version", "2.0"}}}, {"bufferViews", json::array()}, {"accessors", json::array()}};
        const int pos = floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
        doc["meshes"] = json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", pos}}}}})}}});
        doc["nodes"] = json::array({{{"mesh", 0}}});
        doc["scenes"] = json::array({{{"nodes", {0}}}});
        doc["scene"] = 0;
    }
    int add(const void* data, std::size_t bytes, json accessor) {
        while (bin.size() % 4) bin.push_back('\0');
        doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", bytes}});
        bin.append(static_cast<const char*>(data), bytes);
        accessor["bufferView"] = doc["bufferViews"].size() - 1;
        doc["accessors"].push_back(accessor);
        return int(doc["accessors"].size() - 1);
    }
    int floats(const std::vector<float>& v, const std::string& type) {
        const std::size_t n = type == "SCALAR" ? 1 : type == "VEC3" ? 3 : type == "VEC4" ? 4 : 16;
        return add(v.data(), v.size() * 4, {{"componentType", kF32}, {"count", v.size() / n}, {"type", type}});
    }
    int bytes(const std::vector<uint8_t>& v) {
        return add(v.data(), v.size(), {{"componentType", kU8}, {"count", v.size() / 4}, {"type", "VEC4"}});
    }
    // An animation of one channel; returns its index.
    int animate(int node, const std::string& path, const std::vector<float>& times, const std::vector<float>& values,
                const std::string& type, const std::string& interpolation = "LINEAR", const std::string& name = "") {
        const int in = floats(times, "SCALAR"), out = floats(values, type);
        json a = {{"samplers", json::array({{{"input", in}, {"output", out}, {"interpolation", interpolation}}})},
                  {"channels", json::array({{{"sampler", 0}, {"target", {{"node", node}, {"path", path}}}}})}};
        if (!name.empty()) a["name"] = name;
        doc["animations"].push_back(a);
        return int(doc["animations"].size() - 1);
    }
    AnimatedScene load(const std::string& animation = "0", std::vector<std::string>* warnings = nullptr) const {
        json d = doc;
        d["buffers"] =
            json::array({{{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + base64(bin)}}});
        const std::string text = d.dump();
        return bvh::scenes::load_animated_gltf_from_memory(text.data(), text.size(), "test.gltf", animation, warnings);
    }
};

void expect_vertex(const bvh::scenes::Scene& s, std::size_t v, float x, float y, float z, float tol = 1e-6f) {
    ASSERT_LT(v, s.vertices.size());
    EXPECT_NEAR(s.vertices[v].x, x, tol) << "vertex " << v;
    EXPECT_NEAR(s.vertices[v].y, y, tol) << "vertex " << v;
    EXPECT_NEAR(s.vertices[v].z, z, tol) << "vertex " << v;
}

void expect_refused(const Gltf& g, const std::string& part, const std::string& animation = "0") {
    try {
        g.load(animation).at(0.0);
        ADD_FAILURE() << "accepted; expected a refusal with '" << part << "'";
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
        EXPECT_EQ(std::string(e.what()).rfind("test.gltf: ", 0), 0u) << e.what();
    }
}

// ---------------------------------------------------------------------------
// The sampler alone.

TEST(Sampler, StepHoldsTheEarlierKeyframe) {
    Sampler s{{0, 1, 2}, {10, 20, 40}, 1, Interpolation::step};
    EXPECT_EQ(sample(s, 0.0)[0], 10);
    EXPECT_EQ(sample(s, 0.99)[0], 10);
    EXPECT_EQ(sample(s, 1.0)[0], 20);
    EXPECT_EQ(sample(s, 1.5)[0], 20);
    EXPECT_EQ(sample(s, 7.0)[0], 40);   // after the end: the last value
    EXPECT_EQ(sample(s, -1.0)[0], 10);  // before the start: the first
}

TEST(Sampler, LinearInterpolatesEachComponent) {
    Sampler s{{1, 3}, {0, 10, -4, 2, 20, 4}, 3, Interpolation::linear};
    const auto v = sample(s, 1.5);  // u = 0.25
    EXPECT_DOUBLE_EQ(v[0], 0.5);
    EXPECT_DOUBLE_EQ(v[1], 12.5);
    EXPECT_DOUBLE_EQ(v[2], -2.0);
}

TEST(Sampler, LinearRotationSlerpsTheShortWay) {
    // Identity to 180 degrees about z: half way is 90 degrees, (0, 0, sin 45, cos 45).
    Sampler s{{0, 1}, {0, 0, 0, 1, 0, 0, 1, 0}, 4, Interpolation::linear, true};
    const double h = std::sqrt(0.5);
    auto v = sample(s, 0.5);
    EXPECT_NEAR(v[2], h, 1e-12);
    EXPECT_NEAR(v[3], h, 1e-12);
    // A quarter: 45 degrees, (0, 0, sin 22.5, cos 22.5) (a lerp would give 0.316, 0.949).
    v = sample(s, 0.25);
    EXPECT_NEAR(v[2], std::sin(M_PI / 8), 1e-12);
    EXPECT_NEAR(v[3], std::cos(M_PI / 8), 1e-12);
    // The same end rotation given as -q: the short way still passes through +45 degrees.
    Sampler n{{0, 1}, {0, 0, 0, 1, 0, 0, -1, -0.0}, 4, Interpolation::linear, true};
    v = sample(n, 0.25);
    EXPECT_NEAR(std::fabs(v[2]), std::sin(M_PI / 8), 1e-12);
    EXPECT_NEAR(std::fabs(v[3]), std::cos(M_PI / 8), 1e-12);
}

TEST(Sampler, CubicSplineIsTheHermiteOfTheSpec) {
    // Keyframes at 0 and 2 (td = 2): (in, value, out) = (0, 0, 1) and (0, 2, 0).
    // At t = 1 (u = 0.5): h00 = 0.5, h10 = 0.125, h01 = 0.5, h11 = -0.125:
    // 0.5 * 0 + 2 * 0.125 * 1 + 0.5 * 2 + 2 * (-0.125) * 0 = 1.25.
    Sampler s{{0, 2}, {0, 0, 1, 0, 2, 0}, 1, Interpolation::cubic_spline};
    EXPECT_DOUBLE_EQ(sample(s, 1.0)[0], 1.25);
    // With in-tangent 3 at the second keyframe: 1.25 + 2 * (-0.125) * 3 = 0.5.
    s.values[3] = 3;
    EXPECT_DOUBLE_EQ(sample(s, 1.0)[0], 0.5);
    EXPECT_DOUBLE_EQ(sample(s, 0.0)[0], 0.0);  // the keyframes' values, not the tangents
    EXPECT_DOUBLE_EQ(sample(s, 2.0)[0], 2.0);
    EXPECT_DOUBLE_EQ(sample(s, 5.0)[0], 2.0);
}

TEST(Sampler, ProblemsAreNamed) {
    EXPECT_NE(sampler_problem({{0, 1, 1}, {0, 0, 0}, 1}).find("not strictly increasing at keyframe 2"),
              std::string::npos);
    EXPECT_NE(sampler_problem({{0, 1}, {0, 0, 0}, 1}).find("3 keyframes of 1 values for 2 input times"),
              std::string::npos);
    EXPECT_NE(sampler_problem({{0, 1}, {0, 0}, 1, Interpolation::cubic_spline}).find("CUBICSPLINE"), std::string::npos);
    EXPECT_NE(sampler_problem({{}, {}, 1}).find("no keyframes"), std::string::npos);
    EXPECT_TRUE(sampler_problem({{0, 1}, {0, 0}, 1}).empty());
}

// ---------------------------------------------------------------------------
// Node animation in a glTF file.

TEST(NodeAnimation, TranslationLinearMovesTheTriangle) {
    Gltf g;
    g.animate(0, "translation", {0, 2}, {0, 0, 0, 4, 0, -2}, "VEC3");
    const AnimatedScene a = g.load();
    EXPECT_DOUBLE_EQ(a.end_seconds(), 2.0);
    EXPECT_EQ(a.frames_to_end(30), 61u);
    // A rate whose count does not fit a size_t saturates (issue 21 item 4:
    // --fps 1e30 --all-frames wrapped to one frame and ran it).
    EXPECT_EQ(a.frames_to_end(1e30), std::numeric_limits<std::size_t>::max());
    EXPECT_EQ(a.frames_to_end(1e8), 200000001u);
    const auto s = a.at(0.5);  // (1, 0, -0.5) added
    expect_vertex(s, 0, 1, 0, -0.5);
    expect_vertex(s, 1, 2, 0, -0.5);
    expect_vertex(s, 2, 1, 1, -0.5);
    EXPECT_EQ(s.indices, (std::vector<uint32_t>{0, 1, 2}));
}

TEST(NodeAnimation, RotationStepAndScaleCubicComposeUnderTheParent) {
    // Node 1 is the parent of node 0 and turns it 90 degrees about z at t >= 1;
    // node 0 scales x by a cubic spline (value 1 -> 3, zero tangents: 2 at the middle).
    Gltf g;
    g.doc["nodes"].push_back({{"children", {0}}});
    g.doc["scenes"][0]["nodes"] = {1};
    const float h = float(std::sqrt(0.5));
    g.animate(1, "rotation", {0, 1}, {0, 0, 0, 1, 0, 0, h, h}, "VEC4", "STEP");
    const int in = g.floats({0, 2}, "SCALAR"),
              out = g.floats({0, 0, 0, 1, 1, 1, 0, 0, 0, 0, 0, 0, 3, 1, 1, 0, 0, 0}, "VEC3");
    g.doc["animations"][0]["samplers"].push_back({{"input", in}, {"output", out}, {"interpolation", "CUBICSPLINE"}});
    g.doc["animations"][0]["channels"].push_back({{"sampler", 1}, {"target", {{"node", 0}, {"path", "scale"}}}});
    const AnimatedScene a = g.load();
    auto s = a.at(0.5);  // no rotation yet; scale x = 1 + 2 * (3u^2 - 2u^3) at u = 0.25: 1.3125
    expect_vertex(s, 1, 1.3125f, 0, 0);
    s = a.at(1.0);  // rotated: (x, y) -> (-y, x); scale x 2
    expect_vertex(s, 1, 0, 2, 0);
    expect_vertex(s, 2, -1, 0, 0);
}

TEST(NodeAnimation, SelectedByNameOrIndexAndUnknownOnesListed) {
    Gltf g;
    g.animate(0, "translation", {0, 1}, {0, 0, 0, 1, 0, 0}, "VEC3", "LINEAR", "Walk");
    g.animate(0, "translation", {0, 1}, {0, 0, 0, 0, 5, 0}, "VEC3", "LINEAR", "Jump");
    expect_vertex(g.load("Jump").at(1.0), 0, 0, 5, 0);
    expect_vertex(g.load("1").at(1.0), 0, 0, 5, 0);
    expect_vertex(g.load("0").at(1.0), 0, 1, 0, 0);
    EXPECT_EQ(g.load("Walk").animation(), "Walk");
    expect_refused(g, "no animation 'Run' (the file has 2: 0 'Walk', 1 'Jump')", "Run");
    expect_refused(g, "no animation '2'", "2");
    Gltf none;
    expect_refused(none, "has no animations");
}

// ---------------------------------------------------------------------------
// Morph targets.

TEST(Morphing, DefaultAndAnimatedWeightsAddTheDeltas) {
    Gltf g;
    const int t0 = g.floats({0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");  // every vertex +z
    const int t1 = g.floats({2, 0, 0, 0, 0, 0, 0, 0, 0}, "VEC3");  // vertex 0 +2x
    g.doc["meshes"][0]["primitives"][0]["targets"] = json::array({{{"POSITION", t0}}, {{"POSITION", t1}}});
    g.doc["meshes"][0]["weights"] = {0.5, 0.0};
    g.animate(0, "translation", {0, 1}, {0, 0, 0, 0, 0, 0}, "VEC3");  // an animation that keeps the weights
    expect_vertex(g.load().at(0.3), 0, 0, 0, 0.5);                    // the mesh's default weights
    g.doc["nodes"][0]["weights"] = {0.0, 0.25};                       // the node's override the mesh's
    expect_vertex(g.load().at(0.3), 0, 0.5, 0, 0);
    g.animate(0, "weights", {0, 2}, {1, 0, 0, 1}, "SCALAR", "LINEAR", "morph");
    const auto s = g.load("morph").at(0.5);  // weights (0.75, 0.25)
    expect_vertex(s, 0, 0.5, 0, 0.75);
    expect_vertex(s, 1, 1, 0, 0.75);
}

// ---------------------------------------------------------------------------
// Skins.

// Node 0 the skinned triangle (its own transform ignored), nodes 1 and 2 the
// joints; joint 1 is animated up by (0, 2, 0). Inverse bind matrices: identity
// for joint 0, a translation by (-1, 0, 0) for joint 1 at (1, 0, 0) in the bind pose.
Gltf skinned(const std::vector<uint8_t>& joints, const std::vector<float>& weights) {
    Gltf g;
    g.doc["nodes"][0]["skin"] = 0;
    g.doc["nodes"][0]["translation"] = {100, 100, 100};
    g.doc["nodes"].push_back(json::object());
    g.doc["nodes"].push_back({{"translation", {1, 0, 0}}});
    g.doc["scenes"][0]["nodes"] = {0, 1, 2};
    const int ibm = g.floats(
        {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -1, 0, 0, 1}, "MAT4");
    g.doc["skins"] = json::array({{{"joints", {1, 2}}, {"inverseBindMatrices", ibm}}});
    auto& attr = g.doc["meshes"][0]["primitives"][0]["attributes"];
    attr["JOINTS_0"] = g.bytes(joints);
    attr["WEIGHTS_0"] = g.floats(weights, "VEC4");
    g.animate(2, "translation", {0, 1}, {1, 0, 0, 1, 2, 0}, "VEC3");
    return g;
}

TEST(Skinning, WeightsBlendTheJointMatrices) {
    // Vertex 0 all joint 0, vertex 1 half each, vertex 2 all joint 1.
    const Gltf g = skinned({0, 0, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0}, {1, 0, 0, 0, 0.5, 0.5, 0, 0, 1, 0, 0, 0});
    auto s = g.load().at(0.0);  // the bind pose: the mesh as given, the node's translation ignored
    expect_vertex(s, 0, 0, 0, 0);
    expect_vertex(s, 1, 1, 0, 0);
    expect_vertex(s, 2, 0, 1, 0);
    s = g.load().at(0.5);  // joint 1 up by 1: vertex 1 up by 0.5, vertex 2 by 1
    expect_vertex(s, 0, 0, 0, 0);
    expect_vertex(s, 1, 1, 0.5, 0);
    expect_vertex(s, 2, 0, 2, 0);
}

TEST(Skinning, SeveralWeightSetsAddUp) {
    // Vertex 1's half for joint 1 split: 0.25 in set 0, 0.25 in set 1.
    Gltf g = skinned({0, 0, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0}, {1, 0, 0, 0, 0.5, 0.25, 0, 0, 1, 0, 0, 0});
    auto& attr = g.doc["meshes"][0]["primitives"][0]["attributes"];
    attr["JOINTS_1"] = g.bytes({0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0});
    attr["WEIGHTS_1"] = g.floats({0, 0, 0, 0, 0.25, 0, 0, 0, 0, 0, 0, 0}, "VEC4");
    expect_vertex(g.load().at(1.0), 1, 1, 1, 0);  // half of joint 1's 2
}

TEST(Skinning, SumsOffOneAreRenormalisedWithAWarning) {
    // Vertex 1 sums to 1.5 (0.75 + 0.75): renormalised to half each.
    const Gltf g = skinned({0, 0, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0}, {1, 0, 0, 0, 0.75, 0.75, 0, 0, 1, 0, 0, 0});
    std::vector<std::string> warnings;
    expect_vertex(g.load("0", &warnings).at(1.0), 1, 1, 1, 0);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("1 skinned vertices with weights not summing to 1 within 0.01"), std::string::npos)
        << warnings[0];
    EXPECT_NE(warnings[0].find("vertex 1, sum 1.5"), std::string::npos) << warnings[0];
    // Within the tolerance: used as given.
    const Gltf close = skinned({0, 0, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0}, {1, 0, 0, 0, 0.5, 0.505f, 0, 0, 1, 0, 0, 0});
    warnings.clear();
    expect_vertex(close.load("0", &warnings).at(1.0), 1, 1.005f, 1.01f, 0, 1e-5f);
    EXPECT_TRUE(warnings.empty());
}

// ---------------------------------------------------------------------------
// Malformed animation data, refused by name.

TEST(Refuse, BadSkinWeightsAndJoints) {
    const std::vector<uint8_t> j = {0, 0, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0};
    expect_refused(skinned({0, 0, 0, 0, 0, 2, 0, 0, 1, 0, 0, 0}, {1, 0, 0, 0, 0.5, 0.5, 0, 0, 1, 0, 0, 0}),
                   "JOINTS_0 element 1 has joint index 2, out of range (the skin has 2 joints)");
    const float nan = std::numeric_limits<float>::quiet_NaN();
    expect_refused(skinned(j, {1, 0, 0, 0, nan, 0.5, 0, 0, 1, 0, 0, 0}), "WEIGHTS_0 element 1 has weight nan");
    expect_refused(skinned(j, {1, 0, 0, 0, -0.5, 1.5, 0, 0, 1, 0, 0, 0}), "WEIGHTS_0 element 1 has weight -0.5");
    expect_refused(skinned(j, {1, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0}), "the weights of vertex 1 are all 0");
    Gltf half = skinned(j, {1, 0, 0, 0, 0.5, 0.5, 0, 0, 1, 0, 0, 0});
    half.doc["meshes"][0]["primitives"][0]["attributes"].erase("WEIGHTS_0");
    expect_refused(half, "JOINTS_0 without WEIGHTS_0");
    Gltf joint = skinned(j, {1, 0, 0, 0, 0.5, 0.5, 0, 0, 1, 0, 0, 0});
    joint.doc["skins"][0]["joints"] = {1, 9};
    expect_refused(joint, "skin 0 joint 1 is node 9, which does not exist");
    Gltf ibm = skinned(j, {1, 0, 0, 0, 0.5, 0.5, 0, 0, 1, 0, 0, 0});
    ibm.doc["skins"][0]["inverseBindMatrices"] = 0;  // the VEC3 positions
    expect_refused(ibm, "skin 0 inverseBindMatrices accessor 0 is not a float MAT4");
}

// A file whose one animation has one channel on `node` (the cases below break it).
Gltf one_channel(int node, const std::string& path, const std::vector<float>& times, const std::vector<float>& values,
                 const std::string& type, const std::string& interpolation = "LINEAR") {
    Gltf g;
    g.animate(node, path, times, values, type, interpolation);
    return g;
}

TEST(Refuse, BadSamplers) {
    const std::vector<float> two_keys{0, 0, 0, 1, 0, 0};  // two VEC3 keyframes
    expect_refused(one_channel(0, "translation", {0, 2, 1}, {0, 0, 0, 1, 0, 0, 2, 0, 0}, "VEC3"),
                   "animation 0 sampler 0: input times not strictly increasing at keyframe 2");
    expect_refused(one_channel(0, "translation", {0, 1, 2}, two_keys, "VEC3"),
                   "output has 2 keyframes of 3 values for 3 input times");
    expect_refused(one_channel(0, "translation", {0, 1}, two_keys, "VEC3", "CUBICSPLINE"),
                   "CUBICSPLINE needs 3 per time");
    expect_refused(one_channel(0, "rotation", {0, 1}, two_keys, "VEC3"),
                   "output accessor 2 has the wrong type for rotation");
    expect_refused(one_channel(0, "translation", {0, 1}, two_keys, "VEC3", "SMOOTH"), "unknown interpolation 'SMOOTH'");
    expect_refused(one_channel(7, "translation", {0, 1}, two_keys, "VEC3"),
                   "channel 0 targets node 7, which does not exist");
    expect_refused(one_channel(0, "weights", {0, 1}, {0, 1}, "SCALAR"), "which has no morph targets");
    Gltf missing = one_channel(0, "translation", {0, 1}, two_keys, "VEC3");
    missing.doc["animations"][0]["samplers"][0]["output"] = 42;
    expect_refused(missing, "animation 0 sampler 0 output accessor 42 does not exist");
    Gltf input = one_channel(0, "translation", {0, 1}, two_keys, "VEC3");
    input.doc["animations"][0]["samplers"][0]["input"] = 0;  // the positions, VEC3
    expect_refused(input, "input accessor 0 is not a float SCALAR");
}

TEST(Refuse, MorphTargetOfTheWrongCount) {
    Gltf g;
    const int t0 = g.floats({0, 0, 1, 0, 0, 1}, "VEC3");
    g.doc["meshes"][0]["primitives"][0]["targets"] = json::array({{{"POSITION", t0}}});
    g.animate(0, "weights", {0, 1}, {0, 1}, "SCALAR");
    expect_refused(g, "morph target 0 POSITION has 2 elements for 3 vertices");
}

// ---------------------------------------------------------------------------
// The shared animated scenes: each loads its first animation and moves.

TEST(SharedAnimatedScenes, EveryFileAnimatesItsFirstAnimation) {
    const std::filesystem::path dir = std::filesystem::path(BVHSIM_SHARED_SCENES) / "animated";
    if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << dir << " absent";
    int files = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
        if (e.path().extension() != ".glb") continue;
        ++files;
        const AnimatedScene a = bvh::scenes::load_animated_gltf(e.path().string(), "0");
        ASSERT_GT(a.end_seconds(), 0.0) << e.path();
        const auto first = a.at(0.0), middle = a.at(a.end_seconds() / 2);
        ASSERT_EQ(first.vertices.size(), middle.vertices.size());
        EXPECT_EQ(first.indices, middle.indices);
        std::size_t moved = 0;
        for (std::size_t i = 0; i < first.vertices.size(); ++i) moved += first.vertices[i] != middle.vertices[i];
        EXPECT_GT(moved, first.vertices.size() / 10) << e.path() << ": too few vertices move";
    }
    EXPECT_EQ(files, 5);
}

}  // namespace
