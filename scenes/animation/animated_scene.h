// A scene whose vertex positions change with time: a glTF file's animation
// (node TRS, skins, morph targets; positions only) or a built-in animated
// scene. The triangles (indices) stay those of the static scene; only the
// vertices move, so every frame numbers its triangles the same way.
#pragma once

#include "scenes/gltf_loader.h"
#include "scenes/scene.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace bvh::scenes {

class AnimatedScene {
public:
    // Writes the vertices at time t (seconds) into `vertices` (sized as the rest scene's).
    using Evaluate = std::function<void(double t, std::vector<glm::vec3>& vertices)>;

    AnimatedScene(Scene rest, std::string animation, double end_seconds, Evaluate evaluate);

    const std::string& name() const { return m_rest.name; }
    const std::string& animation() const { return m_animation; }
    double end_seconds() const { return m_end; }  // the last keyframe; times run from 0
    std::size_t triangle_count() const { return m_rest.triangle_count(); }

    // The scene at time t. Past the last keyframe the animation holds its last
    // pose (glTF leaves it open; viewers that do not loop hold it); before 0
    // its first. Throws SceneError naming the scene and t when a position is
    // not finite (a degenerate joint matrix, huge morph weights).
    Scene at(double t) const;

    // Frames at 1/fps apart that cover [0, end_seconds]: floor(end * fps) + 1,
    // or SIZE_MAX when that is more than a size_t holds (a huge fps).
    std::size_t frames_to_end(double fps) const;

private:
    Scene m_rest;
    std::string m_animation;
    double m_end;
    Evaluate m_evaluate;
};

// `animation`: a name, or an index when it is all digits and no animation has
// that name. Refused with SceneError: a file without animations, an unknown
// name or index (the message lists the names), malformed animation data
// (animation_clip.h, skinning.h, morphing.h say what is checked).
AnimatedScene load_animated_gltf(const std::string& path, const std::string& animation,
                                 std::vector<std::string>* warnings = nullptr, const LoadOptions& options = {});
AnimatedScene load_animated_gltf_from_memory(const void* data, std::size_t size, const std::string& name,
                                             const std::string& animation, std::vector<std::string>* warnings = nullptr,
                                             const LoadOptions& options = {});

}  // namespace bvh::scenes
