#include "scenes/builtin_scenes.h"

#include "scenes/generators.h"
#include "scenes/gltf_loader.h"
#include "scenes/printable_text.h"

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <filesystem>

namespace bvh::scenes {

namespace detail {
// Generated at build time from scenes/data/default.glb (scenes/CMakeLists.txt).
extern const unsigned char default_scene_glb[];
extern const std::size_t default_scene_glb_size;
}  // namespace detail

Scene default_scene() {
    Scene s = load_gltf_from_memory(detail::default_scene_glb, detail::default_scene_glb_size, "default");
    return s;
}

namespace {

constexpr uint64_t kSeed = 1;  // seed of every generated built-in scene

Scene named(Scene s, const char* name) {
    s.name = name;
    return s;
}

std::vector<BuiltinScene> make_registry() {
    using K = DegenerateKind;
    auto degenerate = [](K kind, std::size_t count, const char* name) {
        return [=] { return named(make_degenerate(kind, kSeed, count), name); };
    };
    return {
        {"default", "compiled-in small scene (5,020 triangles, node hierarchy with transforms)",
         [] { return default_scene(); }},
        {"cloth", "procedural cloth draped over a sphere (~92k triangles, like the paper's Cloth)",
         [] { return named(make_cloth(kSeed, 92000), "cloth"); }},
        {"room", "procedural room interior with furniture and many small objects (280k triangles, Conference-like)",
         [] { return named(make_room(kSeed, 280000), "room"); }},
        {"scan-100k", "procedural closed scan-like surface (~100k triangles)",
         [] { return named(make_scan(kSeed, 100000), "scan-100k"); }},
        {"scan-1m", "procedural closed scan-like surface (~1M triangles)",
         [] { return named(make_scan(kSeed, 1000000), "scan-1m"); }},
        {"teapot-stadium", "dense object of radius 1 inside a stadium of radius 1e5 made of 80 large triangles",
         [] { return named(make_teapot_in_stadium(kSeed, 20000, 1e5), "teapot-stadium"); }},
        {"single", "exactly one triangle", degenerate(K::Single, 1, "single")},
        {"degenerate-identical", "4096 identical triangles (all centroids identical)",
         degenerate(K::Identical, 4096, "degenerate-identical")},
        {"degenerate-plane", "10k triangles in the plane z = 1.5 (zero extent on z)",
         degenerate(K::Plane, 10000, "degenerate-plane")},
        {"degenerate-line", "10k triangles on the line y = -2, z = 3 (zero extent on y and z)",
         degenerate(K::Line, 10000, "degenerate-line")},
        {"huge-coords", "10k triangles with coordinates up to +-1e30", degenerate(K::HugeCoords, 10000, "huge-coords")},
        {"tiny-coords", "10k triangles with coordinates up to +-1e-30",
         degenerate(K::TinyCoords, 10000, "tiny-coords")},
        {"area-overflow", "10k triangles spread over +-1e20..1e37: most box surface areas overflow float",
         degenerate(K::AreaOverflow, 10000, "area-overflow")},
        {"few-prims", "5 triangles (fewer primitives than bins)", degenerate(K::FewPrims, 5, "few-prims")},
        {"random-soup", "10k random triangles in [-1, 1]^3", degenerate(K::RandomSoup, 10000, "random-soup")},
    };
}

bool ends_with_ci(const std::string& s, const std::string& suffix) {
    if (s.size() < suffix.size()) return false;
    return std::equal(suffix.rbegin(), suffix.rend(), s.rbegin(), [](char a, char b) {
        return std::tolower(static_cast<unsigned char>(a)) == std::tolower(static_cast<unsigned char>(b));
    });
}

constexpr const char* kSizedScan = "scan:";

// "scan:N": N as digits with an optional k (x 1000) or M (x 1e6); the scene's
// exact count (12 n^2 near N) is held to the triangle limit before anything is made.
Scene sized_scan(const std::string& name, const LoadOptions& options) {
    const std::string size = name.substr(std::string(kSizedScan).size());
    std::size_t digits = 0;
    while (digits < size.size() && std::isdigit(static_cast<unsigned char>(size[digits]))) ++digits;
    const std::string suffix = size.substr(digits);
    const uint64_t unit = suffix.empty() ? 1 : suffix == "k" ? 1000 : suffix == "M" ? 1000000 : 0;
    // 10 digits hold any count up to the limit's range (2^31 - 1) without overflow below.
    if (digits == 0 || digits > 10 || unit == 0)
        throw SceneError("scene '" + printable(name) +
                         "': N of scan:N must be a whole number of triangles, "
                         "optionally with k or M (scan:100000, scan:100k, scan:10M)");
    const uint64_t target = std::stoull(size.substr(0, digits)) * unit;
    if (target < 12 || target > options.max_triangles)
        throw SceneError("scene '" + printable(name) + "': " + std::to_string(target) + " triangles, must be in [12, " +
                         std::to_string(options.max_triangles) + "] (the limit is " + options.max_triangles_name + ")");
    const uint64_t count = scan_triangles(std::size_t(target));
    if (count > options.max_triangles)
        throw SceneError("scene '" + printable(name) + "': makes " + std::to_string(count) +
                         " triangles (12 n^2 nearest " + std::to_string(target) + "), above the limit of " +
                         std::to_string(options.max_triangles) + " (" + options.max_triangles_name + ")");
    return named(make_scan(kSeed, std::size_t(target)), name.c_str());
}

}  // namespace

const std::vector<std::pair<std::string, std::string>>& sized_scene_forms() {
    static const std::vector<std::pair<std::string, std::string>> forms = {
        {"scan:N",
         "procedural closed scan-like surface of about N triangles (12 n^2 nearest N; scan:10M; "
         "held to --max-triangles)"}};
    return forms;
}

const std::vector<BuiltinScene>& builtin_scenes() {
    static const std::vector<BuiltinScene> registry = make_registry();
    return registry;
}

Scene load_scene(const std::string& name_or_path, std::vector<std::string>* warnings, const LoadOptions& options) {
    if (ends_with_ci(name_or_path, ".gltf") || ends_with_ci(name_or_path, ".glb")) {
        return load_gltf(name_or_path, warnings, options);
    }
    for (const auto& b : builtin_scenes()) {
        if (b.name == name_or_path) return b.make();
    }
    if (name_or_path.rfind(kSizedScan, 0) == 0) return sized_scan(name_or_path, options);
    // Not a built-in name: a path that exists, or looks like one, goes to the
    // loader, which names what it is ("is a directory", "not a glTF file",
    // "file not found"); the format is detected from the content.
    std::error_code ec;
    if (std::filesystem::exists(std::filesystem::symlink_status(name_or_path, ec)) ||
        name_or_path.find('/') != std::string::npos) {
        return load_gltf(name_or_path, warnings, options);
    }
    std::string names;
    for (const auto& b : builtin_scenes()) names += (names.empty() ? "" : ", ") + b.name;
    for (const auto& form : sized_scene_forms()) names += ", " + form.first;
    throw SceneError("unknown scene '" + printable(name_or_path) +
                     "': no such file, and not a built-in scene (`bvhsim --list-scenes`): " + names);
}

}  // namespace bvh::scenes
