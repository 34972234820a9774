#include "scenes/animation/animation_clip.h"

#include "scenes/gltf_model.h"
#include "scenes/printable_text.h"

#include <algorithm>

namespace bvh::scenes::anim {
namespace {

[[noreturn]] void fail(const std::string& what) { throw gltf::Problem{what}; }

// Sampler outputs: float, or the normalized integer types glTF allows for
// rotations and weights (KHR_animation's quantized outputs).
bool output_type_ok(int type, Path path) {
    if (type == TINYGLTF_COMPONENT_TYPE_FLOAT) return true;
    if (path == Path::translation || path == Path::scale) return false;
    return type == TINYGLTF_COMPONENT_TYPE_BYTE || type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
           type == TINYGLTF_COMPONENT_TYPE_SHORT || type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
}

const tinygltf::Accessor& accessor(const tinygltf::Model& m, int index, const std::string& what) {
    if (index < 0 || std::size_t(index) >= m.accessors.size())
        fail(what + " accessor " + std::to_string(index) + " does not exist");
    return m.accessors[std::size_t(index)];
}

}  // namespace

AnimationClip::AnimationClip(const tinygltf::Model& m, int index) {
    const tinygltf::Animation& a = m.animations.at(std::size_t(index));
    m_name = a.name.empty() ? std::to_string(index) : a.name;
    const std::string where =
        "animation " + std::to_string(index) + (a.name.empty() ? "" : " '" + printable(a.name) + "'");
    if (a.channels.empty()) fail(where + " has no channels");
    bool first = true;
    for (std::size_t c = 0; c < a.channels.size(); ++c) {
        const tinygltf::AnimationChannel& ch = a.channels[c];
        const std::string cw = where + " channel " + std::to_string(c);
        if (ch.target_node < 0) continue;  // glTF: no node, the channel is ignored (an extension may target it)
        if (std::size_t(ch.target_node) >= m.nodes.size())
            fail(cw + " targets node " + std::to_string(ch.target_node) + ", which does not exist");
        Channel out;
        out.node = ch.target_node;
        const tinygltf::Node& node = m.nodes[std::size_t(out.node)];
        if (ch.target_path == "translation")
            out.path = Path::translation;
        else if (ch.target_path == "rotation")
            out.path = Path::rotation;
        else if (ch.target_path == "scale")
            out.path = Path::scale;
        else if (ch.target_path == "weights")
            out.path = Path::weights;
        else
            fail(cw + ": unknown target path '" + printable(ch.target_path) + "'");
        if (node.matrix.size() == 16 && out.path != Path::weights)
            fail(cw + " animates " + gltf::node_name(m, out.node) +
                 ", which has a matrix (glTF: animated nodes use TRS)");
        std::size_t width = out.path == Path::rotation ? 4 : 3;
        if (out.path == Path::weights) {
            width = node.mesh >= 0 && std::size_t(node.mesh) < m.meshes.size() &&
                            !m.meshes[std::size_t(node.mesh)].primitives.empty()
                        ? m.meshes[std::size_t(node.mesh)].primitives.front().targets.size()
                        : 0;
            if (width == 0)
                fail(cw + " animates the morph weights of " + gltf::node_name(m, out.node) +
                     ", which has no morph targets");
        }
        if (ch.sampler < 0 || std::size_t(ch.sampler) >= a.samplers.size())
            fail(cw + " refers to sampler " + std::to_string(ch.sampler) + ", which does not exist");
        const tinygltf::AnimationSampler& s = a.samplers[std::size_t(ch.sampler)];
        const std::string sw = where + " sampler " + std::to_string(ch.sampler);
        bool known = false;
        out.sampler.interpolation = parse_interpolation(s.interpolation, &known);
        if (!known) fail(sw + ": unknown interpolation '" + printable(s.interpolation) + "'");
        out.sampler.width = width;
        out.sampler.rotation = out.path == Path::rotation;
        const tinygltf::Accessor& in = accessor(m, s.input, sw + " input");
        if (in.type != TINYGLTF_TYPE_SCALAR || in.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
            fail(sw + " input accessor " + std::to_string(s.input) + " is not a float SCALAR");
        out.sampler.times =
            gltf::read_accessor(m, s.input, 1, sw + " input accessor " + std::to_string(s.input), false);
        const tinygltf::Accessor& o = accessor(m, s.output, sw + " output");
        const int want = out.path == Path::weights ? TINYGLTF_TYPE_SCALAR
                                                   : int(width == 4 ? TINYGLTF_TYPE_VEC4 : TINYGLTF_TYPE_VEC3);
        if (o.type != want || !output_type_ok(o.componentType, out.path))
            fail(sw + " output accessor " + std::to_string(s.output) + " has the wrong type for " + ch.target_path +
                 " (" + gltf::component_type_name(o.componentType) + ")");
        const int comps = out.path == Path::weights ? 1 : int(width);
        out.sampler.values =
            gltf::read_accessor(m, s.output, comps, sw + " output accessor " + std::to_string(s.output), true);
        if (const std::string p = sampler_problem(out.sampler); !p.empty()) fail(sw + ": " + p);
        m_start = first ? out.sampler.times.front() : std::min(m_start, out.sampler.times.front());
        m_end = first ? out.sampler.times.back() : std::max(m_end, out.sampler.times.back());
        first = false;
        m_channels.push_back(std::move(out));
    }
    if (m_channels.empty()) fail(where + " has no channel that targets a node");
}

void AnimationClip::apply(double t, std::vector<NodePose>& poses) const {
    for (const Channel& c : m_channels) {
        const std::vector<double> v = sample(c.sampler, t);
        NodePose& p = poses[std::size_t(c.node)];
        switch (c.path) {
            case Path::translation: p.translation = {v[0], v[1], v[2]}; break;
            case Path::rotation: p.rotation = glm::dquat(v[3], v[0], v[1], v[2]); break;  // glTF (x,y,z,w)
            case Path::scale: p.scale = {v[0], v[1], v[2]}; break;
            case Path::weights: p.weights = v; break;
        }
    }
}

}  // namespace bvh::scenes::anim
