// The tree as JSON (DESIGN.md "Outputs"):
//   {"format": "bvhsim-tree-1", "triangles": N, "root": 0, "nodes": [...]}
// inner node {"min": [x,y,z], "max": [x,y,z], "left": i, "right": j},
// leaf {"min": [...], "max": [...], "prims": [triangle ids]}.
// Floats are written in the shortest form that reads back to the same float.
#pragma once

#include "core/bvh.h"

#include <cstddef>
#include <iosfwd>
#include <string>

namespace bvh::report {

inline constexpr const char* kTreeFormat = "bvhsim-tree-1";

// Streams the tree (no DOM: a multi-million-node tree stays small in memory).
void write_tree_json(std::ostream& out, const core::Bvh& bvh, std::size_t triangles);

// Parses a tree written by write_tree_json; throws std::runtime_error on a
// document that is not one.
core::Bvh read_tree_json(const std::string& text, std::size_t* triangles = nullptr);

}  // namespace bvh::report
