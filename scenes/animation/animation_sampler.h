// One glTF animation sampler evaluated at a time t (glTF 2.0 §3.11 "Animations"):
// keyframe times and values, STEP, LINEAR (slerp for rotations) and
// CUBICSPLINE interpolation. Plain numbers, no tinygltf: the hand-computed
// tests drive it directly.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace bvh::scenes::anim {

enum class Interpolation { step, linear, cubic_spline };

struct Sampler {
    std::vector<double> times;  // strictly increasing, at least one
    // `width` numbers per keyframe; CUBICSPLINE: 3 * width per keyframe
    // (in-tangent, value, out-tangent), as glTF stores them.
    std::vector<double> values;
    std::size_t width = 0;
    Interpolation interpolation = Interpolation::linear;
    bool rotation = false;  // unit quaternions (x, y, z, w): LINEAR slerps, the others renormalise
};

// Before the first keyframe the first value, after the last the last one
// (glTF leaves it to the implementation; holding the end pose is what
// viewers do). Returns `width` numbers.
std::vector<double> sample(const Sampler& s, double t);

// The sampler's problems ("input times not strictly increasing at keyframe 3", ...);
// empty when it can be sampled.
std::string sampler_problem(const Sampler& s);

Interpolation parse_interpolation(const std::string& glTF_name, bool* known);

}  // namespace bvh::scenes::anim
