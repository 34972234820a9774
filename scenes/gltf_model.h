// The loader's parsed glTF model kept for animation (scenes/animation/): the
// static scene as load_gltf() builds it, the tinygltf model it came from, and
// where each of the scene's vertices comes from, so that an animation can
// re-evaluate exactly those vertices and keep the triangle numbering.
// Internal to bvh_scenes (it exposes tinygltf's types).
#pragma once

#include "scenes/gltf_loader.h"
#include "scenes/scene.h"

#include <tiny_gltf.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace bvh::scenes::gltf {

// Thrown inside the loader and the animation code; the entry points prefix
// the input's name and throw SceneError.
struct Problem {
    std::string what;
};

// Scene vertex i comes from element `vertex` of the POSITION accessor of
// primitive `primitive` of node `node`'s mesh.
struct VertexOrigin {
    int node;
    uint32_t primitive;
    uint32_t vertex;
};

struct LoadedModel {
    Scene scene;                             // as load_gltf() returns it
    std::shared_ptr<tinygltf::Model> model;  // the parsed file
    std::vector<VertexOrigin> origins;       // one per scene vertex
};

// As load_gltf() / load_gltf_from_memory(), keeping the model.
LoadedModel load_model(const std::string& path, std::vector<std::string>* warnings, const LoadOptions& options);
LoadedModel load_model_from_memory(const void* data, std::size_t size, const std::string& name,
                                   std::vector<std::string>* warnings, const LoadOptions& options);

// Accessor `index` as `components` doubles per element, with the loader's
// bounds checks (buffer view, buffer, sparse); throws Problem naming `what`.
// The caller checks the accessor's type and component type first.
std::vector<double> read_accessor(const tinygltf::Model& m, int index, int components, const std::string& what,
                                  bool normalized);

const char* component_type_name(int type);
std::string node_name(const tinygltf::Model& m, int node);  // "node 3 'Arm'"

}  // namespace bvh::scenes::gltf
