#include "report/tree_json.h"

#include <nlohmann/json.hpp>

#include <charconv>
#include <ostream>
#include <stdexcept>

namespace bvh::report {

namespace {

void put_float(std::ostream& out, float v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    out.write(buf, r.ptr - buf);
}

void put_vec(std::ostream& out, const glm::vec3& v) {
    out << '[';
    put_float(out, v.x);
    out << ',';
    put_float(out, v.y);
    out << ',';
    put_float(out, v.z);
    out << ']';
}

glm::vec3 get_vec(const nlohmann::json& j) {
    if (!j.is_array() || j.size() != 3) throw std::runtime_error("tree JSON: a box corner is not [x,y,z]");
    return {j[0].get<float>(), j[1].get<float>(), j[2].get<float>()};
}

}  // namespace

void write_tree_json(std::ostream& out, const core::Bvh& bvh, std::size_t triangles) {
    out << "{\"format\": \"" << kTreeFormat << "\", \"triangles\": " << triangles << ", \"root\": " << bvh.root
        << ", \"nodes\": [\n";
    for (std::size_t i = 0; i < bvh.nodes.size(); ++i) {
        const core::BvhNode& n = bvh.nodes[i];
        out << "{\"min\": ";
        put_vec(out, n.box.lo);
        out << ", \"max\": ";
        put_vec(out, n.box.hi);
        if (n.is_leaf()) {
            out << ", \"prims\": [";
            for (uint32_t k = 0; k < n.count; ++k) out << (k ? "," : "") << bvh.prim_ids[n.first + k];
            out << "]}";
        } else {
            out << ", \"left\": " << n.left << ", \"right\": " << n.right << '}';
        }
        out << (i + 1 < bvh.nodes.size() ? ",\n" : "\n");
    }
    out << "]}\n";
}

core::Bvh read_tree_json(const std::string& text, std::size_t* triangles) {
    const nlohmann::json j = nlohmann::json::parse(text);
    if (j.value("format", "") != kTreeFormat) throw std::runtime_error("tree JSON: format is not bvhsim-tree-1");
    core::Bvh bvh;
    bvh.root = j.at("root").get<uint32_t>();
    if (triangles) *triangles = j.at("triangles").get<std::size_t>();
    for (const auto& jn : j.at("nodes")) {
        core::BvhNode n;
        n.box = core::Aabb{get_vec(jn.at("min")), get_vec(jn.at("max"))};
        if (jn.contains("prims")) {
            n.first = static_cast<uint32_t>(bvh.prim_ids.size());
            for (const auto& id : jn["prims"]) bvh.prim_ids.push_back(id.get<uint32_t>());
            n.count = static_cast<uint32_t>(bvh.prim_ids.size()) - n.first;
        } else {
            n.left = jn.at("left").get<uint32_t>();
            n.right = jn.at("right").get<uint32_t>();
        }
        bvh.nodes.push_back(n);
    }
    return bvh;
}

}  // namespace bvh::report
