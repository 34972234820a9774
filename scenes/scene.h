// A triangle scene as the builders see it: positions and triangle indices only.
#pragma once

#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace bvh::scenes {

struct Scene {
    std::string name;                 // file name or built-in name
    std::vector<glm::vec3> vertices;  // world space, finite
    std::vector<uint32_t> indices;    // 3 per triangle, each < vertices.size()
    std::size_t triangle_count() const { return indices.size() / 3; }
};

// Every rejected input throws this; what() names the input and the problem.
class SceneError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace bvh::scenes
