#include "scenes/animation/animated_builtins.h"

#include "scenes/builtin_scenes.h"
#include "scenes/generators.h"
#include "scenes/printable_text.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

namespace bvh::scenes {

AnimatedScene animated_cloth(uint64_t seed, std::size_t target_triangles) {
    Scene rest = make_cloth(seed, target_triangles);
    rest.name = "cloth";
    float top = -std::numeric_limits<float>::infinity();
    for (const auto& v : rest.vertices) top = std::max(top, v.y);
    const std::vector<glm::vec3> draped = rest.vertices;
    const float start = top + float(kClothDropHeight);
    auto evaluate = [draped, start](double t, std::vector<glm::vec3>& out) {
        const double u = std::clamp(t / 1.5, 0.0, 1.0), s = u * u * (3 - 2 * u);  // smoothstep
        // A ripple across x, 0.08 high at the start, gone when the cloth has settled.
        const double ripple = 0.08 * (1 - s);
        for (std::size_t i = 0; i < draped.size(); ++i) {
            const glm::vec3& d = draped[i];
            const double y = (1 - s) * start + s * d.y + ripple * std::sin(3.0 * d.x - 8.0 * t);
            out[i] = glm::vec3(d.x, float(y), d.z);
        }
    };
    return AnimatedScene(std::move(rest), "drape", 2.0, evaluate);
}

AnimatedScene load_animated_scene(const std::string& name_or_path, const std::string& animation,
                                  std::vector<std::string>* warnings, const LoadOptions& options) {
    for (const auto& b : builtin_scenes()) {
        if (b.name != name_or_path) continue;
        if (b.name != "cloth")
            throw SceneError("built-in scene '" + b.name + "' has no animations (the animated built-in scene: cloth)");
        if (animation != "drape" && animation != "0")
            throw SceneError("cloth: no animation '" + printable(animation) + "' (it has 1: 0 'drape')");
        return animated_cloth();
    }
    std::error_code ec;
    if (!std::filesystem::exists(std::filesystem::symlink_status(name_or_path, ec)) &&
        name_or_path.find('/') == std::string::npos && name_or_path.find(".gl") == std::string::npos)
        load_scene(name_or_path, warnings, options);  // throws its "unknown scene" message
    return load_animated_gltf(name_or_path, animation, warnings, options);
}

}  // namespace bvh::scenes
