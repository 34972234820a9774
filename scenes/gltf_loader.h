// glTF 2.0 (.gltf / .glb) loading: positions and triangle indices only.
//
// Triangle numbering (DESIGN.md "Outputs"): the default scene's (else the
// first scene's) root nodes in array order, each node depth-first (node, then
// its children in array order), each node's mesh primitives in order, each
// primitive's triangles in index order. Degenerate triangles are kept.
// A file without any scene uses as roots every node that is nobody's child,
// in node array order.
//
// What is read: POSITION and indices; node transforms (matrix or TRS, composed
// down the hierarchy, in double precision, rounded to float at the end).
// Never read: normals, UVs, materials, textures, images (a no-op image loader
// is installed, and image files are never opened), skins and morph targets
// (bind-pose/base positions are used, with a warning).
//
// Primitive modes: TRIANGLES as is; TRIANGLE_STRIP and TRIANGLE_FAN are
// converted to triangles with the glTF 2.0 spec's vertex order
// (strip: {v[i], v[i+1+i%2], v[i+2-i%2]}; fan: {v[i+1], v[i+2], v[0]});
// POINTS, LINES, LINE_LOOP, LINE_STRIP are skipped with a warning.
//
// Accepted data: index component types u8/u16/u32; non-indexed primitives;
// POSITION as float32 VEC3, or, as KHR_mesh_quantization allows, (normalized
// or not) i8/u8/i16/u16 VEC3 converted to float; sparse accessors (POSITION
// and indices) are supported; an accessor without a bufferView reads as zeros.
//
// Vertices: for each primitive instance, only the vertices its triangles use
// are emitted, transformed to world space, in order of first use; indices are
// offset accordingly. Vertices shared between primitives are not merged.
//
// Rejected with SceneError("<file>: <problem>"): missing/unreadable file, not
// glTF (not JSON / no GLB magic / no asset.version 2.x), JSON nested deeper
// than kMaxJsonDepth, more triangles or primitive instances than
// LoadOptions::max_triangles (counted from the accessor counts and the node
// instances before anything is expanded), truncated file or
// buffer, accessor outside its bufferView, bufferView outside its buffer,
// dangling references (accessor, bufferView, buffer, mesh, node, scene),
// index out of range, NaN/infinite position (also after the node transform),
// non-affine or non-finite node matrix, a node that is its own ancestor or is
// reached twice, no triangles at all, a buffer URI outside the scene's folder
// (absolute paths, "..", backslashes, URI schemes other than data:, and a
// symlink whose real path leaves the folder: the check is on real paths, and
// the resolved file is the one read), required
// extensions that change geometry (Draco, meshopt, GPU instancing),
// i32/u32/double POSITION components, TRIANGLES whose index count is not a
// multiple of 3, wrong JSON types in the fields that define geometry (which
// tinygltf 2.7 would silently turn into defaults). Only accessors, buffer
// views and buffers that are used are bounds-checked. Sparse indices need
// not be increasing (later entries win).
//
// Text from the file (names, URIs, the parser's messages) is passed through
// printable() before it goes into a message: one line, no escape sequences.
// Warnings come one line per kind, with a count and the first instance.
//
// Images: a no-op image loader is installed and the filesystem callbacks only
// let tinygltf open the external buffer files named in the JSON (checked
// first), so image files are never opened, let alone decoded.
#pragma once

#include "scenes/scene.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace bvh::scenes {

// Deepest JSON nesting accepted. tinygltf converts `extras` and `extensions`
// recursively, so a file nested 20,000 deep overflows the stack; the glTF
// structure itself is about 6 deep and real extras a few more. 128 leaves
// ample room for both and stays far below any stack (also under ASan).
constexpr std::size_t kMaxJsonDepth = 128;

// The nesting of arrays and objects at which JSON text first goes deeper than
// `limit` (strings skipped), or 0 if it never does: one linear pass without
// recursion, before any parser runs. The configuration reader bounds its
// documents with it too.
std::size_t json_depth_over(const char* text, std::size_t size, std::size_t limit);

// Most triangles a file may expand to. Assumption (the paper states no scene
// limit): what the standard instantiation's DRAM holds (R = 2 pairs, §4;
// 1.5 GiB per channel, dram_timing.h; 24-byte records, prim_record.h). The
// tree channel, the fullest, holds its pair's half of the scene (12 bytes per
// triangle) and the platform's two double-buffered trees (2 x (32 x 2 + 4) =
// 136 bytes per triangle): 148 bytes per triangle, 1.5 x 2^30 / 148 =
// 10,882,025, rounded down. A larger instantiation
// raises it (bvhsim --max-triangles, config scene.max_triangles); the hardware
// builder still checks the exact need of its instantiation.
constexpr uint64_t kDefaultMaxTriangles = 10'800'000;

struct LoadOptions {
    // A file that would expand to more triangles (after instancing) or more
    // primitive instances than this is refused before anything is expanded.
    uint64_t max_triangles = kDefaultMaxTriangles;
    // How the limit is named in the refusal (the caller's option or key).
    std::string max_triangles_name = "max_triangles";
};

// Loads a .gltf or .glb file (the format is detected from the content, not
// from the extension). External buffers must lie inside the file's folder.
// Non-fatal issues (skipped primitives, ignored skins, ...) are appended to
// *warnings when given; the library never prints.
Scene load_gltf(const std::string& path, std::vector<std::string>* warnings = nullptr, const LoadOptions& options = {});

// Same, from memory (GLB or JSON). Only data: URIs and the GLB BIN chunk can
// hold buffers: any external URI is refused. `name` becomes Scene::name and
// prefixes error messages.
Scene load_gltf_from_memory(const void* data, std::size_t size, const std::string& name,
                            std::vector<std::string>* warnings = nullptr, const LoadOptions& options = {});

}  // namespace bvh::scenes
