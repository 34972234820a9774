// A glTF animation: its channels (a node's translation, rotation, scale or
// morph weights, each driven by a sampler), read and checked from the parsed
// model, and applied to the nodes' poses at a time t.
#pragma once

#include "scenes/animation/animation_sampler.h"
#include "scenes/animation/node_transforms.h"

#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace bvh::scenes::anim {

enum class Path { translation, rotation, scale, weights };

struct Channel {
    int node = -1;
    Path path = Path::translation;
    Sampler sampler;
};

class AnimationClip {
public:
    // Reads and checks animation `index`; throws gltf::Problem naming the
    // animation, channel or sampler and what is wrong: a missing or
    // ill-typed accessor, input times not increasing, an input/output count
    // mismatch, a target node that does not exist or has a matrix, weights for
    // a node without morph targets.
    AnimationClip(const tinygltf::Model& m, int index);

    const std::string& name() const { return m_name; }
    double start() const { return m_start; }  // the earliest keyframe
    double end() const { return m_end; }      // the latest keyframe
    const std::vector<Channel>& channels() const { return m_channels; }

    // Overrides the animated properties of `poses` (one per node) at time t.
    void apply(double t, std::vector<NodePose>& poses) const;

private:
    std::string m_name;
    double m_start = 0, m_end = 0;
    std::vector<Channel> m_channels;
};

}  // namespace bvh::scenes::anim
