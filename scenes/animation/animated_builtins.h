// Animated scenes by name or path: a glTF file's animation, or a built-in
// animated scene (the procedural cloth, standing in for the paper's Cloth of
// §4.6.1, of which the paper simulated only the middle keyframe).
#pragma once

#include "scenes/animation/animated_scene.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace bvh::scenes {

// The built-in cloth (make_cloth's ~92k-triangle drape over a unit sphere)
// falling onto the sphere: animation "drape" (index 0), 2 s. At t = 0 the
// cloth is flat at its rest pose's highest point plus kDropHeight; it eases
// (smoothstep) into the draped pose by 1.5 s while a ripple of decaying
// amplitude runs across it, then holds. Assumption: the paper's Cloth is a
// cloth animation of about 92k triangles whose motion it does not describe;
// any smooth large deformation exercises rebuild against refit.
constexpr double kClothDropHeight = 0.6;
AnimatedScene animated_cloth(uint64_t seed = 1, std::size_t target_triangles = 92000);

// A .gltf/.glb path (or anything load_scene() would read as a file) with its
// animation `animation` (a name or index), or the built-in "cloth" with
// "drape" / "0". Any other built-in: SceneError "has no animations".
AnimatedScene load_animated_scene(const std::string& name_or_path, const std::string& animation,
                                  std::vector<std::string>* warnings = nullptr, const LoadOptions& options = {});

}  // namespace bvh::scenes
