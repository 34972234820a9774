// libFuzzer target: any bytes, as a .gltf or .glb in memory, through the
// loader, then through the animated loader (its first animation, posed at the
// clip's start, middle and end). Either may refuse them (SceneError) or return
// a scene; anything else (a crash, a sanitizer report, another exception, a
// scene that breaks Scene's invariants, an allocation over libFuzzer's
// -malloc_limit_mb) is a finding. Run by scripts/fuzz.sh.
#include "scenes/animation/animated_scene.h"
#include "scenes/gltf_loader.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

// Smaller than the default limit (7 M) so that an input of zeros at the limit
// costs milliseconds, not a second: the fuzzer's speed is its reach. The
// limit itself is tested exactly in tests/scenes.
constexpr uint64_t kFuzzMaxTriangles = 1u << 17;

[[noreturn]] void broken(const char* what) {
    std::fprintf(stderr, "fuzz_gltf_loader: loaded scene breaks an invariant: %s\n", what);
    std::abort();
}

// What the builders rely on (scenes/scene.h), and messages that print.
void check_scene(const bvh::scenes::Scene& scene) {
    if (scene.indices.empty() || scene.indices.size() % 3 != 0) broken("indices not a positive multiple of 3");
    if (scene.triangle_count() > kFuzzMaxTriangles) broken("more triangles than the limit");
    for (uint32_t i : scene.indices)
        if (i >= scene.vertices.size()) broken("an index out of range");
    for (const auto& v : scene.vertices)
        if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) broken("a vertex that is not finite");
}
void check_text(const std::string& text, const char* what) {
    for (char c : text)
        if (static_cast<unsigned char>(c) < 0x20) broken(what);
}
void check_refusal(const bvh::scenes::SceneError& e) {
    const std::string msg = e.what();
    if (msg.rfind("fuzz-input", 0) != 0) broken("an error that does not name the input");
    check_text(msg, "a control character in an error message");
}

// The first animation, if the input has one: a refusal is fine, a pose must
// keep the rest scene's triangles.
void fuzz_animation(const uint8_t* data, size_t size, const bvh::scenes::LoadOptions& options) {
    std::vector<std::string> warnings;
    try {
        const bvh::scenes::AnimatedScene a =
            bvh::scenes::load_animated_gltf_from_memory(data, size, "fuzz-input", "0", &warnings, options);
        if (!(a.end_seconds() >= 0.0) || !std::isfinite(a.end_seconds())) broken("a clip end that is not finite");
        for (double t : {0.0, a.end_seconds() / 2, a.end_seconds()}) {
            try {
                const bvh::scenes::Scene s = a.at(t);
                check_scene(s);
                if (s.triangle_count() != a.triangle_count()) broken("a pose with other triangles than the rest scene");
            } catch (const bvh::scenes::SceneError& e) {
                check_refusal(e);  // a pose that is not finite
            }
        }
    } catch (const bvh::scenes::SceneError& e) {
        check_refusal(e);
    }
    for (const auto& w : warnings) check_text(w, "a control character in a warning");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::vector<std::string> warnings;
    bvh::scenes::LoadOptions options;
    options.max_triangles = kFuzzMaxTriangles;
    try {
        check_scene(bvh::scenes::load_gltf_from_memory(data, size, "fuzz-input", &warnings, options));
    } catch (const bvh::scenes::SceneError& e) {
        check_refusal(e);
        return 0;  // what the static loader refuses the animated one refuses too
    }
    for (const auto& w : warnings) check_text(w, "a control character in a warning");
    fuzz_animation(data, size, options);
    return 0;
}
