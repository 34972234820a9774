#include "scenes/animation/animated_scene.h"

#include "scenes/animation/animation_clip.h"
#include "scenes/animation/morphing.h"
#include "scenes/animation/node_transforms.h"
#include "scenes/animation/skinning.h"
#include "scenes/gltf_model.h"
#include "scenes/printable_text.h"

#include <cmath>
#include <limits>
#include <map>
#include <sstream>

namespace bvh::scenes {

AnimatedScene::AnimatedScene(Scene rest, std::string animation, double end_seconds, Evaluate evaluate)
    : m_rest(std::move(rest)), m_animation(std::move(animation)), m_end(end_seconds), m_evaluate(std::move(evaluate)) {}

Scene AnimatedScene::at(double t) const {
    Scene s;
    s.name = m_rest.name;
    s.indices = m_rest.indices;
    s.vertices.resize(m_rest.vertices.size());
    m_evaluate(t, s.vertices);
    for (std::size_t i = 0; i < s.vertices.size(); ++i) {
        const glm::vec3& v = s.vertices[i];
        if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) {
            std::ostringstream m;
            m << m_rest.name << ": animation '" << printable(m_animation) << "' at t = " << t << " s: vertex " << i
              << " is not finite (" << v.x << ", " << v.y << ", " << v.z << ")";
            throw SceneError(m.str());
        }
    }
    return s;
}

std::size_t AnimatedScene::frames_to_end(double fps) const {
    // 1e-9: a clip of exactly k frames (end * fps = k - 1 up to rounding) keeps its last one.
    const double n = std::floor(std::max(m_end, 0.0) * fps + 1e-9) + 1.0;
    // More than a size_t holds (--fps 1e30): saturated, not wrapped to a small
    // count, so the caller's bound refuses it. NaN saturates too.
    constexpr auto most = std::numeric_limits<std::size_t>::max();
    return n < double(most) ? std::size_t(n) : most;
}

namespace {

using anim::NodePose;

// Everything one (node, mesh primitive) pair needs to move its vertices.
struct Group {
    int node = -1, skin = -1;
    std::vector<glm::dvec3> base;  // POSITION, per accessor element
    anim::MorphTargets targets;
    anim::SkinWeights weights;
};

struct Evaluator {
    std::shared_ptr<tinygltf::Model> model;
    std::shared_ptr<anim::AnimationClip> clip;
    std::vector<Group> groups;
    struct Vertex {
        uint32_t group, element;
    };
    std::vector<Vertex> vertices;
    std::map<int, std::vector<glm::dmat4>> inverse_bind;  // per skin used
    std::size_t renormalised = 0;                         // vertices whose skin weights were renormalised
    std::string first_renormalised;

    void operator()(double t, std::vector<glm::vec3>& out) const {
        const tinygltf::Model& m = *model;
        std::vector<NodePose> poses = anim::rest_poses(m);
        clip->apply(t, poses);
        const std::vector<glm::dmat4> world = anim::world_matrices(m, poses);
        std::map<int, std::vector<glm::dmat4>> joints;
        for (const auto& [skin, ibm] : inverse_bind) joints[skin] = anim::joint_matrices(m, skin, ibm, world);
        for (std::size_t i = 0; i < vertices.size(); ++i) {
            const Group& g = groups[vertices[i].group];
            const uint32_t e = vertices[i].element;
            const glm::dvec3 local = anim::morph(g.targets, poses[std::size_t(g.node)].weights, e, g.base[e]);
            glm::dvec4 p(0.0);
            if (g.skin >= 0) {
                // glTF: a skinned mesh's own node transform is ignored; the joints place it.
                const std::vector<glm::dmat4>& jm = joints.at(g.skin);
                for (uint32_t k = g.weights.first[e]; k < g.weights.first[e + 1]; ++k)
                    p += g.weights.influences[k].weight * (jm[g.weights.influences[k].joint] * glm::dvec4(local, 1.0));
            } else {
                p = world[std::size_t(g.node)] * glm::dvec4(local, 1.0);
            }
            out[i] = glm::vec3(float(p.x), float(p.y), float(p.z));
        }
    }
};

int pick_animation(const tinygltf::Model& m, const std::string& wanted) {
    if (m.animations.empty()) throw gltf::Problem{"has no animations (--animation needs an animated glTF scene)"};
    for (std::size_t i = 0; i < m.animations.size(); ++i)
        if (m.animations[i].name == wanted) return int(i);
    const bool digits =
        !wanted.empty() && wanted.size() < 10 && wanted.find_first_not_of("0123456789") == std::string::npos;
    if (digits && std::stoul(wanted) < m.animations.size()) return int(std::stoul(wanted));
    std::string names;
    for (std::size_t i = 0; i < m.animations.size(); ++i)
        names += (i ? ", " : "") + std::to_string(i) + " '" + printable(m.animations[i].name) + "'";
    throw gltf::Problem{"no animation '" + printable(wanted) + "' (the file has " +
                        std::to_string(m.animations.size()) + ": " + names + ")"};
}

AnimatedScene make(gltf::LoadedModel loaded, const std::string& wanted, std::vector<std::string>* warnings) {
    const tinygltf::Model& m = *loaded.model;
    auto ev = std::make_shared<Evaluator>();
    ev->model = loaded.model;
    const int index = pick_animation(m, wanted);
    ev->clip = std::make_shared<anim::AnimationClip>(m, index);
    std::map<std::pair<int, uint32_t>, uint32_t> group_of;
    ev->vertices.reserve(loaded.origins.size());
    for (const gltf::VertexOrigin& o : loaded.origins) {
        auto [it, fresh] = group_of.try_emplace({o.node, o.primitive}, uint32_t(ev->groups.size()));
        if (fresh) {
            const tinygltf::Node& node = m.nodes[std::size_t(o.node)];
            const tinygltf::Primitive& p = m.meshes[std::size_t(node.mesh)].primitives[o.primitive];
            const std::string where = gltf::node_name(m, o.node) + " mesh " + std::to_string(node.mesh) +
                                      " primitive " + std::to_string(o.primitive);
            Group g;
            g.node = o.node;
            const int pos = p.attributes.at("POSITION");
            const std::vector<double> v = gltf::read_accessor(m, pos, 3, where + ": POSITION", true);
            const std::size_t count = v.size() / 3;
            g.base.resize(count);
            for (std::size_t i = 0; i < count; ++i) g.base[i] = {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
            g.targets = anim::read_morph_targets(m, p, count, where);
            const std::size_t mesh_targets = m.meshes[std::size_t(node.mesh)].primitives.front().targets.size();
            if (p.targets.size() != mesh_targets)
                throw gltf::Problem{where + " has " + std::to_string(p.targets.size()) +
                                    " morph targets, the mesh's first primitive " + std::to_string(mesh_targets) +
                                    " (glTF: all primitives have the same number)"};
            if (node.skin >= 0) {
                g.skin = node.skin;
                if (!ev->inverse_bind.count(node.skin))
                    ev->inverse_bind[node.skin] = anim::inverse_bind_matrices(m, node.skin);
                g.weights = anim::read_skin_weights(m, p, count, ev->inverse_bind[node.skin].size(), where);
                if (g.weights.renormalised && ev->renormalised == 0) {
                    std::ostringstream s;
                    s << where << " vertex " << g.weights.first_renormalised << ", sum " << g.weights.first_sum;
                    ev->first_renormalised = s.str();
                }
                ev->renormalised += g.weights.renormalised;
            }
            ev->groups.push_back(std::move(g));
        }
        ev->vertices.push_back({it->second, o.vertex});
    }
    if (ev->renormalised && warnings)
        warnings->push_back(std::to_string(ev->renormalised) +
                            " skinned vertices with weights not summing to 1 within " +
                            std::to_string(anim::kWeightSumTolerance).substr(0, 4) +
                            " (first: " + ev->first_renormalised + "): renormalised");
    const double end = ev->clip->end();
    const std::string name = ev->clip->name();
    return AnimatedScene(std::move(loaded.scene), name, end,
                         [ev](double t, std::vector<glm::vec3>& out) { (*ev)(t, out); });
}

// The loaded model's animation, its errors named after `source` (a path or a
// name). The static loader's "skinning ignored" and "targets ignored" warnings
// do not apply here: this loader animates them.
AnimatedScene animate(gltf::LoadedModel loaded, const std::vector<std::string>& load_warnings,
                      const std::string& source, const std::string& animation, std::vector<std::string>* warnings) {
    if (warnings)
        for (const auto& w : load_warnings)
            if (w.find("skinning ignored") == std::string::npos && w.find("targets ignored") == std::string::npos)
                warnings->push_back(w);
    try {
        return make(std::move(loaded), animation, warnings);
    } catch (const gltf::Problem& p) {
        throw SceneError(source + ": " + p.what);
    } catch (const std::bad_alloc&) {
        throw SceneError(source + ": out of memory while reading the animation");
    }
}

}  // namespace

AnimatedScene load_animated_gltf(const std::string& path, const std::string& animation,
                                 std::vector<std::string>* warnings, const LoadOptions& options) {
    std::vector<std::string> load_warnings;
    gltf::LoadedModel loaded = gltf::load_model(path, &load_warnings, options);
    return animate(std::move(loaded), load_warnings, path, animation, warnings);
}

AnimatedScene load_animated_gltf_from_memory(const void* data, std::size_t size, const std::string& name,
                                             const std::string& animation, std::vector<std::string>* warnings,
                                             const LoadOptions& options) {
    std::vector<std::string> load_warnings;
    gltf::LoadedModel loaded = gltf::load_model_from_memory(data, size, name, &load_warnings, options);
    return animate(std::move(loaded), load_warnings, name, animation, warnings);
}

}  // namespace bvh::scenes
