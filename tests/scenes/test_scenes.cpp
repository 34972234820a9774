// Tests of bvh_scenes: the glTF loader (numbering, transforms, modes, every
// rejection), the procedural generators and the built-in registry.
#include "scenes/builtin_scenes.h"
#include "scenes/generators.h"
#include "scenes/gltf_loader.h"
#include "scenes/printable_text.h"

#include <gtest/gtest.h>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using bvh::scenes::Scene;
using bvh::scenes::SceneError;
using glm::vec3;

constexpr int kU8 = 5121, kU16 = 5123, kU32 = 5125, kI8 = 5120, kI16 = 5122, kF32 = 5126;

// ---------------------------------------------------------------------------
// Helpers

std::string base64(const std::vector<unsigned char>& d) {
    static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < d.size(); i += 3) {
        const uint32_t n = uint32_t(d[i]) << 16 | (i + 1 < d.size() ? uint32_t(d[i + 1]) << 8 : 0) |
                           (i + 2 < d.size() ? uint32_t(d[i + 2]) : 0);
        out += t[n >> 18 & 63];
        out += t[n >> 12 & 63];
        out += i + 1 < d.size() ? t[n >> 6 & 63] : '=';
        out += i + 2 < d.size() ? t[n & 63] : '=';
    }
    return out;
}

void write_file(const fs::path& p, const std::string& bytes) {
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
}
void write_file(const fs::path& p, const std::vector<unsigned char>& bytes) {
    write_file(p, std::string(bytes.begin(), bytes.end()));
}

// Builds small glTF files: all data in one buffer (external .bin, data: URI
// or GLB BIN chunk), JSON editable before writing.
class GltfBuilder {
public:
    json doc;
    std::vector<unsigned char> bin;
    std::optional<std::size_t> byte_length;  // buffers[0].byteLength when it must not be the data's size

    GltfBuilder() {
        doc = {{"asset", {{"version", "2.0"}}}, {"buffers", json::array()}, {"bufferViews", json::array()},
               {"accessors", json::array()},    {"meshes", json::array()},  {"nodes", json::array()}};
    }

    int view(const void* data, std::size_t n, std::size_t stride = 0) {
        while (bin.size() % 4) bin.push_back(0);
        json v = {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", n}};
        if (stride) v["byteStride"] = stride;
        const auto* p = static_cast<const unsigned char*>(data);
        bin.insert(bin.end(), p, p + n);
        doc["bufferViews"].push_back(v);
        return int(doc["bufferViews"].size() - 1);
    }
    int accessor(json a) {
        doc["accessors"].push_back(a);
        return int(doc["accessors"].size() - 1);
    }
    int positions(const std::vector<vec3>& p) {
        const int v = view(p.data(), p.size() * sizeof(vec3));
        return accessor({{"bufferView", v}, {"componentType", kF32}, {"count", p.size()}, {"type", "VEC3"}});
    }
    int indices(const std::vector<uint32_t>& idx, int type = kU32) {
        std::vector<unsigned char> raw;
        for (uint32_t i : idx) {
            const int size = type == kU8 ? 1 : type == kU16 ? 2 : 4;
            for (int b = 0; b < size; ++b) raw.push_back((unsigned char)(i >> (8 * b)));
        }
        const int v = view(raw.data(), raw.size());
        return accessor({{"bufferView", v}, {"componentType", type}, {"count", idx.size()}, {"type", "SCALAR"}});
    }
    static json prim(int pos, int idx = -1, int mode = -1) {
        json p = {{"attributes", {{"POSITION", pos}}}};
        if (idx >= 0) p["indices"] = idx;
        if (mode >= 0) p["mode"] = mode;
        return p;
    }
    int mesh(json primitives) {
        doc["meshes"].push_back({{"primitives", primitives}});
        return int(doc["meshes"].size() - 1);
    }
    int node(json n) {
        doc["nodes"].push_back(n);
        return int(doc["nodes"].size() - 1);
    }
    void scene(const std::vector<int>& roots) {
        doc["scenes"] = json::array({{{"nodes", roots}}});
        doc["scene"] = 0;
    }

    // .gltf with the buffer in `bin_name` beside it (or a data: URI when empty).
    fs::path write_gltf(const fs::path& dir, const std::string& name, const std::string& bin_name = "") {
        json d = doc;
        if (bin_name.empty()) {
            d["buffers"] = json::array({{{"byteLength", byte_length.value_or(bin.size())},
                                         {"uri", "data:application/octet-stream;base64," + base64(bin)}}});
        } else {
            d["buffers"] = json::array({{{"byteLength", byte_length.value_or(bin.size())}, {"uri", bin_name}}});
            write_file(dir / bin_name, bin);
        }
        const fs::path p = dir / name;
        write_file(p, d.dump());
        return p;
    }

    std::vector<unsigned char> glb() const {
        json d = doc;
        d["buffers"] = json::array({{{"byteLength", byte_length.value_or(bin.size())}}});
        std::string js = d.dump();
        while (js.size() % 4) js += ' ';
        std::vector<unsigned char> b = bin;
        while (b.size() % 4) b.push_back(0);
        std::vector<unsigned char> out;
        auto u32 = [&](uint32_t v) {
            for (int i = 0; i < 4; ++i) out.push_back((unsigned char)(v >> (8 * i)));
        };
        u32(0x46546C67);
        u32(2);
        u32(uint32_t(12 + 8 + js.size() + 8 + b.size()));
        u32(uint32_t(js.size()));
        u32(0x4E4F534A);
        out.insert(out.end(), js.begin(), js.end());
        u32(uint32_t(b.size()));
        u32(0x004E4942);
        out.insert(out.end(), b.begin(), b.end());
        return out;
    }
    fs::path write_glb(const fs::path& dir, const std::string& name) {
        const fs::path p = dir / name;
        write_file(p, glb());
        return p;
    }
};

// One triangle (0,0,0) (1,0,0) (0,1,0), indexed, in one node of one scene.
GltfBuilder one_triangle() {
    GltfBuilder b;
    const int pos = b.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    const int idx = b.indices({0, 1, 2});
    b.mesh(json::array({GltfBuilder::prim(pos, idx)}));
    b.node({{"mesh", 0}});
    b.scene({0});
    return b;
}

std::array<vec3, 3> tri(const Scene& s, std::size_t t) {
    return {s.vertices[s.indices[3 * t]], s.vertices[s.indices[3 * t + 1]], s.vertices[s.indices[3 * t + 2]]};
}

void expect_tri(const Scene& s, std::size_t t, const std::array<vec3, 3>& want) {
    ASSERT_LT(t, s.triangle_count());
    const auto got = tri(s, t);
    for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(got[k].x, want[k].x) << "triangle " << t << " vertex " << k;
        EXPECT_EQ(got[k].y, want[k].y) << "triangle " << t << " vertex " << k;
        EXPECT_EQ(got[k].z, want[k].z) << "triangle " << t << " vertex " << k;
    }
}

void expect_valid(const Scene& s) {
    ASSERT_EQ(s.indices.size() % 3, 0u);
    ASSERT_GT(s.triangle_count(), 0u);
    for (uint32_t i : s.indices) ASSERT_LT(i, s.vertices.size());
    for (const vec3& v : s.vertices) ASSERT_TRUE(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z));
}

// The loader must throw SceneError naming the file and containing every part.
void expect_rejected(const std::function<Scene()>& load, const std::string& file,
                     const std::vector<std::string>& parts) {
    try {
        const Scene s = load();
        ADD_FAILURE() << file << ": loaded " << s.triangle_count() << " triangles, expected an error";
    } catch (const SceneError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find(file), std::string::npos) << "message does not name the file: " << msg;
        for (const auto& p : parts) EXPECT_NE(msg.find(p), std::string::npos) << "missing '" << p << "' in: " << msg;
    }
}
void expect_rejected(const fs::path& path, const std::vector<std::string>& parts) {
    expect_rejected([&] { return bvh::scenes::load_gltf(path.string()); }, path.string(), parts);
}

bool contains(const std::vector<std::string>& v, const std::string& part) {
    for (const auto& s : v)
        if (s.find(part) != std::string::npos) return true;
    return false;
}

class TempDir : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir = fs::temp_directory_path() /
              ("bvh_scenes_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "_" + info->name());
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }
    fs::path dir;
};

// ---------------------------------------------------------------------------
// Loader: numbering, transforms, modes, index and component types

class Loader : public TempDir {};

TEST_F(Loader, NumberingFollowsDefaultSceneRootsDepthFirstPrimitivesIndices) {
    GltfBuilder b;
    const int pa = b.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    const int ia = b.indices({0, 1, 2}, kU16);
    const int pb = b.positions({{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}});
    const int ib = b.indices({0, 1, 2, 0, 2, 3}, kU32);
    const int pc = b.positions({{2, 0, 0}, {3, 0, 0}, {2, 1, 0}});
    b.mesh(json::array({GltfBuilder::prim(pa, ia), GltfBuilder::prim(pb, ib)}));  // mesh 0: 2 primitives
    b.mesh(json::array({GltfBuilder::prim(pc)}));                                 // mesh 1: non-indexed
    b.node({{"name", "rootA"}, {"mesh", 0}, {"translation", {10, 0, 0}}, {"children", {2, 1}}});               // 0
    b.node({{"name", "childB"}, {"mesh", 1}, {"scale", {2, 2, 2}}});                                           // 1
    b.node({{"name", "childA"}, {"mesh", 1}, {"translation", {0, 5, 0}}});                                     // 2
    b.node({{"name", "rootB"}, {"mesh", 1}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 100, 1}}});  // 3
    b.node({{"name", "elsewhere"}, {"mesh", 0}});  // 4: scene 0 only
    b.doc["scenes"] = json::array({{{"nodes", {4}}}, {{"nodes", {3, 0}}}});
    b.doc["scene"] = 1;

    for (const fs::path& p : {b.write_gltf(dir, "n.gltf", "n.bin"), b.write_glb(dir, "n.glb")}) {
        SCOPED_TRACE(p.string());
        const Scene s = bvh::scenes::load_gltf(p.string());
        EXPECT_EQ(s.name, p.filename().string());
        ASSERT_EQ(s.triangle_count(), 6u);
        expect_tri(s, 0, {{{2, 0, 100}, {3, 0, 100}, {2, 1, 100}}});  // rootB (first root of scene 1)
        expect_tri(s, 1, {{{10, 0, 0}, {11, 0, 0}, {10, 1, 0}}});     // rootA, primitive 0
        expect_tri(s, 2, {{{10, 0, 1}, {11, 0, 1}, {11, 1, 1}}});     // rootA, primitive 1, triangle 0
        expect_tri(s, 3, {{{10, 0, 1}, {11, 1, 1}, {10, 1, 1}}});     // rootA, primitive 1, triangle 1
        expect_tri(s, 4, {{{12, 5, 0}, {13, 5, 0}, {12, 6, 0}}});     // childA: children in array order [2, 1]
        expect_tri(s, 5, {{{14, 0, 0}, {16, 0, 0}, {14, 2, 0}}});     // childB: scale, then parent translation
        EXPECT_EQ(s.vertices.size(), 16u);  // 3 + 3 + 4 + 3 + 3: only the used vertices, per instance
    }
}

TEST_F(Loader, FirstSceneWhenNoDefault) {
    GltfBuilder b = one_triangle();
    b.node({{"mesh", 0}, {"translation", {0, 0, 7}}});
    b.doc["scenes"] = json::array({{{"nodes", {1}}}, {{"nodes", {0}}}});
    b.doc.erase("scene");
    std::vector<std::string> warnings;
    const Scene s = bvh::scenes::load_gltf(b.write_gltf(dir, "a.gltf").string(), &warnings);
    ASSERT_EQ(s.triangle_count(), 1u);
    expect_tri(s, 0, {{{0, 0, 7}, {1, 0, 7}, {0, 1, 7}}});
    EXPECT_TRUE(contains(warnings, "using scene 0")) << ::testing::PrintToString(warnings);
}

TEST_F(Loader, NoSceneUsesParentlessNodesInArrayOrder) {
    GltfBuilder b;
    const int p = b.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    b.mesh(json::array({GltfBuilder::prim(p)}));
    b.node({{"mesh", 0}, {"translation", {0, 0, 1}}});                     // 0: child of 2
    b.node({{"mesh", 0}, {"translation", {0, 0, 2}}});                     // 1: root
    b.node({{"mesh", 0}, {"translation", {0, 0, 3}}, {"children", {0}}});  // 2: root
    std::vector<std::string> warnings;
    const Scene s = bvh::scenes::load_gltf(b.write_gltf(dir, "noscene.gltf").string(), &warnings);
    ASSERT_EQ(s.triangle_count(), 3u);
    EXPECT_EQ(tri(s, 0)[0].z, 2.0f);  // node 1
    EXPECT_EQ(tri(s, 1)[0].z, 3.0f);  // node 2
    EXPECT_EQ(tri(s, 2)[0].z, 4.0f);  // node 0 under node 2
    EXPECT_TRUE(contains(warnings, "no scenes")) << ::testing::PrintToString(warnings);
}

TEST_F(Loader, StripAndFanFollowTheSpecVertexOrder) {
    GltfBuilder b;
    // Vertex i sits at x = i, so a triangle's x coordinates name its vertices.
    const int p = b.positions({{0, 0, 0}, {1, 1, 0}, {2, 0, 0}, {3, 1, 0}, {4, 0, 0}});
    const int fan_idx = b.indices({0, 1, 2, 3}, kU8);
    b.mesh(json::array({GltfBuilder::prim(p, -1, 5), GltfBuilder::prim(p, fan_idx, 6)}));
    b.node({{"mesh", 0}});
    b.scene({0});
    const Scene s = bvh::scenes::load_gltf(b.write_gltf(dir, "sf.gltf").string());
    const std::vector<std::array<int, 3>> want = {
        {0, 1, 2}, {1, 3, 2}, {2, 3, 4},  // strip: {v_i, v_{i+1+i%2}, v_{i+2-i%2}}
        {1, 2, 0}, {2, 3, 0},             // fan: {v_{i+1}, v_{i+2}, v_0}
    };
    ASSERT_EQ(s.triangle_count(), want.size());
    for (std::size_t t = 0; t < want.size(); ++t) {
        const auto got = tri(s, t);
        for (int k = 0; k < 3; ++k) EXPECT_EQ(got[k].x, float(want[t][k])) << "triangle " << t;
    }
}

TEST_F(Loader, ShortStripsGiveNoTriangles) {
    GltfBuilder b = one_triangle();
    const int p2 = b.positions({{0, 0, 0}, {1, 0, 0}});
    b.doc["meshes"][0]["primitives"].push_back(GltfBuilder::prim(p2, -1, 5));
    const Scene s = bvh::scenes::load_gltf(b.write_gltf(dir, "short.gltf").string());
    EXPECT_EQ(s.triangle_count(), 1u);
}

TEST_F(Loader, AllIndexComponentTypesGiveTheSameTriangles) {
    GltfBuilder b;
    const int p = b.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}});
    const std::vector<uint32_t> idx = {0, 1, 2, 2, 1, 3};
    b.mesh(json::array({GltfBuilder::prim(p, b.indices(idx, kU8)), GltfBuilder::prim(p, b.indices(idx, kU16)),
                        GltfBuilder::prim(p, b.indices(idx, kU32))}));
    b.node({{"mesh", 0}});
    b.scene({0});
    const Scene s = bvh::scenes::load_gltf(b.write_gltf(dir, "idx.gltf").string());
    ASSERT_EQ(s.triangle_count(), 6u);
    for (std::size_t t = 0; t < 2; ++t) {
        EXPECT_EQ(tri(s, t), tri(s, t + 2));
        EXPECT_EQ(tri(s, t), tri(s, t + 4));
    }
    expect_tri(s, 1, {{{0, 1, 0}, {1, 0, 0}, {1, 1, 0}}});
}

TEST_F(Loader, LargeU32IndicesIntoAHugeSharedAccessor) {
    // Two primitives pick a few vertices out of one 70000-vertex accessor (the
    // loader's sparse remap path); indices above 65535 need u32.
    std::vector<vec3> pos(70000);
    for (std::size_t i = 0; i < pos.size(); ++i) pos[i] = vec3(float(i), 0, 0);
    GltfBuilder b;
    const int p = b.positions(pos);
    b.mesh(
        json::array({GltfBuilder::prim(p, b.indices({69999, 65536, 7})), GltfBuilder::prim(p, b.indices({7, 1, 2}))}));
    b.node({{"mesh", 0}});
    b.scene({0});
    const Scene s = bvh::scenes::load_gltf(b.write_glb(dir, "big.glb").string());
    ASSERT_EQ(s.triangle_count(), 2u);
    EXPECT_EQ(s.vertices.size(), 6u);
    EXPECT_EQ(tri(s, 0)[0].x, 69999.0f);
    EXPECT_EQ(tri(s, 0)[1].x, 65536.0f);
    EXPECT_EQ(tri(s, 1)[0].x, 7.0f);
}

TEST_F(Loader, TrsAndMatrixTransformsComposeDownTheHierarchy) {
    GltfBuilder b;
    const int p = b.positions({{1, 1, 1}, {0, 0, 0}, {1, 0, 0}});
    b.mesh(json::array({GltfBuilder::prim(p)}));
    const double h = std::sqrt(0.5);
    // T * R * S with R = 90 degrees about z: (1,1,1) -> S (2,3,4) -> R (-3,2,4) -> T (-2,4,7).
    b.node({{"mesh", 0}, {"translation", {1, 2, 3}}, {"rotation", {0, 0, h, h}}, {"scale", {2, 3, 4}}});  // 0
    // The same transform as a column-major matrix, under a parent translated by (100, 0, 0).
    b.node({{"mesh", 0}, {"matrix", {0, 2, 0, 0, -3, 0, 0, 0, 0, 0, 4, 0, 1, 2, 3, 1}}});  // 1
    b.node({{"translation", {100, 0, 0}}, {"children", {1}}});                             // 2
    b.scene({0, 2});
    const Scene s = bvh::scenes::load_gltf(b.write_gltf(dir, "trs.gltf").string());
    ASSERT_EQ(s.triangle_count(), 2u);
    const auto t0 = tri(s, 0);
    EXPECT_NEAR(t0[0].x, -2.0f, 1e-5);
    EXPECT_NEAR(t0[0].y, 4.0f, 1e-5);
    EXPECT_NEAR(t0[0].z, 7.0f, 1e-5);
    EXPECT_NEAR(t0[2].x, 1.0f, 1e-5);  // (1,0,0) -> (2,0,0) -> (0,2,0) -> (1,4,3)
    EXPECT_NEAR(t0[2].y, 4.0f, 1e-5);
    EXPECT_NEAR(t0[2].z, 3.0f, 1e-5);
    expect_tri(s, 1, {{{98, 4, 7}, {101, 2, 3}, {101, 4, 3}}});  // exact: the matrix has integer entries
}

TEST_F(Loader, DegenerateTrianglesAreKept) {
    GltfBuilder b;
    const int p = b.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    b.mesh(json::array({GltfBuilder::prim(p, b.indices({0, 0, 0, 0, 1, 2, 1, 1, 2}))}));
    b.node({{"mesh", 0}});
    b.scene({0});
    const Scene s = bvh::scenes::load_gltf(b.write_gltf(dir, "deg.gltf").string());
    ASSERT_EQ(s.triangle_count(), 3u);
    expect_tri(s, 0, {{{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}});
    expect_tri(s, 2, {{{1, 0, 0}, {1, 0, 0}, {0, 1, 0}}});
}

TEST_F(Loader, GltfGlbAndDataUriGiveIdenticalScenes) {
    GltfBuilder b = one_triangle();
    const Scene a = bvh::scenes::load_gltf(b.write_gltf(dir, "a.gltf", "a.bin").string());
    const Scene c = bvh::scenes::load_gltf(b.write_gltf(dir, "c.gltf").string());  // data: URI
    const Scene g = bvh::scenes::load_gltf(b.write_glb(dir, "g.glb").string());
    const auto bytes = b.glb();
    const Scene m = bvh::scenes::load_gltf_from_memory(bytes.data(), bytes.size(), "mem");
    for (const Scene* s : {&c, &g, &m}) {
        EXPECT_EQ(s->vertices, a.vertices);
        EXPECT_EQ(s->indices, a.indices);
    }
    EXPECT_EQ(m.name, "mem");
}

TEST_F(Loader, FormatIsDetectedFromContentNotExtension) {
    GltfBuilder b = one_triangle();
    write_file(dir / "binary.gltf", b.glb());
    EXPECT_EQ(bvh::scenes::load_gltf((dir / "binary.gltf").string()).triangle_count(), 1u);
}

TEST_F(Loader, BufferInSubfolderAndPaddedBufferFileAreAccepted) {
    GltfBuilder b = one_triangle();
    const fs::path p = b.write_gltf(dir, "sub.gltf", "data/tri.bin");
    std::ofstream(dir / "data/tri.bin", std::ios::app | std::ios::binary) << "padding!";
    EXPECT_EQ(bvh::scenes::load_gltf(p.string()).triangle_count(), 1u);
    // URL-encoded names are decoded as tinygltf does.
    fs::rename(dir / "data/tri.bin", dir / "data/t r.bin");
    json d = json::parse(std::ifstream(p));
    d["buffers"][0]["uri"] = "data/t%20r.bin";
    write_file(p, d.dump());
    EXPECT_EQ(bvh::scenes::load_gltf(p.string()).triangle_count(), 1u);
}

TEST_F(Loader, SparsePositionsAreApplied) {
    GltfBuilder b = one_triangle();
    const unsigned char sparse_idx[] = {1, 2};
    const vec3 sparse_val[] = {{5, 5, 5}, {6, 6, 6}};
    const int vi = b.view(sparse_idx, sizeof sparse_idx);
    const int vv = b.view(sparse_val, sizeof sparse_val);
    json sparse = {
        {"count", 1}, {"indices", {{"bufferView", vi}, {"componentType", kU8}}}, {"values", {{"bufferView", vv}}}};
    b.doc["accessors"][0]["sparse"] = sparse;  // overrides vertex 1 only
    // A second primitive on a sparse accessor without bufferView: zeros + 2 overrides.
    sparse["count"] = 2;
    const int zero_based = b.accessor({{"componentType", kF32}, {"count", 3}, {"type", "VEC3"}, {"sparse", sparse}});
    b.doc["meshes"][0]["primitives"].push_back(GltfBuilder::prim(zero_based));
    const Scene s = bvh::scenes::load_gltf(b.write_gltf(dir, "sparse.gltf").string());
    ASSERT_EQ(s.triangle_count(), 2u);
    expect_tri(s, 0, {{{0, 0, 0}, {5, 5, 5}, {0, 1, 0}}});
    expect_tri(s, 1, {{{0, 0, 0}, {5, 5, 5}, {6, 6, 6}}});
}

TEST_F(Loader, QuantizedPositionsAreConverted) {
    GltfBuilder b;
    // u16 normalized, stride 8 (4-byte aligned vertices).
    const uint16_t u16[] = {65535, 0, 32768, 0, 0, 65535, 0, 0, 0, 0, 65535, 0};
    const int v16 = b.view(u16, sizeof u16, 8);
    const int a16 = b.accessor(
        {{"bufferView", v16}, {"componentType", kU16}, {"normalized", true}, {"count", 3}, {"type", "VEC3"}});
    // i8 normalized: -128 clamps to -1.
    const int8_t i8[] = {-128, 127, 0, 0, 0, 0, 0, 0, 1, 2, 3, 0};
    const int v8 = b.view(i8, sizeof i8, 4);
    const int a8 =
        b.accessor({{"bufferView", v8}, {"componentType", kI8}, {"normalized", true}, {"count", 3}, {"type", "VEC3"}});
    // u8 not normalized: integer values.
    const uint8_t u8[] = {3, 4, 5, 0, 6, 7, 8, 0, 9, 10, 11, 0};
    const int vu8 = b.view(u8, sizeof u8, 4);
    const int au8 = b.accessor({{"bufferView", vu8}, {"componentType", kU8}, {"count", 3}, {"type", "VEC3"}});
    b.mesh(json::array({GltfBuilder::prim(a16), GltfBuilder::prim(a8), GltfBuilder::prim(au8)}));
    b.node({{"mesh", 0}});
    b.scene({0});
    const Scene s = bvh::scenes::load_gltf(b.write_gltf(dir, "q.gltf").string());
    ASSERT_EQ(s.triangle_count(), 3u);
    expect_tri(s, 0, {{{1, 0, float(32768.0 / 65535.0)}, {0, 1, 0}, {0, 0, 1}}});
    expect_tri(s, 1, {{{-1, 1, 0}, {0, 0, 0}, {float(1 / 127.0), float(2 / 127.0), float(3 / 127.0)}}});
    expect_tri(s, 2, {{{3, 4, 5}, {6, 7, 8}, {9, 10, 11}}});
}

TEST_F(Loader, NonTrianglePrimitivesAreSkippedWithAWarning) {
    GltfBuilder b = one_triangle();
    const int p = b.positions({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}});
    for (int mode : {0, 1, 2, 3}) b.doc["meshes"][0]["primitives"].push_back(GltfBuilder::prim(p, -1, mode));
    b.doc["meshes"][0]["primitives"].push_back({{"attributes", json::object()}});  // no POSITION
    std::vector<std::string> warnings;
    const Scene s = bvh::scenes::load_gltf(b.write_gltf(dir, "lines.gltf").string(), &warnings);
    EXPECT_EQ(s.triangle_count(), 1u);
    for (const char* m : {"POINTS", "LINES", "LINE_LOOP", "LINE_STRIP", "no POSITION"}) {
        EXPECT_TRUE(contains(warnings, m)) << m << " in " << ::testing::PrintToString(warnings);
    }
    EXPECT_EQ(warnings.size(), 5u);
}

TEST_F(Loader, ImagesAreNeverDecoded) {
    GltfBuilder b = one_triangle();
    // Garbage "PNG"s: stb (tinygltf's default loader) would fail to decode them.
    b.doc["images"] = json::array({{{"uri", "data:image/png;base64,AAAAAAAA"}}, {{"uri", "garbage.png"}}});
    write_file(dir / "garbage.png", std::string("definitely not a png"));
    const std::string junk = "not an image";
    b.doc["images"].push_back({{"bufferView", b.view(junk.data(), junk.size())}, {"mimeType", "image/png"}});
    b.doc["textures"] = json::array({{{"source", 0}}});
    b.doc["materials"] = json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
    b.doc["meshes"][0]["primitives"][0]["material"] = 0;
    EXPECT_EQ(bvh::scenes::load_gltf(b.write_gltf(dir, "img.gltf").string()).triangle_count(), 1u);
    EXPECT_EQ(bvh::scenes::load_gltf(b.write_glb(dir, "img.glb").string()).triangle_count(), 1u);
}

TEST_F(Loader, ExternalImageFilesAreNeverOpened) {
    // The image is a FIFO: a watchdog sees any reader (and unblocks it).
    GltfBuilder b = one_triangle();
    const fs::path fifo = dir / "tex.png";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    b.doc["images"] = json::array({{{"uri", "tex.png"}}, {{"uri", "../outside.png"}}});
    const fs::path p = b.write_gltf(dir, "fifo.gltf", "fifo.bin");
    std::atomic<bool> done{false}, opened{false};
    std::thread watchdog([&] {
        while (!done) {
            const int fd = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);  // succeeds only with a reader
            if (fd >= 0) {
                opened = true;
                ::close(fd);
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
    });
    Scene s;
    EXPECT_NO_THROW(s = bvh::scenes::load_gltf(p.string()));
    done = true;
    watchdog.join();
    EXPECT_FALSE(opened) << "the loader opened the image file";
    EXPECT_EQ(s.triangle_count(), 1u);
}

TEST_F(Loader, MorphTargetsAndSkinsGiveOneWarningEach) {
    GltfBuilder b = one_triangle();
    b.doc["meshes"][0]["primitives"][0]["targets"] = json::array({{{"POSITION", 0}}});
    b.doc["nodes"][0]["skin"] = 0;
    b.node({{"mesh", 0}, {"skin", 0}});
    b.doc["skins"] = json::array({{{"joints", {0}}}});
    b.scene({0, 1});
    std::vector<std::string> warnings;
    const Scene s = bvh::scenes::load_gltf(b.write_gltf(dir, "skin.gltf").string(), &warnings);
    EXPECT_EQ(s.triangle_count(), 2u);
    EXPECT_EQ(warnings.size(), 2u) << ::testing::PrintToString(warnings);
    EXPECT_TRUE(contains(warnings, "2 skinned node(s)"));
    EXPECT_TRUE(contains(warnings, "2 primitive(s) with morph targets"));
}

TEST_F(Loader, DeepHierarchyDoesNotOverflowTheStack) {
    GltfBuilder b = one_triangle();
    const int depth = 5000;
    b.doc["nodes"] = json::array();
    for (int i = 0; i < depth; ++i) {
        json n = {{"translation", {0, 0, 1}}};
        if (i + 1 < depth)
            n["children"] = {i + 1};
        else
            n["mesh"] = 0;
        b.node(n);
    }
    b.scene({0});
    const Scene s = bvh::scenes::load_gltf(b.write_glb(dir, "deep.glb").string());
    ASSERT_EQ(s.triangle_count(), 1u);
    EXPECT_EQ(tri(s, 0)[0].z, float(depth));
}

// ---------------------------------------------------------------------------
// Loader: rejections

class Reject : public TempDir {};

TEST_F(Reject, MissingFileDirectoryEmptyFile) {
    expect_rejected(dir / "nope.gltf", {"file not found"});
    fs::create_directories(dir / "folder.glb");
    expect_rejected(dir / "folder.glb", {"is a directory"});
    write_file(dir / "empty.glb", std::string());
    expect_rejected(dir / "empty.glb", {"empty file"});
}

TEST_F(Reject, NotGltf) {
    write_file(dir / "png.gltf", std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16));
    expect_rejected(dir / "png.gltf", {"not a glTF file", "not valid JSON"});
    write_file(dir / "array.gltf", std::string("[1, 2, 3]"));
    expect_rejected(dir / "array.gltf", {"not a glTF file", "not an object"});
    write_file(dir / "noasset.gltf", std::string("{\"meshes\": []}"));
    expect_rejected(dir / "noasset.gltf", {"no asset.version"});
    write_file(dir / "v1.gltf", std::string("{\"asset\": {\"version\": \"1.0\"}}"));
    expect_rejected(dir / "v1.gltf", {"glTF version 1.0 is not supported"});
    auto glb = one_triangle().glb();
    glb[4] = 1;  // GLB version 1
    write_file(dir / "v1.glb", glb);
    expect_rejected(dir / "v1.glb", {"GLB version 1"});
    glb = one_triangle().glb();
    glb[16] = 'X';  // first chunk type
    write_file(dir / "chunk.glb", glb);
    expect_rejected(dir / "chunk.glb", {"first chunk is not JSON"});
    const auto mem = std::string("hello");
    expect_rejected([&] { return bvh::scenes::load_gltf_from_memory(mem.data(), mem.size(), "memory-blob"); },
                    "memory-blob", {"not valid JSON"});
}

TEST_F(Reject, TruncatedFiles) {
    const auto glb = one_triangle().glb();
    for (std::size_t cut : {std::size_t(10), std::size_t(30), glb.size() / 2, glb.size() - 4}) {
        SCOPED_TRACE(cut);
        write_file(dir / "cut.glb", std::vector<unsigned char>(glb.begin(), glb.begin() + std::ptrdiff_t(cut)));
        expect_rejected(dir / "cut.glb", {"truncated"});
    }
    GltfBuilder b = one_triangle();
    const fs::path p = b.write_gltf(dir, "cut.gltf", "cut.bin");
    std::string text;
    std::getline(std::ifstream(p), text, '\0');
    write_file(p, text.substr(0, text.size() / 2));
    expect_rejected(p, {"not valid JSON"});

    b.write_gltf(dir, "shortbin.gltf", "shortbin.bin");
    fs::resize_file(dir / "shortbin.bin", b.bin.size() - 4);
    expect_rejected(dir / "shortbin.gltf", {"shortbin.bin", "truncated"});

    // GLB whose buffer claims more than the BIN chunk holds.
    // Built by hand: the builder always writes the true byteLength.
    GltfBuilder g = one_triangle();
    json d = g.doc;
    d["buffers"] = json::array({{{"byteLength", g.bin.size() + 64}}});
    std::string js = d.dump();
    while (js.size() % 4) js += ' ';
    std::vector<unsigned char> out;
    auto u32 = [&](uint32_t v) {
        for (int i = 0; i < 4; ++i) out.push_back((unsigned char)(v >> (8 * i)));
    };
    u32(0x46546C67), u32(2), u32(uint32_t(20 + js.size() + 8 + g.bin.size())), u32(uint32_t(js.size())),
        u32(0x4E4F534A);
    out.insert(out.end(), js.begin(), js.end());
    u32(uint32_t(g.bin.size())), u32(0x004E4942);
    out.insert(out.end(), g.bin.begin(), g.bin.end());
    write_file(dir / "shortchunk.glb", out);
    expect_rejected(dir / "shortchunk.glb", {"truncated GLB", "BIN chunk has"});

    // Data URI with fewer bytes than byteLength.
    json dd = json::parse(std::ifstream(b.write_gltf(dir, "uri.gltf")));
    dd["buffers"][0]["byteLength"] = b.bin.size() + 3;
    write_file(dir / "uri.gltf", dd.dump());
    expect_rejected(dir / "uri.gltf", {"data URI holds", "truncated"});
}

TEST_F(Reject, GlbWithoutBinChunk) {
    GltfBuilder b = one_triangle();
    auto glb = b.glb();
    const uint32_t json_len = uint32_t(glb[12]) | uint32_t(glb[13]) << 8;
    glb.resize(20 + json_len);
    const uint32_t total = uint32_t(glb.size());
    for (int i = 0; i < 4; ++i) glb[8 + i] = (unsigned char)(total >> (8 * i));
    write_file(dir / "nobin.glb", glb);
    expect_rejected(dir / "nobin.glb", {"no BIN chunk"});
}

TEST_F(Reject, AccessorOutOfItsBufferView) {
    GltfBuilder b = one_triangle();
    b.doc["accessors"][0]["count"] = 4;
    expect_rejected(b.write_gltf(dir, "count.gltf"), {"POSITION accessor 0", "out of bounds of bufferView 0"});
    b = one_triangle();
    b.doc["accessors"][0]["byteOffset"] = 4;
    expect_rejected(b.write_gltf(dir, "offset.gltf"), {"out of bounds of bufferView 0"});
    b = one_triangle();
    b.doc["bufferViews"][0]["byteStride"] = 16;  // 3 elements at stride 16 need 44 bytes, the view has 36
    expect_rejected(b.write_gltf(dir, "stride.gltf"), {"stride 16", "out of bounds of bufferView 0"});
    b = one_triangle();
    b.doc["accessors"][1]["count"] = 1u << 30;  // index accessor
    expect_rejected(b.write_gltf(dir, "huge.gltf"), {"index accessor 1", "out of bounds"});
    b = one_triangle();
    b.doc["bufferViews"][0]["byteStride"] = 4;  // smaller than a VEC3 float
    expect_rejected(b.write_gltf(dir, "small.gltf"), {"smaller than the element size"});
}

TEST_F(Reject, BufferViewOutOfItsBuffer) {
    GltfBuilder b = one_triangle();
    b.doc["bufferViews"][1]["byteLength"] = 400;
    expect_rejected(b.write_gltf(dir, "view.gltf"), {"bufferView 1", "out of bounds of buffer 0"});
    b = one_triangle();
    b.doc["bufferViews"][0]["byteOffset"] = 1000;
    expect_rejected(b.write_glb(dir, "view.glb"), {"bufferView 0", "out of bounds of buffer 0"});
}

TEST_F(Reject, DanglingReferences) {
    GltfBuilder b = one_triangle();
    b.doc["nodes"][0]["mesh"] = 7;
    expect_rejected(b.write_gltf(dir, "mesh.gltf"), {"node 0", "mesh 7, which does not exist"});
    b = one_triangle();
    b.doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 9;
    expect_rejected(b.write_gltf(dir, "acc.gltf"), {"POSITION accessor 9 does not exist"});
    b = one_triangle();
    b.doc["accessors"][0]["bufferView"] = 9;
    expect_rejected(b.write_gltf(dir, "bv.gltf"), {"bufferView 9, which does not exist"});
    b = one_triangle();
    b.doc["bufferViews"][0]["buffer"] = 3;
    expect_rejected(b.write_gltf(dir, "buf.gltf"), {"buffer 3, which does not exist"});
    b = one_triangle();
    b.doc["nodes"][0]["children"] = {5};
    expect_rejected(b.write_gltf(dir, "child.gltf"), {"child 5, which does not exist"});
    b = one_triangle();
    b.doc["scenes"][0]["nodes"] = {4};
    expect_rejected(b.write_gltf(dir, "root.gltf"), {"root node 4, which does not exist"});
    b = one_triangle();
    b.doc["scene"] = 2;
    expect_rejected(b.write_gltf(dir, "scene.gltf"), {"default scene 2 does not exist"});
}

TEST_F(Reject, IndexOutOfRange) {
    GltfBuilder b;
    const int p = b.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    b.mesh(json::array({GltfBuilder::prim(p, b.indices({0, 1, 2, 2, 1, 3}, kU16))}));
    b.node({{"mesh", 0}});
    b.scene({0});
    expect_rejected(b.write_gltf(dir, "oor.gltf"), {"index 3", "element 5", "out of range", "3 vertices"});
}

TEST_F(Reject, NonFinitePositions) {
    for (float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                      -std::numeric_limits<float>::infinity()}) {
        GltfBuilder b;
        const int p = b.positions({{0, 0, 0}, {1, bad, 0}, {0, 1, 0}});
        b.mesh(json::array({GltfBuilder::prim(p)}));
        b.node({{"mesh", 0}});
        b.scene({0});
        expect_rejected(b.write_glb(dir, "nan.glb"), {"POSITION accessor 0 element 1 is not finite"});
    }
    // Finite in the file, infinite in float after the node transform.
    GltfBuilder b;
    const int p = b.positions({{0, 0, 0}, {1e30f, 0, 0}, {0, 1, 0}});
    b.mesh(json::array({GltfBuilder::prim(p)}));
    b.node({{"name", "blowup"}, {"mesh", 0}, {"scale", {1e10, 1, 1}}});
    b.scene({0});
    expect_rejected(b.write_glb(dir, "scaled.glb"), {"element 1", "after the transform", "node 0 'blowup'"});
}

TEST_F(Reject, NoTriangles) {
    GltfBuilder b = one_triangle();
    b.doc["nodes"][0].erase("mesh");
    expect_rejected(b.write_gltf(dir, "nomesh.gltf"), {"no triangles"});
    b = one_triangle();
    b.doc["meshes"][0]["primitives"][0]["mode"] = 1;
    std::vector<std::string> warnings;
    const fs::path p = b.write_gltf(dir, "lines.gltf");
    expect_rejected([&] { return bvh::scenes::load_gltf(p.string(), &warnings); }, p.string(),
                    {"no triangles", "1 non-triangle"});
    EXPECT_TRUE(contains(warnings, "LINES"));
    write_file(dir / "bare.gltf", std::string("{\"asset\": {\"version\": \"2.0\"}}"));
    expect_rejected(dir / "bare.gltf", {"no triangles"});
}

TEST_F(Reject, BufferUrisOutsideTheScenesFolder) {
    GltfBuilder b = one_triangle();
    const fs::path scene_dir = dir / "scene";
    write_file(dir / "outside.bin", b.bin);  // exists: refused for where it is, not for being missing
    for (const std::string& uri : std::vector<std::string>{
             "../outside.bin", (dir / "outside.bin").string(), "sub/../../outside.bin", "%2e%2e/outside.bin",
             "file://" + (dir / "outside.bin").string(), "http://example.com/x.bin", "..\\outside.bin"}) {
        SCOPED_TRACE(uri);
        b.write_gltf(scene_dir, "s.gltf", "inside.bin");
        json d = json::parse(std::ifstream(scene_dir / "s.gltf"));
        d["buffers"][0]["uri"] = uri;
        write_file(scene_dir / "s.gltf", d.dump());
        expect_rejected(scene_dir / "s.gltf", {"buffer 0", "outside the scene's folder"});
    }
    // In-memory scenes may not refer to files at all.
    GltfBuilder m = one_triangle();
    const fs::path p = m.write_gltf(dir, "ext.gltf", "ext.bin");
    std::string text;
    std::getline(std::ifstream(p), text, '\0');
    expect_rejected([&] { return bvh::scenes::load_gltf_from_memory(text.data(), text.size(), "in-memory"); },
                    "in-memory", {"external file 'ext.bin'", "not allowed"});
}

TEST_F(Reject, UnsupportedDataUri) {
    GltfBuilder b = one_triangle();
    json d = json::parse(std::ifstream(b.write_gltf(dir, "d.gltf")));
    d["buffers"][0]["uri"] = "data:foo/bar;base64,AAAA";
    write_file(dir / "d.gltf", d.dump());
    expect_rejected(dir / "d.gltf", {"unsupported data URI"});
}

TEST_F(Reject, RecursiveAndSharedNodes) {
    GltfBuilder b = one_triangle();
    b.node({{"name", "loop"}, {"children", {2}}});  // 1
    b.node({{"children", {1}}});                    // 2
    b.scene({0, 1});
    expect_rejected(b.write_gltf(dir, "cycle.gltf"), {"node 1 'loop' is its own ancestor", "1 -> 2 -> 1"});
    b = one_triangle();
    b.doc["nodes"][0]["children"] = {0};
    expect_rejected(b.write_gltf(dir, "self.gltf"), {"node 0 is its own ancestor"});
    b = one_triangle();
    b.node({{"children", {0}}});
    b.node({{"children", {0}}});
    b.scene({1, 2});
    expect_rejected(b.write_gltf(dir, "shared.gltf"), {"node 0 is reached twice"});
    b = one_triangle();
    b.scene({0, 0});
    expect_rejected(b.write_gltf(dir, "twice.gltf"), {"node 0 is reached twice"});
    // No scene, and the only nodes form a cycle: no root at all.
    b = one_triangle();
    b.doc.erase("scenes");
    b.doc.erase("scene");
    b.doc["nodes"][0]["children"] = {1};
    b.node({{"children", {0}}});
    expect_rejected(b.write_gltf(dir, "rootless.gltf"), {"is its own ancestor"});
}

TEST_F(Reject, UnsupportedComponentTypesAndShapes) {
    GltfBuilder b = one_triangle();
    b.doc["accessors"][0]["componentType"] = kU32;
    expect_rejected(b.write_gltf(dir, "u32pos.gltf"), {"POSITION accessor 0", "unsigned int"});
    b = one_triangle();
    b.doc["accessors"][0]["type"] = "VEC2";
    expect_rejected(b.write_gltf(dir, "vec2.gltf"), {"is not VEC3"});
    b = one_triangle();
    b.doc["accessors"][1]["componentType"] = kI16;
    expect_rejected(b.write_gltf(dir, "i16idx.gltf"), {"index accessor 1", "short"});
    b = one_triangle();
    b.doc["accessors"][1]["componentType"] = kF32;
    expect_rejected(b.write_gltf(dir, "fidx.gltf"), {"index accessor 1", "float"});
    GltfBuilder c;
    const int p = c.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}});
    c.mesh(json::array({GltfBuilder::prim(p)}));  // 4 vertices as TRIANGLES
    c.node({{"mesh", 0}});
    c.scene({0});
    expect_rejected(c.write_gltf(dir, "four.gltf"), {"TRIANGLES with 4 vertices, not a multiple of 3"});
    b = one_triangle();
    b.doc["meshes"][0]["primitives"][0]["mode"] = 9;
    expect_rejected(b.write_gltf(dir, "mode.gltf"), {"unknown primitive mode 9"});
}

TEST_F(Reject, BadTransformsAndWrongTypes) {
    GltfBuilder b = one_triangle();
    b.doc["nodes"][0]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0.5, 0, 0, 0, 1};
    expect_rejected(b.write_gltf(dir, "proj.gltf"), {"node 0", "not affine"});
    b = one_triangle();
    b.doc["nodes"][0]["rotation"] = {0, 0, 0, 0};
    expect_rejected(b.write_gltf(dir, "quat.gltf"), {"rotation quaternion is zero"});
    b = one_triangle();
    b.doc["nodes"][0]["translation"] = {1, 2};
    expect_rejected(b.write_gltf(dir, "t2.gltf"), {"nodes[0].translation is not an array of 3 numbers"});
    b = one_triangle();
    b.doc["nodes"][0]["mesh"] = "0";
    expect_rejected(b.write_gltf(dir, "meshstr.gltf"), {"nodes[0].mesh is not a non-negative integer"});
    b = one_triangle();
    b.doc["meshes"][0]["primitives"][0].erase("attributes");
    expect_rejected(b.write_gltf(dir, "noattr.gltf"), {"primitives[0].attributes is not an object"});
    b = one_triangle();
    b.doc["scene"] = "zero";
    expect_rejected(b.write_gltf(dir, "scenestr.gltf"), {"scene is not a non-negative integer"});
}

TEST_F(Reject, SparseAccessorsAreChecked) {
    GltfBuilder b = one_triangle();
    const unsigned char idx[] = {7};
    const vec3 val[] = {{5, 5, 5}};
    const int vi = b.view(idx, 1);
    const int vv = b.view(val, sizeof val);
    b.doc["accessors"][0]["sparse"] = {
        {"count", 1}, {"indices", {{"bufferView", vi}, {"componentType", kU8}}}, {"values", {{"bufferView", vv}}}};
    expect_rejected(b.write_gltf(dir, "sparse.gltf"), {"sparse index 7 out of range"});
    b.doc["accessors"][0]["sparse"]["count"] = 2;  // 2 indices but the view holds 1
    expect_rejected(b.write_gltf(dir, "sparse2.gltf"), {"sparse indices", "out of bounds"});
}

TEST_F(Reject, RequiredGeometryExtensions) {
    for (const char* ext : {"KHR_draco_mesh_compression", "EXT_meshopt_compression", "EXT_mesh_gpu_instancing"}) {
        GltfBuilder b = one_triangle();
        b.doc["extensionsUsed"] = {ext};
        b.doc["extensionsRequired"] = {ext};
        expect_rejected(b.write_gltf(dir, "ext.gltf"),
                        {std::string("required extension ") + ext + " is not supported"});
    }
}

// ---------------------------------------------------------------------------
// Loader: real files from Debian's assimp-testmodels

class AssimpModels : public ::testing::Test {
protected:
    void SetUp() override {
        if (!fs::is_directory(root)) GTEST_SKIP() << root << " absent (Debian package assimp-testmodels)";
    }
    const fs::path root = BVHSIM_ASSIMP_GLTF2_DIR;
};

TEST_F(AssimpModels, MalformedFilesAreRejectedForTheRightReason) {
    const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
        {"IndexOutOfRange/IndexOutOfRange.gltf", {"index 255", "out of range", "24 vertices"}},
        {"IndexOutOfRange/AllIndicesOutOfRange.gltf", {"index 65535", "out of range"}},
        {"BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", {"POSITION accessor 2", "is not finite"}},
        {"MissingBin/BoxTextured.gltf", {"BoxTextured0.bin", "not found"}},
        {"RecursiveNodes/RecursiveNodes.gltf", {"node 0 is its own ancestor", "0 -> 1 -> 0"}},
        {"wrongTypes/badArray.gltf", {"meshes[0].primitives is not an array"}},
        {"SchemaFailures/sceneWrongType.gltf", {"scene is not a non-negative integer"}},
        {"TestNoRootNode/NoScene.gltf", {"default scene 0 does not exist"}},
        {"TestNoRootNode/SceneWithoutNodes.gltf", {"no triangles"}},
        {"IncorrectVertexArrays/Cube.gltf", {"'TruncatedCube'", "TRIANGLES with 35 vertices"}},
        {"draco/2CylinderEngine.gltf", {"KHR_draco_mesh_compression is not supported"}},
    };
    for (const auto& [file, parts] : cases) {
        SCOPED_TRACE(file);
        expect_rejected(root / file, parts);
    }
}

TEST_F(AssimpModels, ValidGeometryLoads) {
    // wrongTypes/* other than badArray break materials only, which are not read.
    const std::vector<std::pair<std::string, std::size_t>> cases = {
        {"BoxTextured-glTF/BoxTextured.gltf", 12},
        {"BoxTextured-glTF-Binary/BoxTextured.glb", 12},
        {"BoxTextured-glTF-Embedded/BoxTextured.gltf", 12},
        {"BoxBadNormals-glTF-Binary/BoxBadNormals.glb", 12},
        {"wrongTypes/badExtension.gltf", 12},
        {"wrongTypes/badNumber.gltf", 12},
        {"wrongTypes/badObject.gltf", 12},
        {"wrongTypes/badString.gltf", 12},
        {"wrongTypes/badUint.gltf", 12},
        {"2CylinderEngine-glTF-Binary/2CylinderEngine.glb", 121496},
    };
    for (const auto& [file, tris] : cases) {
        SCOPED_TRACE(file);
        const Scene s = bvh::scenes::load_gltf((root / file).string());
        EXPECT_EQ(s.triangle_count(), tris);
        expect_valid(s);
    }
}

TEST_F(AssimpModels, PrimitiveModesFromTheAssetGenerator) {
    // 00-03, 07-10: points and lines (skipped -> no triangles); 04-06, 11-15:
    // a quad as strip, fan, triangles, with u8/u16/u32 indices or none.
    for (int i = 0; i <= 15; ++i) {
        const std::string name = "glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_" +
                                 std::string(i < 10 ? "0" : "") + std::to_string(i) + ".gltf";
        SCOPED_TRACE(name);
        const fs::path p = root / name;
        const bool lines_or_points = i <= 3 || (i >= 7 && i <= 10);
        if (lines_or_points) {
            std::vector<std::string> warnings;
            expect_rejected([&] { return bvh::scenes::load_gltf(p.string(), &warnings); }, p.string(),
                            {"no triangles"});
            EXPECT_TRUE(contains(warnings, "skipped"));
        } else {
            const Scene s = bvh::scenes::load_gltf(p.string());
            ASSERT_EQ(s.triangle_count(), 2u);
            // The two triangles tile the quad [-0.5, 0.5]^2: total area 1.
            double area = 0;
            for (std::size_t t = 0; t < 2; ++t) {
                const auto v = tri(s, t);
                area += 0.5 * std::abs(double(v[1].x - v[0].x) * (v[2].y - v[0].y) -
                                       double(v[2].x - v[0].x) * (v[1].y - v[0].y));
            }
            EXPECT_NEAR(area, 1.0, 1e-6);
        }
    }
}

// ---------------------------------------------------------------------------
// Loader: the shared real scenes (../shared/scenes)

class SharedScenes : public ::testing::Test {
protected:
    void SetUp() override {
        if (!fs::is_regular_file(root / "MANIFEST.tsv")) GTEST_SKIP() << root << " absent";
    }
    // file -> (triangles, bounding box text) from MANIFEST.tsv
    std::map<std::string, std::pair<std::size_t, std::string>> manifest() const {
        std::map<std::string, std::pair<std::size_t, std::string>> m;
        std::ifstream f(root / "MANIFEST.tsv");
        std::string line;
        std::getline(f, line);  // header
        while (std::getline(f, line)) {
            std::istringstream row(line);
            std::string file, tris, verts, box;
            std::getline(row, file, '\t');
            std::getline(row, tris, '\t');
            std::getline(row, verts, '\t');
            std::getline(row, box, '\t');
            m[file] = {std::stoul(tris), box};
        }
        return m;
    }
    const fs::path root = BVHSIM_SHARED_SCENES;
};

TEST_F(SharedScenes, TriangleCountsMatchTheManifest) {
    const auto m = manifest();
    ASSERT_EQ(m.at("legocar_tinybvh.glb").first, 10992u);
    ASSERT_EQ(m.at("bunny_tinybvh.glb").first, 69630u);
    for (const char* file : {"legocar_tinybvh.glb", "bunny_tinybvh.glb", "suzanne_tinybvh.glb", "head_tinybvh.glb",
                             "unity_bvharticle.glb", "bigben_bvharticle.glb"}) {
        SCOPED_TRACE(file);
        const Scene s = bvh::scenes::load_scene((root / file).string());
        EXPECT_EQ(s.triangle_count(), m.at(file).first);
        expect_valid(s);
    }
}

TEST_F(SharedScenes, LegocarBoundsMatchTheManifest) {
    const Scene s = bvh::scenes::load_gltf((root / "legocar_tinybvh.glb").string());
    vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (const vec3& v : s.vertices) {
        lo = glm::min(lo, v);
        hi = glm::max(hi, v);
    }
    // [-2.49737,-2.99257,-5]..[2.49737,2.99257,5]
    EXPECT_NEAR(lo.x, -2.49737, 1e-5);
    EXPECT_NEAR(lo.y, -2.99257, 1e-5);
    EXPECT_NEAR(lo.z, -5.0, 1e-5);
    EXPECT_NEAR(hi.x, 2.49737, 1e-5);
    EXPECT_NEAR(hi.y, 2.99257, 1e-5);
    EXPECT_NEAR(hi.z, 5.0, 1e-5);
    EXPECT_EQ(s.vertices.size(), 5915u);  // every vertex of the file is used
}

// ---------------------------------------------------------------------------
// Generators

uint64_t fnv1a(const Scene& s) {
    uint64_t h = 0xcbf29ce484222325ull;
    auto mix = [&](const void* p, std::size_t n) {
        for (std::size_t i = 0; i < n; ++i) h = (h ^ static_cast<const unsigned char*>(p)[i]) * 0x100000001b3ull;
    };
    mix(s.vertices.data(), s.vertices.size() * sizeof(vec3));
    mix(s.indices.data(), s.indices.size() * sizeof(uint32_t));
    return h;
}

struct Extent {
    vec3 lo{std::numeric_limits<float>::max()}, hi{-std::numeric_limits<float>::max()};
    explicit Extent(const Scene& s) {
        for (const vec3& v : s.vertices) {
            lo = glm::min(lo, v);
            hi = glm::max(hi, v);
        }
    }
};

TEST(Prng, SplitMix64MatchesTheReference) {
    bvh::scenes::SplitMix64 r(0);
    EXPECT_EQ(r.next(), 0xE220A8397B1DCDAFull);  // splitmix64.c, state 0
    bvh::scenes::SplitMix64 u(42);
    for (int i = 0; i < 1000; ++i) {
        const double x = u.uniform();
        ASSERT_GE(x, 0.0);
        ASSERT_LT(x, 1.0);
        ASSERT_LT(u.below(7), 7u);
    }
}

TEST(Prng, DeterministicSinCosAreAccurate) {
    for (double x = -100.0; x <= 100.0; x += 0.0137) {
        ASSERT_NEAR(bvh::scenes::deterministic_sin(x), std::sin(x), 1e-14) << x;
        ASSERT_NEAR(bvh::scenes::deterministic_cos(x), std::cos(x), 1e-14) << x;
    }
    EXPECT_EQ(bvh::scenes::deterministic_sin(0.0), 0.0);
    EXPECT_EQ(bvh::scenes::deterministic_cos(0.0), 1.0);
}

TEST(Generators, SameSeedSameSceneDifferentSeedDifferentScene) {
    using namespace bvh::scenes;
    const std::vector<std::function<Scene(uint64_t)>> makers = {
        [](uint64_t s) { return make_cloth(s, 5000); },
        [](uint64_t s) { return make_room(s, 30000); },
        [](uint64_t s) { return make_scan(s, 5000); },
        [](uint64_t s) { return make_teapot_in_stadium(s, 2000); },
        [](uint64_t s) { return make_degenerate(DegenerateKind::RandomSoup, s, 100); },
        [](uint64_t s) { return make_degenerate(DegenerateKind::AreaOverflow, s, 100); },
    };
    for (std::size_t i = 0; i < makers.size(); ++i) {
        SCOPED_TRACE(i);
        const Scene a = makers[i](7), b = makers[i](7), c = makers[i](8);
        EXPECT_EQ(a.vertices, b.vertices);
        EXPECT_EQ(a.indices, b.indices);
        EXPECT_NE(a.vertices, c.vertices);
        expect_valid(a);
    }
}

TEST(Generators, GoldenHashesPinTheOutputBits) {
    // Same bits on every conforming build (no libm, no std distributions). A
    // deliberate generator change updates these numbers.
    using namespace bvh::scenes;
    const std::vector<std::pair<std::string, uint64_t>> got = {
        {"cloth", fnv1a(make_cloth(1, 2000))},
        {"room", fnv1a(make_room(1, 30000))},
        {"scan", fnv1a(make_scan(1, 1200))},
        {"teapot", fnv1a(make_teapot_in_stadium(1, 1200))},
        {"soup", fnv1a(make_degenerate(DegenerateKind::RandomSoup, 1, 100))},
    };
    const std::map<std::string, uint64_t> want = {
        {"cloth", 0x7cbe08d74c132acbull},  {"room", 0x836487c338d3b50full}, {"scan", 0x74c61d5c4d014ed4ull},
        {"teapot", 0x1a0f1d523c923c51ull}, {"soup", 0x17a4f3bc9b182047ull},
    };
    for (const auto& [name, hash] : got) EXPECT_EQ(hash, want.at(name)) << name << std::hex << " 0x" << hash;
}

TEST(Generators, SizesAreAboutTheTarget) {
    using namespace bvh::scenes;
    const auto near = [](std::size_t got, std::size_t want, double tol) {
        return std::abs(double(got) - double(want)) <= tol * double(want);
    };
    const Scene cloth = make_cloth(3);
    EXPECT_TRUE(near(cloth.triangle_count(), 92000, 0.01)) << cloth.triangle_count();
    const Scene room = make_room(3);
    EXPECT_EQ(room.triangle_count(), 280000u);  // topped up exactly
    EXPECT_EQ(make_room(3, 50001).triangle_count(), 50000u);
    for (std::size_t t : {12u, 1000u, 100000u}) {
        const Scene scan = make_scan(3, t);
        EXPECT_TRUE(near(scan.triangle_count(), t, 0.05)) << t << " -> " << scan.triangle_count();
    }
    EXPECT_EQ(make_scan(3, 1).triangle_count(), 12u);  // the smallest cube-sphere
}

TEST(Generators, ScanIsClosedAndWatertight) {
    const Scene s = bvh::scenes::make_scan(5, 3000);
    std::map<std::pair<uint32_t, uint32_t>, int> edges;  // directed edge -> uses
    for (std::size_t t = 0; t < s.triangle_count(); ++t) {
        for (int k = 0; k < 3; ++k) ++edges[{s.indices[3 * t + k], s.indices[3 * t + (k + 1) % 3]}];
    }
    for (const auto& [e, n] : edges) {
        ASSERT_EQ(n, 1) << "edge used twice in the same direction";
        ASSERT_EQ(edges.count({e.second, e.first}), 1u) << "boundary edge " << e.first << "-" << e.second;
    }
    // Euler characteristic of a sphere: V - E + F = 2.
    EXPECT_EQ(int64_t(s.vertices.size()) - int64_t(edges.size() / 2) + int64_t(s.triangle_count()), 2);
}

TEST(Generators, ClothAndRoomHaveTheirShape) {
    const Extent cloth(bvh::scenes::make_cloth(1, 20000));
    EXPECT_GT(cloth.hi.y, 1.0f);  // lies on top of the unit sphere
    EXPECT_LT(cloth.hi.y, 1.1f);
    EXPECT_LT(cloth.lo.y, -1.5f);  // and hangs down around it
    const Extent room(bvh::scenes::make_room(1, 30000));
    EXPECT_EQ(room.lo.x, -12.0f);  // walls bound everything
    EXPECT_EQ(room.hi.x, 12.0f);
    EXPECT_EQ(room.lo.y, 0.0f);
    EXPECT_EQ(room.hi.y, 4.0f);
    EXPECT_EQ(room.lo.z, -9.0f);
    EXPECT_EQ(room.hi.z, 9.0f);
}

TEST(Generators, TeapotInStadiumMixesScales) {
    const Scene s = bvh::scenes::make_teapot_in_stadium(1, 5000, 1e5);
    std::size_t small = 0, huge = 0;
    for (std::size_t t = 0; t < s.triangle_count(); ++t) {
        const auto v = tri(s, t);
        float r = 0;
        for (const vec3& p : v) r = std::max(r, glm::length(p));
        if (r < 1.5f) ++small;
        if (r > 5e4f) ++huge;
    }
    EXPECT_NEAR(double(small), 5000.0, 250.0);
    EXPECT_EQ(huge, 80u);
    EXPECT_EQ(small + huge, s.triangle_count());
    const Extent e(s);
    EXPECT_NEAR(e.hi.x, 1e5f, 1e3f);
}

TEST(Generators, DegenerateKindsHaveTheirProperties) {
    using namespace bvh::scenes;
    using K = DegenerateKind;
    EXPECT_EQ(make_degenerate(K::Single, 1, 99).triangle_count(), 1u);

    const Scene ident = make_degenerate(K::Identical, 1, 500);
    ASSERT_EQ(ident.triangle_count(), 500u);
    for (std::size_t t = 1; t < 500; ++t) ASSERT_EQ(tri(ident, t), tri(ident, 0));

    const Extent plane(make_degenerate(K::Plane, 1, 1000));
    EXPECT_EQ(plane.lo.z, plane.hi.z);
    EXPECT_GT(plane.hi.x - plane.lo.x, 1.0f);
    EXPECT_GT(plane.hi.y - plane.lo.y, 1.0f);

    const Scene line = make_degenerate(K::Line, 1, 1000);
    const Extent le(line);
    EXPECT_EQ(le.lo.y, le.hi.y);
    EXPECT_EQ(le.lo.z, le.hi.z);
    EXPECT_GT(le.hi.x - le.lo.x, 1.0f);
    for (std::size_t t = 0; t < line.triangle_count(); ++t) {
        const auto v = tri(line, t);
        ASSERT_EQ(glm::length(glm::cross(v[1] - v[0], v[2] - v[0])), 0.0f);  // segments: zero area
    }

    const Scene huge = make_degenerate(K::HugeCoords, 1, 1000);
    const Extent he(huge);
    EXPECT_GT(std::max(-he.lo.x, he.hi.x), 9e29f);
    EXPECT_LT(std::max(-he.lo.x, he.hi.x), 1.2e30f);
    expect_valid(huge);

    const Scene tiny = make_degenerate(K::TinyCoords, 1, 1000);
    const Extent te(tiny);
    EXPECT_GT(te.hi.x, 9e-31f);
    EXPECT_LT(te.hi.x, 1.2e-30f);
    for (const vec3& v : tiny.vertices) {
        for (float c : {v.x, v.y, v.z}) ASSERT_TRUE(c == 0.0f || std::abs(c) >= std::numeric_limits<float>::min());
    }

    const Scene area = make_degenerate(K::AreaOverflow, 1, 1000);
    expect_valid(area);
    std::size_t overflowing = 0;
    for (std::size_t t = 0; t < area.triangle_count(); ++t) {
        const auto v = tri(area, t);
        const vec3 d = glm::max(glm::max(v[0], v[1]), v[2]) - glm::min(glm::min(v[0], v[1]), v[2]);
        const float sa = 2.0f * (d.x * d.y + d.y * d.z + d.z * d.x);  // float, as the hardware computes it
        if (std::isinf(sa)) ++overflowing;
    }
    EXPECT_GT(overflowing, 500u);
    EXPECT_LT(overflowing, 1000u);  // sizes spread from 1e20 to 1e37
    const Extent ae(area);
    const vec3 d = ae.hi - ae.lo;
    EXPECT_TRUE(std::isinf(2.0f * (d.x * d.y + d.y * d.z + d.z * d.x)));
    EXPECT_TRUE(std::isfinite(d.x) && std::isfinite(d.y) && std::isfinite(d.z));

    EXPECT_EQ(make_degenerate(K::FewPrims, 1, 5).triangle_count(), 5u);
    EXPECT_EQ(make_degenerate(K::RandomSoup, 1, 321).triangle_count(), 321u);
}

// ---------------------------------------------------------------------------
// Built-in scenes

TEST(Builtin, DefaultSceneIsTheShippedFile) {
    const Scene s = bvh::scenes::default_scene();
    EXPECT_EQ(s.name, "default");
    ASSERT_EQ(s.triangle_count(), 5020u);
    expect_valid(s);
    for (std::size_t t = 0; t < 800; ++t) {  // node 0: the 20x20 ground grid at y = 0 comes first
        for (const vec3& v : tri(s, t)) ASSERT_EQ(v.y, 0.0f) << t;
    }
    const Scene file = bvh::scenes::load_gltf(BVHSIM_SCENES_DATA_DIR "/default.glb");
    EXPECT_EQ(file.vertices, s.vertices);
    EXPECT_EQ(file.indices, s.indices);
}

TEST(Builtin, NamesAreUniqueAndLookupWorks) {
    std::set<std::string> names;
    for (const auto& b : bvh::scenes::builtin_scenes()) {
        EXPECT_TRUE(names.insert(b.name).second) << b.name;
        EXPECT_FALSE(b.description.empty()) << b.name;
    }
    for (const char* n : {"default", "cloth", "room", "scan-100k", "scan-1m", "teapot-stadium", "degenerate-identical",
                          "degenerate-plane", "degenerate-line", "huge-coords", "tiny-coords", "area-overflow",
                          "few-prims", "single"}) {
        EXPECT_TRUE(names.count(n)) << n;
    }
    try {
        bvh::scenes::load_scene("no-such-scene");
        ADD_FAILURE() << "unknown name accepted";
    } catch (const SceneError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("no-such-scene"), std::string::npos) << msg;
        EXPECT_NE(msg.find("--list-scenes"), std::string::npos) << msg;
        EXPECT_EQ(msg.find("builtin_scenes()"), std::string::npos) << "internal name in: " << msg;
        for (const auto& b : bvh::scenes::builtin_scenes()) EXPECT_NE(msg.find(b.name), std::string::npos) << b.name;
    }
    // A path is recognised by its extension, in any letter case.
    expect_rejected([] { return bvh::scenes::load_scene("/nonexistent/scene.GLB"); }, "/nonexistent/scene.GLB",
                    {"file not found"});
}

// scan:N (issue 10, item 4): 12 n^2 triangles, n = round(sqrt(N / 12)); the
// exact count is held to the triangle limit, and a malformed N is named.
TEST(Builtin, SizedScanHasItsCountAndIsHeldToTheLimit) {
    using bvh::scenes::load_scene;
    const Scene s = load_scene("scan:1200");
    EXPECT_EQ(s.name, "scan:1200");
    EXPECT_EQ(s.triangle_count(), 1200u);                         // n = 10
    EXPECT_EQ(load_scene("scan:1k").triangle_count(), 972u);      // 1000 / 12 = 83.3, n = 9
    EXPECT_EQ(bvh::scenes::scan_triangles(10000000), 10002828u);  // scan:10M: n = 913
    // The same geometry as make_scan of that target.
    const Scene direct = bvh::scenes::make_scan(1, 1200);
    EXPECT_EQ(s.indices, direct.indices);
    EXPECT_EQ(s.vertices, direct.vertices);
    // At the limit and one below it; a target under the limit whose 12 n^2 is above it.
    EXPECT_EQ(load_scene("scan:1200", nullptr, {1200, "--max-triangles"}).triangle_count(), 1200u);
    expect_rejected(
        [] {
            return load_scene("scan:1200", nullptr, {1199, "--max-triangles"});
        },
        "scan:1200", {"1200 triangles, must be in [12, 1199]", "--max-triangles"});
    expect_rejected(
        [] {
            return load_scene("scan:1150", nullptr, {1199, "--max-triangles"});
        },
        "scan:1150", {"makes 1200 triangles (12 n^2 nearest 1150), above the limit of 1199 (--max-triangles)"});
    EXPECT_EQ(load_scene("scan:12").triangle_count(), 12u);
    expect_rejected([] { return load_scene("scan:11"); }, "scan:11", {"must be in [12, "});
    for (const char* bad : {"scan:", "scan:abc", "scan:10G", "scan:-5", "scan:1.5M", "scan:99999999999", "scan:10 "})
        expect_rejected([bad] { return load_scene(bad); }, bad, {"N of scan:N must be a whole number"});
    ASSERT_EQ(bvh::scenes::sized_scene_forms().size(), 1u);
    EXPECT_EQ(bvh::scenes::sized_scene_forms()[0].first, "scan:N");
}

class BuiltinEach : public ::testing::TestWithParam<std::string> {};

TEST_P(BuiltinEach, LoadsValidAndDeterministic) {
    const Scene a = bvh::scenes::load_scene(GetParam());
    EXPECT_EQ(a.name, GetParam());
    expect_valid(a);
    if (a.triangle_count() <= 100000) {
        const Scene b = bvh::scenes::load_scene(GetParam());
        EXPECT_EQ(a.vertices, b.vertices);
        EXPECT_EQ(a.indices, b.indices);
    }
}

std::vector<std::string> builtin_names() {
    std::vector<std::string> n;
    for (const auto& b : bvh::scenes::builtin_scenes()) n.push_back(b.name);
    return n;
}

INSTANTIATE_TEST_SUITE_P(All, BuiltinEach, ::testing::ValuesIn(builtin_names()),
                         [](const ::testing::TestParamInfo<std::string>& i) {
                             std::string s = i.param;
                             for (char& c : s)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return s;
                         });

// ---------------------------------------------------------------------------
// Hostile files (issue 9, item 14): each was a crash, a blow-up, a leak of a
// file outside the folder, or a flood of output before the loader refused it.

class Hostile : public TempDir {};

// `depth` nested arrays: "[[[...]]]".
std::string nested_arrays(std::size_t depth) { return std::string(depth, '[') + std::string(depth, ']'); }

// one_triangle() with `value` (raw JSON text) spliced in as node 0's `key`.
std::string with_raw_member(const std::string& key, const std::string& value) {
    std::string text = one_triangle().doc.dump();
    json probe = json::parse(text);
    probe["nodes"][0][key] = "@@";
    text = probe.dump();
    text.replace(text.find("\"@@\""), 4, value);
    return text;
}

TEST_F(Hostile, DeepJsonNestingIsRefusedBeforeAnyRecursiveParse) {
    // 20,000 levels overflowed the stack in tinygltf's recursive conversion of
    // extras/extensions (a segmentation fault, not an error).
    for (const char* key : {"extras", "extensions", "no_such_key"}) {
        SCOPED_TRACE(key);
        const std::string deep =
            std::string(key) == "extensions" ? "{\"X\": " + nested_arrays(20000) + "}" : nested_arrays(20000);
        const std::string text = with_raw_member(key, deep);
        EXPECT_LT(text.size(), 120000u);
        write_file(dir / "deep.gltf", text);
        expect_rejected(dir / "deep.gltf", {"nested more than 128 levels"});
        expect_rejected([&] { return bvh::scenes::load_gltf_from_memory(text.data(), text.size(), "deep"); }, "deep",
                        {"nested more than 128 levels"});
    }
    // In a GLB's JSON chunk too.
    GltfBuilder b = one_triangle();
    b.doc["nodes"][0]["extras"] = json::parse(nested_arrays(200));
    expect_rejected(b.write_glb(dir, "deep.glb"), {"GLB JSON chunk nested more than 128"});
    // Brackets inside strings are text, not nesting; 120 levels of real extras load.
    b = one_triangle();
    b.doc["nodes"][0]["name"] = std::string(5000, '[');
    b.doc["nodes"][0]["extras"] = json::parse(nested_arrays(120));
    EXPECT_EQ(bvh::scenes::load_gltf(b.write_glb(dir, "ok.glb").string()).triangle_count(), 1u);
}

// A buffer of byteLength 0 (glTF requires at least 1): a GLB's escaped as
// vector::_M_range_check (exit 3, no file named), a .gltf's was called an
// empty file although its .bin is not (issue 21 item 10).
TEST_F(Hostile, BufferOfByteLengthZeroIsRefusedByName) {
    GltfBuilder b = one_triangle();
    b.byte_length = 0;
    expect_rejected(b.write_glb(dir, "zero.glb"), {"buffer 0: byteLength is 0 (glTF requires at least 1 byte)"});
    const fs::path gltf = b.write_gltf(dir, "zero.gltf", "zero.bin");
    EXPECT_GT(fs::file_size(dir / "zero.bin"), 0u);
    expect_rejected(gltf, {"buffer 0: byteLength is 0"});
    try {
        bvh::scenes::load_gltf(gltf.string());
    } catch (const SceneError& e) {
        EXPECT_EQ(std::string(e.what()).find("empty"), std::string::npos) << e.what();
    }
    expect_rejected(b.write_gltf(dir, "zero_data.gltf"), {"buffer 0: byteLength is 0"});
}

// Only regular files are scenes: a FIFO blocked the read until killed, and
// /dev/zero was "an empty file" (issue 21 item 11).
TEST_F(Hostile, AFifoOrADeviceIsNotAScene) {
    ASSERT_EQ(::mkfifo((dir / "scene.glb").c_str(), 0600), 0);
    ASSERT_EQ(::mkfifo((dir / "scene_noext").c_str(), 0600), 0);
    // A watchdog opens the FIFO's other end, so a loader that blocks in open() fails instead of hanging.
    std::atomic<bool> done{false};
    std::thread watchdog([&] {
        for (int i = 0; i < 100 && !done; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
        for (const char* f : {"scene.glb", "scene_noext"}) {
            const int fd = ::open((dir / f).c_str(), O_WRONLY | O_NONBLOCK);
            if (fd >= 0) ::close(fd);
        }
    });
    expect_rejected(dir / "scene.glb", {"scene.glb: is a FIFO, not a glTF file"});
    expect_rejected([&] { return bvh::scenes::load_scene((dir / "scene_noext").string()); },
                    (dir / "scene_noext").string(), {"is a FIFO"});
    done = true;
    watchdog.join();
    expect_rejected([] { return bvh::scenes::load_gltf("/dev/zero"); }, "/dev/zero",
                    {"/dev/zero: is a device, not a glTF file"});
    expect_rejected([] { return bvh::scenes::load_scene("/dev/zero"); }, "/dev/zero", {"is a device"});
}

// A skin without its joints, or with joints that are not node indices:
// tinygltf refused it with an empty reason ("malformed glTF: "; issue 21 item 17).
TEST_F(Hostile, SkinJointsMissingOrMalformedAreNamed) {
    const std::pair<json, std::string> cases[] = {
        {json::object(), "skins[0].joints is missing"},
        {{{"joints", "x"}}, "skins[0].joints is not an array"},
        {{{"joints", {0, "a"}}}, "skins[0].joints[1] is not a non-negative integer"},
        {{{"joints", {-1}}}, "skins[0].joints[0] is not a non-negative integer"},
        {{{"joints", {0}}, {"inverseBindMatrices", 1.5}}, "skins[0].inverseBindMatrices is not a non-negative integer"},
    };
    for (const auto& [skin, want] : cases) {
        SCOPED_TRACE(skin.dump());
        GltfBuilder b = one_triangle();
        b.doc["skins"] = json::array({skin});
        expect_rejected(b.write_gltf(dir, "skin.gltf"), {want});
    }
    GltfBuilder b = one_triangle();
    b.doc["skins"] = json::array({1});
    expect_rejected(b.write_gltf(dir, "skin.gltf"), {"skins[0] is not an object"});
}

TEST_F(Hostile, AccessorWithoutBufferViewAndHugeCountIsRefusedBeforeExpanding) {
    // The spec lets an accessor without bufferView read as zeros: 460 bytes
    // claimed 4294967295 vertices (1.4 G triangles, tens of GB).
    const json doc = {{"asset", {{"version", "2.0"}}},
                      {"accessors", json::array({{{"componentType", kF32}, {"count", 4294967295u}, {"type", "VEC3"}}})},
                      {"meshes", json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", 0}}}}})}}})},
                      {"nodes", json::array({{{"mesh", 0}}})},
                      {"scenes", json::array({{{"nodes", {0}}}})},
                      {"scene", 0}};
    const std::string text = doc.dump();
    EXPECT_LT(text.size(), 460u);
    write_file(dir / "zeros.gltf", text);
    expect_rejected(dir / "zeros.gltf",
                    {"expands to 1431655765 triangles", "more than the limit of 10800000", "max_triangles"});
    // As a fan (tinygltf itself refuses index accessors without a bufferView).
    json fan = doc;
    fan["meshes"][0]["primitives"][0]["mode"] = 6;
    write_file(dir / "fan.gltf", fan.dump());
    expect_rejected(dir / "fan.gltf", {"expands to 4294967293 triangles"});
    // An accessor with a bufferView counts what the view holds: a huge count
    // there is out of bounds (a broken file), not a large scene.
    GltfBuilder b = one_triangle();
    b.doc["accessors"][1]["count"] = 4294967295u;
    expect_rejected(b.write_gltf(dir, "view.gltf"), {"index accessor 1", "out of bounds"});
    // Under the limit, zeros are a valid (degenerate) scene: the limit is exact.
    json small = doc;
    small["accessors"][0]["count"] = 30;
    write_file(dir / "small.gltf", small.dump());
    const std::string name = "--max-triangles";
    EXPECT_EQ(bvh::scenes::load_gltf((dir / "small.gltf").string(), nullptr, {10, name}).triangle_count(), 10u);
    expect_rejected(
        [&] {
            return bvh::scenes::load_gltf((dir / "small.gltf").string(), nullptr, {9, name});
        },
        (dir / "small.gltf").string(), {"expands to 10 triangles", "limit of 9 (--max-triangles)"});
}

TEST_F(Hostile, SparseAccessorWithHugeCountIsNotMaterialised) {
    // A sparse accessor was copied densely (count x 3 doubles): 2^31 elements
    // are 48 GB. Now only its overrides are kept; the triangles come from a
    // small index accessor, so the file is a valid 1-triangle scene.
    GltfBuilder b;
    const unsigned char sparse_idx[] = {1, 2};
    const vec3 sparse_val[] = {{1, 0, 0}, {0, 1, 0}};
    const int vi = b.view(sparse_idx, sizeof sparse_idx);
    const int vv = b.view(sparse_val, sizeof sparse_val);
    const int pos = b.accessor({{"componentType", kF32},
                                {"count", 4000000000u},
                                {"type", "VEC3"},
                                {"sparse",
                                 {{"count", 2},
                                  {"indices", {{"bufferView", vi}, {"componentType", kU8}}},
                                  {"values", {{"bufferView", vv}}}}}});
    const int idx = b.indices({0, 1, 2});
    b.mesh(json::array({GltfBuilder::prim(pos, idx)}));
    b.node({{"mesh", 0}});
    b.scene({0});
    const Scene s = bvh::scenes::load_gltf(b.write_glb(dir, "sparse.glb").string());
    ASSERT_EQ(s.triangle_count(), 1u);
    expect_tri(s, 0, {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}});
}

TEST_F(Hostile, InstancingIsCountedBeforeExpanding) {
    // One mesh of 1000 triangles (3000 u8 indices over 3 vertices) instanced
    // by 11000 nodes: 11 M triangles (above the default limit) from a file of about 200 KB.
    GltfBuilder b;
    const int pos = b.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    std::vector<uint32_t> idx;
    for (int t = 0; t < 1000; ++t) idx.insert(idx.end(), {0, 1, 2});
    b.mesh(json::array({GltfBuilder::prim(pos, b.indices(idx, kU8))}));
    std::vector<int> roots;
    for (int n = 0; n < 11000; ++n) roots.push_back(b.node({{"mesh", 0}}));
    b.scene(roots);
    const fs::path p = b.write_glb(dir, "instanced.glb");
    EXPECT_LT(fs::file_size(p), 250000u);
    // The message gives the total, which only the count (not the expansion,
    // which would stop at the limit) can know.
    expect_rejected(p, {"expands to 11000000 triangles", "every mesh instance counted", "limit of 10800000"});
    // Nested instancing counts every path: 2 parents x 2 children x 3 triangles = 12.
    GltfBuilder n;
    const int p3 = n.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    n.mesh(json::array({GltfBuilder::prim(p3, n.indices({0, 1, 2, 0, 2, 1, 1, 2, 0}))}));
    n.node({{"mesh", 0}, {"children", {2, 3}}});
    n.node({{"mesh", 0}, {"children", {4, 5}}});
    for (int k = 0; k < 4; ++k) n.node({{"mesh", 0}});
    n.scene({0, 1});
    const fs::path np = n.write_glb(dir, "nested.glb");
    EXPECT_EQ(bvh::scenes::load_gltf(np.string(), nullptr, {18, "limit"}).triangle_count(), 18u);
    expect_rejected(
        [&] {
            return bvh::scenes::load_gltf(np.string(), nullptr, {17, "limit"});
        },
        np.string(), {"expands to 18 triangles", "limit of 17 (limit)"});
}

TEST_F(Hostile, EmptyPrimitiveInstancesAreCountedToo) {
    // 1000 POINTS primitives instanced by 11000 nodes: no triangles, but 11 M
    // primitive instances to walk. Refused by the same limit.
    GltfBuilder b = one_triangle();
    const int p = b.positions({{0, 0, 0}});
    json prims = json::array();
    for (int k = 0; k < 1000; ++k) prims.push_back(GltfBuilder::prim(p, -1, 0));
    b.mesh(prims);
    std::vector<int> roots = {0};
    for (int n = 0; n < 11000; ++n) roots.push_back(b.node({{"mesh", 1}}));
    b.scene(roots);
    expect_rejected(b.write_glb(dir, "points.glb"), {"has 11000001 primitive instances", "limit of 10800000"});
}

TEST_F(Hostile, SymlinkOutOfTheSceneFolderIsRefused) {
    // The check was on the URI text: data.bin -> /etc/passwd was read as
    // geometry. Now the real path must lie inside the scene's real folder.
    GltfBuilder b = one_triangle();
    const fs::path scene_dir = dir / "scene";
    write_file(dir / "secret.bin", b.bin);  // a valid buffer, so only the link's target is wrong
    b.write_gltf(scene_dir, "s.gltf", "data.bin");
    fs::remove(scene_dir / "data.bin");
    fs::create_symlink(dir / "secret.bin", scene_dir / "data.bin");
    expect_rejected(scene_dir / "s.gltf", {"buffer 0", "is a link to", "secret.bin", "outside the scene's folder"});
    // Relative links and links through a linked subfolder are resolved as well.
    fs::remove(scene_dir / "data.bin");
    fs::create_symlink("../secret.bin", scene_dir / "data.bin");
    expect_rejected(scene_dir / "s.gltf", {"is a link to", "outside the scene's folder"});
    fs::remove(scene_dir / "data.bin");
    fs::create_directories(dir / "elsewhere");
    write_file(dir / "elsewhere" / "data.bin", b.bin);
    fs::create_directory_symlink(dir / "elsewhere", scene_dir / "sub");
    json d = json::parse(std::ifstream(scene_dir / "s.gltf"));
    d["buffers"][0]["uri"] = "sub/data.bin";
    write_file(scene_dir / "s.gltf", d.dump());
    expect_rejected(scene_dir / "s.gltf", {"is a link to", "outside the scene's folder"});
    if (fs::is_regular_file("/etc/passwd")) {
        fs::create_symlink("/etc/passwd", scene_dir / "passwd.bin");
        d["buffers"][0]["uri"] = "passwd.bin";
        d["buffers"][0]["byteLength"] = 36;
        write_file(scene_dir / "s.gltf", d.dump());
        expect_rejected(scene_dir / "s.gltf", {"is a link to '/etc/passwd'", "outside the scene's folder"});
    }
    // A link that stays inside the folder is fine, and so is a scene reached
    // through a linked folder (its buffer is inside the real folder).
    write_file(scene_dir / "real.bin", b.bin);
    fs::create_symlink("real.bin", scene_dir / "alias.bin");
    d["buffers"][0]["uri"] = "alias.bin";
    d["buffers"][0]["byteLength"] = b.bin.size();
    write_file(scene_dir / "s.gltf", d.dump());
    EXPECT_EQ(bvh::scenes::load_gltf((scene_dir / "s.gltf").string()).triangle_count(), 1u);
    fs::create_directory_symlink(scene_dir, dir / "linked_scene");
    EXPECT_EQ(bvh::scenes::load_gltf((dir / "linked_scene" / "s.gltf").string()).triangle_count(), 1u);
}

TEST_F(Hostile, ControlCharactersFromTheFileAreEscaped) {
    // A node name with a newline and an escape sequence made a multi-line,
    // coloured (spoofable) message.
    GltfBuilder b = one_triangle();
    b.doc["nodes"][0]["name"] =
        "evil\nbvhsim: ok\x1b[31m\xc2\x9b"
        "2J";
    b.doc["nodes"][0]["matrix"] = {1, 0, 0, 1, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};  // not affine
    try {
        bvh::scenes::load_gltf(b.write_gltf(dir, "evil.gltf").string());
        ADD_FAILURE() << "accepted";
    } catch (const SceneError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find(R"('evil\nbvhsim: ok\x1b[31m\xc2\x9b2J')"), std::string::npos) << msg;
        for (char c : msg) EXPECT_GE(static_cast<unsigned char>(c), 0x20u) << msg;
    }
    // Warnings name the first skipped primitive's node: escaped too.
    b = one_triangle();
    b.doc["meshes"][0]["primitives"].push_back(GltfBuilder::prim(0, -1, 0));
    b.doc["nodes"][0]["name"] = "line1\rline2";
    std::vector<std::string> warnings;
    bvh::scenes::load_gltf(b.write_gltf(dir, "warn.gltf").string(), &warnings);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find(R"('line1\rline2')"), std::string::npos) << warnings[0];
    // The JSON parser's message quotes the bytes it stopped at.
    write_file(dir / "bytes.gltf", std::string("{\"asset\": \"\x9b\x1b[2J\"}"));
    try {
        bvh::scenes::load_gltf((dir / "bytes.gltf").string());
        ADD_FAILURE() << "accepted";
    } catch (const SceneError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("not valid JSON"), std::string::npos) << msg;
        EXPECT_EQ(msg.find('\x9b'), std::string::npos) << msg;
        for (char c : msg) EXPECT_GE(static_cast<unsigned char>(c), 0x20u) << msg;
    }
    // The version string comes from the file as well.
    b = one_triangle();
    b.doc["asset"]["version"] = "1.0\n\x1b[0m";
    expect_rejected(b.write_gltf(dir, "v.gltf"), {R"(glTF version 1.0\n\x1b[0m is not supported)"});
}

TEST(Printable, EscapesControlsKeepsUtf8) {
    using bvh::scenes::printable;
    EXPECT_EQ(printable("plain text"), "plain text");
    EXPECT_EQ(printable("a\nb\tc\rd"), R"(a\nb\tc\rd)");
    EXPECT_EQ(printable(std::string("\x00\x1b\x7f", 3)), R"(\x00\x1b\x7f)");
    EXPECT_EQ(printable("back\\slash"), R"(back\\slash)");  // the escaping cannot be forged
    EXPECT_EQ(printable("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80"), "caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80");
    EXPECT_EQ(printable("\xc2\x9b"
                        "31m"),
              R"(\xc2\x9b31m)");                              // C1 CSI, UTF-8 encoded
    EXPECT_EQ(printable("\x9b\xff\xc3"), R"(\x9b\xff\xc3)");  // not UTF-8
    EXPECT_EQ(printable("\xc0\xaf"), R"(\xc0\xaf)");          // overlong '/'
    EXPECT_EQ(printable("\xed\xa0\x80"), R"(\xed\xa0\x80)");  // a surrogate
}

// A long text is cut (issue 21 item 16: a 1 MB key, a 100,000-character
// animation name were printed whole), at a character boundary, and says how long it was.
TEST(Printable, ShortensALongText) {
    using bvh::scenes::printable;
    const std::string a(1000000, 'a');
    EXPECT_EQ(printable(a), std::string(bvh::scenes::kPrintableBytes, 'a') + "... (1000000 bytes in all)");
    EXPECT_EQ(printable(std::string(bvh::scenes::kPrintableBytes, 'b')),
              std::string(bvh::scenes::kPrintableBytes, 'b'));
    // Cut first, then escaped: the escapes of the kept part are whole.
    EXPECT_EQ(printable("ab\ncd\x1b", 4), R"(ab\nc... (6 bytes in all))");
    EXPECT_EQ(printable("\n\n\n", 2), R"(\n\n... (3 bytes in all))");
    // A multi-byte character across the cut is left out whole, not split into \xNN.
    EXPECT_EQ(printable("ab\xe2\x82\xac", 3), "ab... (5 bytes in all)");
}

TEST_F(Hostile, ThousandsOfSkippedPrimitivesGiveOneWarningPerKind) {
    // 20,000 point primitives printed 20,000 warning lines.
    GltfBuilder b = one_triangle();
    const int p = b.positions({{0, 0, 0}, {1, 0, 0}});
    json& prims = b.doc["meshes"][0]["primitives"];
    for (int k = 0; k < 5000; ++k) prims.push_back(GltfBuilder::prim(p, -1, 0));
    for (int k = 0; k < 3000; ++k) prims.push_back(GltfBuilder::prim(p, -1, 1));
    for (int k = 0; k < 7; ++k) prims.push_back({{"attributes", json::object()}});
    b.node({{"mesh", 0}, {"name", "second"}});
    b.scene({0, 1});
    std::vector<std::string> warnings;
    const Scene s = bvh::scenes::load_gltf(b.write_glb(dir, "points.glb").string(), &warnings);
    EXPECT_EQ(s.triangle_count(), 2u);
    ASSERT_EQ(warnings.size(), 3u) << ::testing::PrintToString(warnings);
    EXPECT_EQ(warnings[0],
              "10000 primitive(s) of mode POINTS (only triangles are used) skipped (first: node 0 mesh 0 "
              "primitive 1)");
    EXPECT_EQ(warnings[1],
              "6000 primitive(s) of mode LINES (only triangles are used) skipped (first: node 0 mesh 0 "
              "primitive 5001)");
    EXPECT_EQ(warnings[2], "14 primitive(s) with no POSITION attribute skipped (first: node 0 mesh 0 primitive 8001)");
}

TEST_F(Hostile, SceneArgumentThatIsADirectoryOrHasNoExtension) {
    // Both said "unknown scene ... bvh::scenes::builtin_scenes()".
    expect_rejected([&] { return bvh::scenes::load_scene(dir.string()); }, dir.string(), {"is a directory"});
    write_file(dir / "notes", std::string("hello"));
    expect_rejected([&] { return bvh::scenes::load_scene((dir / "notes").string()); }, (dir / "notes").string(),
                    {"not a glTF file"});
    expect_rejected([&] { return bvh::scenes::load_scene((dir / "nothing").string()); }, (dir / "nothing").string(),
                    {"file not found"});
    // The format comes from the content: a GLB without its extension loads.
    const fs::path p = one_triangle().write_glb(dir, "triangle");
    EXPECT_EQ(bvh::scenes::load_scene(p.string()).triangle_count(), 1u);
}

// Inputs that crashed or blew up the loader, replayed under the sanitizers by
// scripts/fuzz.sh; here each must be refused for its own reason. A file added
// to the folder without an expectation here fails the test.
TEST(FuzzRegressions, EachIsRefusedForItsReason) {
    const fs::path folder = BVHSIM_FUZZ_REGRESSIONS_DIR;
    const std::map<std::string, std::string> expected = {
        {"deep_extras_20000.gltf", "nested more than 128 levels"},              // was a stack overflow
        {"zeros_4294967295_vertices.gltf", "expands to 1431655765 triangles"},  // was 16 GB and a timeout
    };
    std::size_t seen = 0;
    for (const auto& entry : fs::directory_iterator(folder)) {
        const std::string name = entry.path().filename().string();
        SCOPED_TRACE(name);
        auto it = expected.find(name);
        ASSERT_NE(it, expected.end()) << "no expectation for " << name;
        expect_rejected(entry.path(), {it->second});
        ++seen;
    }
    EXPECT_EQ(seen, expected.size());
}

}  // namespace
