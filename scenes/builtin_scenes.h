// Built-in scenes by name, and the one entry point that takes either a name
// or a .gltf/.glb path.
#pragma once

#include "scenes/gltf_loader.h"
#include "scenes/scene.h"

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace bvh::scenes {

struct BuiltinScene {
    std::string name;
    std::string description;
    std::function<Scene()> make;  // deterministic: same Scene on every call
};

// Every built-in scene, in a fixed order (the order of `--list`-style output).
// Generated scenes use seed 1.
const std::vector<BuiltinScene>& builtin_scenes();

// Built-in scenes with a size in the name, as (form, description): "scan:N"
// is make_scan of about N triangles (N a whole number, or with a k or M
// suffix: scan:10M). Listed by `bvhsim --list-scenes` after the fixed ones.
const std::vector<std::pair<std::string, std::string>>& sized_scene_forms();

// The small scene compiled into the library (scenes/data/default.glb, written
// by scripts/make_default_scene.py): 5020 triangles over 8 nodes, 4 meshes,
// 5 primitives, with TRS and matrix transforms.
Scene default_scene();

// A path whose name ends in .gltf or .glb (any letter case) is loaded from the
// file; then a built-in name; then anything that exists on disk or contains a
// '/' is loaded as a file, whatever its name (so a directory is "is a
// directory", a text file "not a glTF file"). Anything else -> SceneError that
// lists the built-in names. Warnings and options as for load_gltf() (the
// fixed built-in scenes are small and not limited; a sized one, "scan:N", is
// held to options.max_triangles like a file, and a malformed or out-of-range
// N is a SceneError naming it).
Scene load_scene(const std::string& name_or_path, std::vector<std::string>* warnings = nullptr,
                 const LoadOptions& options = {});

}  // namespace bvh::scenes
