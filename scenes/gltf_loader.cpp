#include "scenes/gltf_loader.h"

#include "scenes/gltf_model.h"
#include "scenes/printable_text.h"

// Debian's libtinygltf-dev ships the implementation in libtinygltf.so: include
// the header plainly. Do not define TINYGLTF_IMPLEMENTATION (duplicate
// symbols) nor TINYGLTF_NO_STB_IMAGE & co. (they change the inline default
// member initialisers of tinygltf::TinyGLTF against the ones compiled into the
// .so). The declarations part of the header does not include stb or json.
#include <tiny_gltf.h>

#include <nlohmann/json.hpp>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <new>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

namespace bvh::scenes {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr uint32_t kGlbMagic = 0x46546C67;   // "glTF"
constexpr uint32_t kChunkJson = 0x4E4F534A;  // "JSON"
constexpr uint32_t kChunkBin = 0x004E4942;   // "BIN\0"
constexpr uint32_t kNoVertex = std::numeric_limits<uint32_t>::max();

// Thrown inside the loader; load_gltf* prefixes the input name.
using Problem = gltf::Problem;
[[noreturn]] void fail(const std::string& what) { throw Problem{what}; }

// Every text from the file goes through printable(): one line, no escape sequences.
std::string quote(const std::string& s) { return "'" + printable(s) + "'"; }

uint32_t read_u32le(const unsigned char* p) {
    return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

// Same decoding as tinygltf's (dlib) urldecode, so that our idea of the file a
// buffer URI names is tinygltf's.
std::string urldecode(const std::string& s) {
    auto hex = [](char c) -> int {
        if (c >= '0' && c <= '9') return c - '0';
        if (c >= 'a' && c <= 'f') return c - 'a' + 10;
        if (c >= 'A' && c <= 'F') return c - 'A' + 10;
        return 0;
    };
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '+') {
            out += ' ';
        } else if (s[i] == '%' && s.size() > i + 2) {
            out += char(hex(s[i + 1]) << 4 | hex(s[i + 2]));
            i += 2;
        } else {
            out += s[i];
        }
    }
    return out;
}

// Whole file into `out` (sized read: istreambuf_iterator is slow on big files).
bool read_file(const std::string& path, std::vector<unsigned char>& out) {
    std::ifstream f(path, std::ios::binary | std::ios::ate);
    if (!f) return false;
    const std::streamoff size = f.tellg();
    if (size < 0) return false;
    out.resize(std::size_t(size));
    f.seekg(0);
    return size == 0 || bool(f.read(reinterpret_cast<char*>(out.data()), size));
}

// ---------------------------------------------------------------------------
// The raw input: JSON text plus, for GLB, the BIN chunk.

struct RawInput {
    bool binary = false;
    const char* json_text = nullptr;
    std::size_t json_size = 0;
    bool has_bin = false;
    std::size_t bin_size = 0;
};

RawInput split_input(const unsigned char* data, std::size_t size) {
    RawInput in;
    if (size == 0) fail("empty file");
    if (size >= 4 && read_u32le(data) == kGlbMagic) {
        in.binary = true;
        if (size < 20) fail("truncated GLB: " + std::to_string(size) + " bytes, the header alone needs 20");
        const uint32_t version = read_u32le(data + 4);
        const uint32_t length = read_u32le(data + 8);
        if (version != 2) fail("GLB version " + std::to_string(version) + " is not supported (glTF 2.0 only)");
        if (length > size) {
            fail("truncated GLB: header says " + std::to_string(length) + " bytes, file has " + std::to_string(size));
        }
        const uint64_t json_len = read_u32le(data + 12);
        if (read_u32le(data + 16) != kChunkJson) fail("malformed GLB: first chunk is not JSON");
        if (20 + json_len > length) {
            fail("truncated GLB: JSON chunk of " + std::to_string(json_len) + " bytes exceeds the " +
                 std::to_string(length) + "-byte file length");
        }
        in.json_text = reinterpret_cast<const char*>(data + 20);
        in.json_size = std::size_t(json_len);
        const uint64_t bin_at = 20 + json_len;
        if (bin_at < length) {
            if (bin_at + 8 > length) fail("truncated GLB: BIN chunk header cut off");
            const uint64_t bin_len = read_u32le(data + bin_at);
            if (read_u32le(data + bin_at + 4) != kChunkBin) fail("malformed GLB: second chunk is not BIN");
            if (bin_at + 8 + bin_len > length) {
                fail("truncated GLB: BIN chunk of " + std::to_string(bin_len) + " bytes exceeds the " +
                     std::to_string(length) + "-byte file length");
            }
            in.has_bin = true;
            in.bin_size = std::size_t(bin_len);
        }
        if (size > std::numeric_limits<unsigned int>::max()) fail("GLB larger than 4 GiB");
    } else {
        in.json_text = reinterpret_cast<const char*>(data);
        in.json_size = size;
    }
    if (in.json_size > std::numeric_limits<unsigned int>::max()) fail("JSON larger than 4 GiB");
    return in;
}

// Decoded size of base64 text (4 characters -> 3 bytes; '=' padding).
std::size_t base64_size(const std::string& text) {
    std::size_t chars = 0;
    for (char c : text) {
        if (std::isalnum(static_cast<unsigned char>(c)) || c == '+' || c == '/') ++chars;
    }
    return chars * 6 / 8;
}

// ---------------------------------------------------------------------------
// Pre-scan of the JSON: what tinygltf 2.7 tolerates silently (wrong types turn
// into defaults, malformed primitives are dropped), plus the buffer URIs.

struct ExternalBuffer {
    std::string key;   // lexically normal absolute path, as the FS callbacks see it
    std::string real;  // its real path (symlinks resolved, inside the folder): what is read
    std::size_t byte_length = 0;
};

struct PreScan {
    std::vector<std::size_t> primitives_per_mesh;
    std::vector<ExternalBuffer> external_buffers;
    std::vector<std::string> extensions_used;
};

bool is_index(const json& v) { return v.is_number_integer() && v.get<int64_t>() >= 0; }

void require_index(const json& obj, const char* key, const std::string& where) {
    auto it = obj.find(key);
    if (it != obj.end() && !is_index(*it)) {
        fail((where.empty() ? std::string(key) : where + "." + key) + " is not a non-negative integer");
    }
}

void require_index_array(const json& obj, const char* key, const std::string& where) {
    auto it = obj.find(key);
    if (it == obj.end()) return;
    if (!it->is_array()) fail(where + "." + key + " is not an array");
    for (std::size_t i = 0; i < it->size(); ++i) {
        if (!is_index((*it)[i])) fail(where + "." + key + "[" + std::to_string(i) + "] is not a non-negative integer");
    }
}

void require_number_array(const json& obj, const char* key, std::size_t n, const std::string& where) {
    auto it = obj.find(key);
    if (it == obj.end()) return;
    if (!it->is_array() || it->size() != n) {
        fail(where + "." + key + " is not an array of " + std::to_string(n) + " numbers");
    }
    for (const json& v : *it) {
        if (!v.is_number()) fail(where + "." + key + " is not an array of " + std::to_string(n) + " numbers");
    }
}

const json* array_member(const json& root, const char* key) {
    auto it = root.find(key);
    if (it == root.end()) return nullptr;
    if (!it->is_array()) fail(std::string("'") + key + "' is not an array");
    return &*it;
}

// Extensions that change what the geometry is: we cannot honour them.
bool geometry_extension_unsupported(const std::string& ext) {
    return ext == "KHR_draco_mesh_compression" || ext == "EXT_meshopt_compression" ||
           ext == "KHR_meshopt_compression" || ext == "EXT_mesh_gpu_instancing";
}

PreScan prescan(const RawInput& in, const std::optional<fs::path>& base_dir) {
    // The recursive conversions (tinygltf's extras/extensions) must never see
    // a nesting deep enough to exhaust the stack.
    if (json_depth_over(in.json_text, in.json_size, kMaxJsonDepth)) {
        fail(std::string(in.binary ? "GLB JSON chunk" : "JSON") + " nested more than " + std::to_string(kMaxJsonDepth) +
             " levels deep (arrays and objects): refused before parsing");
    }
    json root;
    try {
        root = json::parse(in.json_text, in.json_text + in.json_size);
    } catch (const json::exception& e) {
        fail(std::string(in.binary ? "malformed GLB: JSON chunk" : "not a glTF file (or truncated): not valid JSON") +
             " (" + printable(e.what()) + ")");  // its "last read" holds bytes of the file
    }
    if (!root.is_object()) fail("not a glTF file: the JSON top level is not an object");
    auto asset = root.find("asset");
    if (asset == root.end() || !asset->is_object() || !asset->contains("version") || !(*asset)["version"].is_string()) {
        fail("not a glTF file: no asset.version");
    }
    const std::string version = (*asset)["version"].get<std::string>();
    if (version.rfind("2.", 0) != 0) fail("glTF version " + printable(version) + " is not supported (glTF 2.0 only)");

    PreScan ps;
    if (const json* req = array_member(root, "extensionsRequired")) {
        for (const json& e : *req) {
            if (e.is_string() && geometry_extension_unsupported(e.get<std::string>())) {
                fail("required extension " + printable(e.get<std::string>()) + " is not supported");
            }
        }
    }
    if (const json* used = array_member(root, "extensionsUsed")) {
        for (const json& e : *used) {
            if (e.is_string()) ps.extensions_used.push_back(e.get<std::string>());
        }
    }

    require_index(root, "scene", "");
    if (const json* scenes = array_member(root, "scenes")) {
        for (std::size_t i = 0; i < scenes->size(); ++i) {
            const std::string where = "scenes[" + std::to_string(i) + "]";
            if (!(*scenes)[i].is_object()) fail(where + " is not an object");
            require_index_array((*scenes)[i], "nodes", where);
        }
    }
    if (const json* nodes = array_member(root, "nodes")) {
        for (std::size_t i = 0; i < nodes->size(); ++i) {
            const json& n = (*nodes)[i];
            const std::string where = "nodes[" + std::to_string(i) + "]";
            if (!n.is_object()) fail(where + " is not an object");
            require_index(n, "mesh", where);
            require_index_array(n, "children", where);
            require_number_array(n, "matrix", 16, where);
            require_number_array(n, "translation", 3, where);
            require_number_array(n, "rotation", 4, where);
            require_number_array(n, "scale", 3, where);
        }
    }
    // tinygltf refuses a skin without a joints array of integers, but says
    // nothing ("malformed glTF: " and an empty reason): named here.
    if (const json* skins = array_member(root, "skins")) {
        for (std::size_t i = 0; i < skins->size(); ++i) {
            const json& sk = (*skins)[i];
            const std::string where = "skins[" + std::to_string(i) + "]";
            if (!sk.is_object()) fail(where + " is not an object");
            if (!sk.contains("joints")) fail(where + ".joints is missing (a skin lists its joint nodes)");
            require_index_array(sk, "joints", where);
            require_index(sk, "skeleton", where);
            require_index(sk, "inverseBindMatrices", where);
        }
    }
    if (const json* meshes = array_member(root, "meshes")) {
        for (std::size_t i = 0; i < meshes->size(); ++i) {
            const json& m = (*meshes)[i];
            const std::string where = "meshes[" + std::to_string(i) + "]";
            if (!m.is_object()) fail(where + " is not an object");
            auto prims = m.find("primitives");
            if (prims == m.end() || !prims->is_array()) fail(where + ".primitives is not an array");
            for (std::size_t k = 0; k < prims->size(); ++k) {
                const json& p = (*prims)[k];
                const std::string pw = where + ".primitives[" + std::to_string(k) + "]";
                if (!p.is_object()) fail(pw + " is not an object");
                auto attrs = p.find("attributes");
                if (attrs == p.end() || !attrs->is_object()) fail(pw + ".attributes is not an object");
                for (auto a = attrs->begin(); a != attrs->end(); ++a) {
                    if (!is_index(a.value()))
                        fail(pw + ".attributes." + printable(a.key()) + " is not a non-negative integer");
                }
                require_index(p, "indices", pw);
                auto mode = p.find("mode");
                if (mode != p.end() && !mode->is_number_integer()) fail(pw + ".mode is not an integer");
            }
            ps.primitives_per_mesh.push_back(prims->size());
        }
    }

    if (const json* buffers = array_member(root, "buffers")) {
        for (std::size_t i = 0; i < buffers->size(); ++i) {
            const json& b = (*buffers)[i];
            const std::string where = "buffer " + std::to_string(i);
            if (!b.is_object()) fail(where + " is not an object");
            auto bl = b.find("byteLength");
            if (bl == b.end() || !is_index(*bl)) fail(where + ": byteLength is missing or not a non-negative integer");
            const auto byte_length = bl->get<uint64_t>();
            // glTF: byteLength >= 1. tinygltf reads an empty buffer with .at(0)
            // (a GLB's failed with vector::_M_range_check, a .gltf's said its
            // external file "is empty").
            if (byte_length == 0) fail(where + ": byteLength is 0 (glTF requires at least 1 byte)");
            auto uri_it = b.find("uri");
            if (uri_it == b.end()) {
                if (!in.binary) fail(where + " has no uri");
                if (!in.has_bin) fail(where + " has no uri and the GLB has no BIN chunk");
                if (byte_length > in.bin_size) {
                    fail("truncated GLB: " + where + " needs " + std::to_string(byte_length) +
                         " bytes, the BIN chunk has " + std::to_string(in.bin_size));
                }
                continue;
            }
            if (!uri_it->is_string()) fail(where + ": uri is not a string");
            const std::string uri = uri_it->get<std::string>();
            if (tinygltf::IsDataURI(uri)) {
                // tinygltf needs the decoded size to equal byteLength: say which way it is off.
                const std::size_t n = base64_size(uri.substr(uri.find(',') + 1));
                if (n != byte_length) {
                    fail(where + ": data URI holds " + std::to_string(n) + " bytes, byteLength says " +
                         std::to_string(byte_length) + (n < byte_length ? " (truncated)" : ""));
                }
                continue;
            }
            if (uri.rfind("data:", 0) == 0) fail(where + ": unsupported data URI (only base64 buffer types)");
            if (!base_dir) fail(where + " refers to the external file " + quote(uri) + ": not allowed here");
            const std::string decoded = urldecode(uri);
            // A URI scheme (http:, file:, C: ...) or an absolute path leaves the folder.
            const auto colon = decoded.find(':');
            const bool has_scheme = colon != std::string::npos && decoded.find('/') > colon;
            if (decoded.empty()) fail(where + " has an empty uri");
            if (has_scheme || decoded[0] == '/' || decoded.find('\\') != std::string::npos) {
                fail(where + " uri " + quote(uri) + " points outside the scene's folder (refused)");
            }
            const fs::path rel = fs::path(decoded).lexically_normal();
            if (!rel.empty() && *rel.begin() == "..") {
                fail(where + " uri " + quote(uri) + " points outside the scene's folder (refused)");
            }
            // tinygltf asks for JoinPath(base_dir, decoded): base_dir + "/" + decoded.
            const fs::path full = fs::path(base_dir->string() + "/" + decoded).lexically_normal();
            std::error_code ec;
            if (!fs::is_regular_file(full, ec)) {
                fail(where + ": file " + quote(uri) + " not found (" + quote(full.string()) + ")");
            }
            // The text stays inside; a symlink on the way may still lead out.
            // Compare real paths, and read the real one (no second lookup).
            const fs::path real = fs::canonical(full, ec);
            if (ec) fail(where + ": cannot resolve " + quote(full.string()) + " (" + ec.message() + ")");
            const fs::path real_dir = fs::canonical(*base_dir, ec);
            if (ec) fail("cannot resolve the scene's folder " + quote(base_dir->string()) + " (" + ec.message() + ")");
            const auto [dir_end, real_at] = std::mismatch(real_dir.begin(), real_dir.end(), real.begin(), real.end());
            if (dir_end != real_dir.end() || real_at == real.end()) {
                fail(where + " uri " + quote(uri) + " is a link to " + quote(real.string()) +
                     ", outside the scene's folder (refused)");
            }
            const auto fsize = fs::file_size(real, ec);
            if (ec) fail(where + ": cannot read " + quote(real.string()) + " (" + ec.message() + ")");
            if (fsize < byte_length) {
                fail(where + ": " + quote(uri) + " is truncated: " + std::to_string(fsize) + " bytes, byteLength is " +
                     std::to_string(byte_length));
            }
            ps.external_buffers.push_back({full.string(), real.string(), std::size_t(byte_length)});
        }
    }
    return ps;
}

// ---------------------------------------------------------------------------
// tinygltf callbacks: only the external buffer files found by the pre-scan may
// be opened. Everything else (images, "./x" fallbacks, files outside the
// folder) does not "exist", so tinygltf never reads it.

struct AllowedFile {
    std::string real;  // the file read for this key
    std::size_t byte_length = 0;
};

struct FsContext {
    std::map<std::string, AllowedFile> allowed;  // key -> real path, byteLength
    std::string read_error;
};

const AllowedFile* allowed_file(const std::string& path, void* user) {
    const auto* ctx = static_cast<const FsContext*>(user);
    const fs::path p(path);
    if (!p.is_absolute()) return nullptr;
    auto it = ctx->allowed.find(p.lexically_normal().string());
    return it == ctx->allowed.end() ? nullptr : &it->second;
}

bool fs_file_exists(const std::string& path, void* user) { return allowed_file(path, user) != nullptr; }

std::string fs_expand_file_path(const std::string& path, void*) { return path; }  // no ~ or $VAR expansion

bool fs_read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
    const AllowedFile* file = allowed_file(path, user);
    if (!file) {
        if (err) *err = "refused";
        return false;
    }
    if (!read_file(file->real, *out)) {
        static_cast<FsContext*>(user)->read_error = "cannot read " + quote(file->real);
        if (err) *err = "cannot read";
        return false;
    }
    // tinygltf wants the size to equal byteLength exactly; trailing bytes
    // beyond byteLength (padding) are allowed by the spec, so drop them.
    if (out->size() > file->byte_length) out->resize(file->byte_length);
    return true;
}

bool fs_write_whole_file(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    if (err) *err = "writing is disabled";
    return false;
}

// Images are never decoded: accept and ignore the bytes.
bool no_image_loader(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
                     void*) {
    return true;
}

// ---------------------------------------------------------------------------
// Accessor reading with our own bounds checks.

int component_size(int type) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
        case TINYGLTF_COMPONENT_TYPE_INT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
        case TINYGLTF_COMPONENT_TYPE_DOUBLE: return 8;
        default: return 0;
    }
}

const char* component_name(int type) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: return "byte";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "unsigned byte";
        case TINYGLTF_COMPONENT_TYPE_SHORT: return "short";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "unsigned short";
        case TINYGLTF_COMPONENT_TYPE_INT: return "int";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "unsigned int";
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return "float";
        case TINYGLTF_COMPONENT_TYPE_DOUBLE: return "double";
        default: return "unknown";
    }
}

double read_component(const unsigned char* p, int type, bool normalized) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            const auto v = static_cast<int8_t>(p[0]);
            return normalized ? std::max(v / 127.0, -1.0) : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? p[0] / 255.0 : p[0];
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            int16_t v;
            std::memcpy(&v, p, 2);
            return normalized ? std::max(v / 32767.0, -1.0) : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            uint16_t v;
            std::memcpy(&v, p, 2);
            return normalized ? v / 65535.0 : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return read_u32le(p);
        case TINYGLTF_COMPONENT_TYPE_FLOAT: {
            float v;
            std::memcpy(&v, p, 4);
            return v;
        }
        default: return 0.0;  // excluded by the callers
    }
}

// a + b * c <= limit, without overflow.
bool fits(uint64_t a, uint64_t b, uint64_t c, uint64_t limit) {
    if (a > limit) return false;
    if (b == 0 || c == 0) return true;
    return b <= (limit - a) / c;
}

// Bytes [offset, offset + stride*(count-1) + elem) of a bufferView, checked.
struct ByteRange {
    const unsigned char* base = nullptr;  // nullptr: no bufferView, reads as zeros
    std::size_t stride = 0;
};

ByteRange view_range(const tinygltf::Model& m, int view_index, std::size_t offset, std::size_t count, std::size_t elem,
                     std::size_t explicit_stride, const std::string& what) {
    if (view_index < 0) return {};
    if (std::size_t(view_index) >= m.bufferViews.size()) {
        fail(what + " refers to bufferView " + std::to_string(view_index) + ", which does not exist");
    }
    const tinygltf::BufferView& view = m.bufferViews[std::size_t(view_index)];
    const std::string vw = "bufferView " + std::to_string(view_index);
    if (view.buffer < 0 || std::size_t(view.buffer) >= m.buffers.size()) {
        fail(vw + " refers to buffer " + std::to_string(view.buffer) + ", which does not exist");
    }
    const tinygltf::Buffer& buffer = m.buffers[std::size_t(view.buffer)];
    if (!fits(view.byteOffset, view.byteLength, 1, buffer.data.size())) {
        fail(vw + " (offset " + std::to_string(view.byteOffset) + ", length " + std::to_string(view.byteLength) +
             ") is out of bounds of buffer " + std::to_string(view.buffer) + " (" + std::to_string(buffer.data.size()) +
             " bytes)");
    }
    const std::size_t stride = explicit_stride ? explicit_stride : elem;
    if (stride < elem) {
        fail(what + ": byteStride " + std::to_string(stride) + " is smaller than the element size " +
             std::to_string(elem));
    }
    const bool inside =
        offset <= view.byteLength && (count == 0 || (elem <= view.byteLength - offset &&
                                                     fits(0, count - 1, stride, view.byteLength - offset - elem)));
    if (!inside) {
        fail(what + " (offset " + std::to_string(offset) + ", " + std::to_string(count) + " elements of " +
             std::to_string(elem) + " bytes, stride " + std::to_string(stride) + ") is out of bounds of " + vw + " (" +
             std::to_string(view.byteLength) + " bytes)");
    }
    return {buffer.data.data() + view.byteOffset + offset, stride};
}

// An accessor's elements as doubles, random access. A sparse accessor keeps its
// overrides in a map: a dense copy would cost memory in proportion to `count`,
// which a small file can set to 2^32-1.
class AccessorReader {
public:
    AccessorReader(const tinygltf::Model& m, int index, int ncomp, const std::string& what, bool allow_normalized)
        : what_(what), ncomp_(ncomp) {
        const tinygltf::Accessor& a = m.accessors[std::size_t(index)];
        type_ = a.componentType;
        normalized_ = allow_normalized && a.normalized;
        count_ = a.count;
        const std::size_t elem = std::size_t(component_size(type_)) * std::size_t(ncomp);
        if (elem == 0) fail(what + ": invalid componentType " + std::to_string(type_));
        std::size_t stride = 0;
        if (a.bufferView >= 0 && std::size_t(a.bufferView) < m.bufferViews.size()) {
            stride = m.bufferViews[std::size_t(a.bufferView)].byteStride;
        }
        range_ = view_range(m, a.bufferView, a.byteOffset, count_, elem, stride, what);
        if (a.sparse.isSparse) materialise_sparse(m, a, elem);
    }

    std::size_t count() const { return count_; }

    double get(std::size_t i, int c) const {
        const std::size_t csize = std::size_t(component_size(type_));
        if (!overrides_.empty()) {
            auto it = overrides_.find(i);
            if (it != overrides_.end()) {
                return read_component(sparse_values_ + it->second * elem_ + std::size_t(c) * csize, type_, normalized_);
            }
        }
        if (!range_.base) return 0.0;
        return read_component(range_.base + i * range_.stride + std::size_t(c) * csize, type_, normalized_);
    }

private:
    void materialise_sparse(const tinygltf::Model& m, const tinygltf::Accessor& a, std::size_t elem) {
        if (a.sparse.count < 0) fail(what_ + ": negative sparse count");
        const auto n = std::size_t(a.sparse.count);

        const int itype = a.sparse.indices.componentType;
        if (itype != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && itype != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
            itype != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
            fail(what_ + ": sparse indices have component type " + component_name(itype));
        }
        if (a.sparse.indices.bufferView < 0 || a.sparse.values.bufferView < 0 || a.sparse.indices.byteOffset < 0 ||
            a.sparse.values.byteOffset < 0) {
            fail(what_ + ": sparse indices/values need a bufferView and a non-negative byteOffset");
        }
        const std::size_t isize = std::size_t(component_size(itype));
        // Sparse indices and values are tightly packed (spec): no byteStride.
        const ByteRange idx = view_range(m, a.sparse.indices.bufferView, std::size_t(a.sparse.indices.byteOffset), n,
                                         isize, 0, what_ + " sparse indices");
        const ByteRange val = view_range(m, a.sparse.values.bufferView, std::size_t(a.sparse.values.byteOffset), n,
                                         elem, 0, what_ + " sparse values");
        sparse_values_ = val.base;
        elem_ = elem;
        for (std::size_t k = 0; k < n; ++k) {
            const auto target = std::size_t(read_component(idx.base + k * isize, itype, false));
            if (target >= count_) {
                fail(what_ + ": sparse index " + std::to_string(target) + " out of range (" + std::to_string(count_) +
                     " elements)");
            }
            overrides_.insert_or_assign(target, k);  // later entries win
        }
    }

    std::string what_;
    int ncomp_;
    int type_ = 0;
    bool normalized_ = false;
    std::size_t count_ = 0;
    ByteRange range_;
    std::unordered_map<std::size_t, std::size_t> overrides_;  // element -> its entry in the sparse values
    const unsigned char* sparse_values_ = nullptr;
    std::size_t elem_ = 0;
};

// ---------------------------------------------------------------------------
// Scene graph walk and primitive assembly.

std::string node_label(const tinygltf::Model& m, int n) {
    const std::string& name = m.nodes[std::size_t(n)].name;
    return "node " + std::to_string(n) + (name.empty() ? "" : " " + quote(name));
}

glm::dmat4 local_transform(const tinygltf::Model& m, int n) {
    const tinygltf::Node& node = m.nodes[std::size_t(n)];
    glm::dmat4 t(1.0);
    if (node.matrix.size() == 16) {
        t = glm::make_mat4(node.matrix.data());  // column-major, as glTF stores it
        const bool affine = t[0][3] == 0.0 && t[1][3] == 0.0 && t[2][3] == 0.0 && t[3][3] == 1.0;
        if (!affine) fail(node_label(m, n) + ": matrix is not affine (last row must be 0 0 0 1)");
    } else {
        glm::dmat4 tr(1.0), rot(1.0), sc(1.0);
        if (node.translation.size() == 3) {
            tr = glm::translate(glm::dmat4(1.0),
                                glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
        }
        if (node.rotation.size() == 4) {
            // glTF: (x, y, z, w); glm::dquat's constructor: (w, x, y, z).
            glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
            const double len = glm::length(q);
            if (!(len > 0.0) || !std::isfinite(len))
                fail(node_label(m, n) + ": rotation quaternion is zero or not finite");
            rot = glm::mat4_cast(q / len);  // glTF requires unit quaternions; tolerate rounding
        }
        if (node.scale.size() == 3) {
            sc = glm::scale(glm::dmat4(1.0), glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
        }
        t = tr * rot * sc;
    }
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(t[c][r])) fail(node_label(m, n) + ": transform is not finite");
    return t;
}

const char* mode_name(int mode) {
    switch (mode) {
        case TINYGLTF_MODE_POINTS: return "POINTS";
        case TINYGLTF_MODE_LINE: return "LINES";
        case TINYGLTF_MODE_LINE_LOOP: return "LINE_LOOP";
        case TINYGLTF_MODE_LINE_STRIP: return "LINE_STRIP";
        case TINYGLTF_MODE_TRIANGLES: return "TRIANGLES";
        case TINYGLTF_MODE_TRIANGLE_STRIP: return "TRIANGLE_STRIP";
        case TINYGLTF_MODE_TRIANGLE_FAN: return "TRIANGLE_FAN";
        default: return "unknown";
    }
}

class Assembler {
public:
    Assembler(const tinygltf::Model& m, Scene& out, std::vector<std::string>* warnings,
              std::vector<gltf::VertexOrigin>* origins = nullptr)
        : m_(m), out_(out), warnings_(warnings), origins_(origins) {}

    void node(int n, const glm::dmat4& world) {
        const tinygltf::Node& node = m_.nodes[std::size_t(n)];
        if (node.mesh < 0) return;
        if (std::size_t(node.mesh) >= m_.meshes.size()) {
            fail(node_label(m_, n) + " refers to mesh " + std::to_string(node.mesh) + ", which does not exist");
        }
        if (node.skin >= 0 && skinned_++ == 0) first_skinned_ = node_label(m_, n);
        const tinygltf::Mesh& mesh = m_.meshes[std::size_t(node.mesh)];
        for (std::size_t k = 0; k < mesh.primitives.size(); ++k) {
            primitive_index_ = uint32_t(k);
            primitive(n, world, mesh.primitives[k],
                      node_label(m_, n) + " mesh " + std::to_string(node.mesh) + " primitive " + std::to_string(k));
        }
    }

    std::size_t skipped() const { return skipped_; }

    // One warning per kind, not one per node: animated files have dozens.
    void summarise() {
        if (skinned_) {
            warn(std::to_string(skinned_) + " skinned node(s) (first: " + first_skinned_ +
                 "): skinning ignored, mesh positions under the node transforms used");
        }
        if (morphed_) {
            warn(std::to_string(morphed_) + " primitive(s) with morph targets (first: " + first_morphed_ +
                 "): targets ignored, base positions used");
        }
        for (const Skipped& k : skipped_kinds_) {
            warn(std::to_string(k.count) + " primitive(s) " + k.kind + " skipped (first: " + k.first + ")");
        }
    }

private:
    void warn(const std::string& w) {
        if (warnings_) warnings_->push_back(w);
    }

    // Skipped primitives are counted per kind and reported once by
    // summarise(): a file of 20,000 point primitives gives one line, not 20,000.
    void skip(const std::string& kind, const std::string& where) {
        ++skipped_;
        for (Skipped& k : skipped_kinds_) {
            if (k.kind == kind) {
                ++k.count;
                return;
            }
        }
        skipped_kinds_.push_back({kind, where, 1});
    }

    void primitive(int n, const glm::dmat4& world, const tinygltf::Primitive& p, const std::string& where) {
        const int mode = p.mode;
        if (mode < TINYGLTF_MODE_POINTS || mode > TINYGLTF_MODE_TRIANGLE_FAN) {
            fail(where + ": unknown primitive mode " + std::to_string(mode));
        }
        if (mode < TINYGLTF_MODE_TRIANGLES) {
            skip(std::string("of mode ") + mode_name(mode) + " (only triangles are used)", where);
            return;
        }
        auto pos_it = p.attributes.find("POSITION");
        if (pos_it == p.attributes.end()) {
            skip("with no POSITION attribute", where);
            return;
        }
        if (!p.targets.empty() && morphed_++ == 0) first_morphed_ = where;

        const AccessorReader pos = positions(pos_it->second, where);
        std::vector<uint32_t> seq;  // vertex references in primitive order
        if (p.indices >= 0) {
            seq = indices(p.indices, pos.count(), where);
        } else {
            if (pos.count() > kNoVertex) fail(where + ": too many vertices");
            seq.resize(pos.count());
            for (std::size_t i = 0; i < seq.size(); ++i) seq[i] = uint32_t(i);
        }

        std::vector<uint32_t> tri;  // 3 per triangle, accessor-local
        const std::size_t k = seq.size();
        if (mode == TINYGLTF_MODE_TRIANGLES) {
            if (k % 3 != 0) {
                fail(where + ": TRIANGLES with " + std::to_string(k) + (p.indices >= 0 ? " indices" : " vertices") +
                     ", not a multiple of 3");
            }
            tri = std::move(seq);
        } else if (k >= 3) {
            tri.reserve((k - 2) * 3);
            for (std::size_t i = 0; i + 2 < k; ++i) {
                if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {  // spec: {v_i, v_{i+1+i%2}, v_{i+2-i%2}}
                    tri.insert(tri.end(), {seq[i], seq[i + 1 + i % 2], seq[i + 2 - i % 2]});
                } else {  // fan, spec: {v_{i+1}, v_{i+2}, v_0}
                    tri.insert(tri.end(), {seq[i + 1], seq[i + 2], seq[0]});
                }
            }
        }
        emit(n, world, pos, pos_it->second, tri, where);
    }

    AccessorReader positions(int index, const std::string& where) {
        const std::string what = where + ": POSITION accessor " + std::to_string(index);
        if (std::size_t(index) >= m_.accessors.size()) fail(what + " does not exist");
        const tinygltf::Accessor& a = m_.accessors[std::size_t(index)];
        if (a.type != TINYGLTF_TYPE_VEC3) fail(what + " is not VEC3");
        switch (a.componentType) {
            case TINYGLTF_COMPONENT_TYPE_FLOAT:
            case TINYGLTF_COMPONENT_TYPE_BYTE:  // KHR_mesh_quantization types, normalized or not
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            case TINYGLTF_COMPONENT_TYPE_SHORT:
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: break;
            default:
                fail(what + " has component type " + component_name(a.componentType) +
                     " (float, or i8/u8/i16/u16 as KHR_mesh_quantization allows)");
        }
        return AccessorReader(m_, index, 3, what, /*allow_normalized=*/true);
    }

    std::vector<uint32_t> indices(int index, std::size_t vertex_count, const std::string& where) {
        const std::string what = where + ": index accessor " + std::to_string(index);
        if (std::size_t(index) >= m_.accessors.size()) fail(what + " does not exist");
        const tinygltf::Accessor& a = m_.accessors[std::size_t(index)];
        if (a.type != TINYGLTF_TYPE_SCALAR) fail(what + " is not SCALAR");
        if (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
            a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
            a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
            fail(what + " has component type " + component_name(a.componentType) +
                 " (must be unsigned byte, short or int)");
        }
        if (a.count > kNoVertex) fail(what + ": too many indices");
        AccessorReader r(m_, index, 1, what, /*allow_normalized=*/false);
        std::vector<uint32_t> out(r.count());
        for (std::size_t i = 0; i < out.size(); ++i) {
            // Indices are read unnormalized (tinygltf may carry the flag).
            const double v = r.get(i, 0);
            if (v >= double(vertex_count)) {
                fail(where + ": index " + std::to_string(uint64_t(v)) + " (element " + std::to_string(i) +
                     " of accessor " + std::to_string(index) + ") out of range: POSITION has " +
                     std::to_string(vertex_count) + " vertices");
            }
            out[i] = uint32_t(v);
        }
        return out;
    }

    void emit(int n, const glm::dmat4& world, const AccessorReader& pos, int pos_index,
              const std::vector<uint32_t>& tri, const std::string& where) {
        if (tri.empty()) return;
        // Dense remap when the primitive uses a good part of the accessor,
        // a hash map when it picks a few vertices out of a huge shared one.
        const bool dense = pos.count() <= 4 * tri.size() + 1024;
        std::vector<uint32_t> remap(dense ? pos.count() : 0, kNoVertex);
        std::unordered_map<uint32_t, uint32_t> sparse_remap;
        // Grow geometrically: an exact reserve per primitive would copy the
        // whole index array once per primitive.
        const std::size_t need = out_.indices.size() + tri.size();
        if (need > out_.indices.capacity()) out_.indices.reserve(std::max(need, 2 * out_.indices.capacity()));
        for (uint32_t v : tri) {
            uint32_t* slot = nullptr;
            if (dense) {
                slot = &remap[v];
            } else {
                slot = &sparse_remap.try_emplace(v, kNoVertex).first->second;
            }
            if (*slot == kNoVertex) {
                if (out_.vertices.size() >= kNoVertex) fail(where + ": more than 2^32-1 vertices in the scene");
                const glm::dvec3 local(pos.get(v, 0), pos.get(v, 1), pos.get(v, 2));
                if (!std::isfinite(local.x) || !std::isfinite(local.y) || !std::isfinite(local.z)) {
                    fail(where + ": POSITION accessor " + std::to_string(pos_index) + " element " + std::to_string(v) +
                         " is not finite (" + vec_text(local) + ")");
                }
                const glm::dvec4 w = world * glm::dvec4(local, 1.0);
                const glm::vec3 f(float(w.x), float(w.y), float(w.z));
                if (!std::isfinite(f.x) || !std::isfinite(f.y) || !std::isfinite(f.z)) {
                    fail(where + ": POSITION accessor " + std::to_string(pos_index) + " element " + std::to_string(v) +
                         " is not finite in float after the transform of " + node_label(m_, n) + " (" +
                         vec_text(glm::dvec3(w)) + ")");
                }
                *slot = uint32_t(out_.vertices.size());
                out_.vertices.push_back(f);
                if (origins_) origins_->push_back({n, primitive_index_, v});
            }
            out_.indices.push_back(*slot);
        }
    }

    static std::string vec_text(const glm::dvec3& v) {
        std::ostringstream s;
        s << v.x << ", " << v.y << ", " << v.z;
        return s.str();
    }

    const tinygltf::Model& m_;
    Scene& out_;
    std::vector<std::string>* warnings_;
    std::vector<gltf::VertexOrigin>* origins_;  // where each emitted vertex comes from (animation)
    uint32_t primitive_index_ = 0;              // of the mesh primitive being emitted
    struct Skipped {
        std::string kind;   // "of mode POINTS (...)", "with no POSITION attribute"
        std::string first;  // where the first one is
        std::size_t count;
    };
    std::size_t skipped_ = 0;
    std::vector<Skipped> skipped_kinds_;  // in order of first appearance
    std::size_t skinned_ = 0, morphed_ = 0;
    std::string first_skinned_, first_morphed_;
};

// The root nodes the numbering starts from (see the header).
std::vector<int> scene_roots(const tinygltf::Model& m, std::vector<std::string>* warnings) {
    const std::size_t nn = m.nodes.size();
    for (std::size_t i = 0; i < nn; ++i) {
        for (int c : m.nodes[i].children) {
            if (c < 0 || std::size_t(c) >= nn) {
                fail(node_label(m, int(i)) + " has child " + std::to_string(c) + ", which does not exist");
            }
        }
    }

    std::vector<int> roots;
    if (!m.scenes.empty()) {
        std::size_t s = 0;
        if (m.defaultScene >= 0) {
            s = std::size_t(m.defaultScene);
            if (s >= m.scenes.size()) {
                fail("default scene " + std::to_string(s) + " does not exist (" + std::to_string(m.scenes.size()) +
                     " scenes)");
            }
        } else if (m.scenes.size() > 1 && warnings) {
            warnings->push_back("no default scene: using scene 0 of " + std::to_string(m.scenes.size()));
        }
        roots = m.scenes[s].nodes;
        for (int r : roots) {
            if (r < 0 || std::size_t(r) >= nn) {
                fail("scene " + std::to_string(s) + " has root node " + std::to_string(r) + ", which does not exist");
            }
        }
    } else {
        if (m.defaultScene >= 0)
            fail("default scene " + std::to_string(m.defaultScene) + " does not exist (no scenes)");
        // No scene at all: every node that is nobody's child, in array order.
        std::vector<bool> is_child(nn, false);
        for (const auto& node : m.nodes)
            for (int c : node.children) is_child[std::size_t(c)] = true;
        for (std::size_t i = 0; i < nn; ++i)
            if (!is_child[i]) roots.push_back(int(i));
        if (warnings && nn > 0) {
            warnings->push_back("no scenes: using the " + std::to_string(roots.size()) +
                                " nodes that are nobody's child as roots");
        }
    }

    return roots;
}

// Visits every node reached from `roots` depth-first with its world transform.
// Iterative (deep hierarchies must not overflow the C++ stack); a node on the
// current path is a cycle, a node seen before is a second parent (glTF
// requires disjoint trees).
template <class Visit>
void traverse(const tinygltf::Model& m, const std::vector<int>& roots, Visit&& visit) {
    const std::size_t nn = m.nodes.size();
    enum : uint8_t { kUnseen, kOnPath, kDone };
    std::vector<uint8_t> state(nn, kUnseen);
    struct Frame {
        int node;
        glm::dmat4 world;
        std::size_t next_child;
    };
    std::vector<Frame> stack;

    auto enter = [&](int n, const glm::dmat4& parent) {
        if (state[std::size_t(n)] == kOnPath) {
            std::string path;
            bool on = false;
            for (const Frame& f : stack) {
                on = on || f.node == n;
                if (on) path += std::to_string(f.node) + " -> ";
            }
            fail(node_label(m, n) + " is its own ancestor (recursive node hierarchy: " + path + std::to_string(n) +
                 ")");
        }
        if (state[std::size_t(n)] == kDone) {
            fail(node_label(m, n) + " is reached twice (it has more than one parent or is listed twice as a root)");
        }
        state[std::size_t(n)] = kOnPath;
        const glm::dmat4 world = parent * local_transform(m, n);
        visit(n, world);
        stack.push_back({n, world, 0});
    };

    for (int r : roots) {
        enter(r, glm::dmat4(1.0));
        while (!stack.empty()) {
            Frame& top = stack.back();
            const auto& children = m.nodes[std::size_t(top.node)].children;
            if (top.next_child < children.size()) {
                const int c = children[top.next_child++];
                const glm::dmat4 world = top.world;  // `top` may move when the stack grows
                enter(c, world);
            } else {
                state[std::size_t(top.node)] = kDone;
                stack.pop_back();
            }
        }
    }

    if (m.scenes.empty()) {
        // Without a scene, a node unreachable from the parentless nodes has an
        // ancestor chain that never ends: a cycle. Find it for the message.
        std::vector<int> parent(nn, -1);
        for (std::size_t i = 0; i < nn; ++i)
            for (int c : m.nodes[i].children) parent[std::size_t(c)] = int(i);
        for (std::size_t i = 0; i < nn; ++i) {
            if (state[i] != kUnseen) continue;
            std::vector<bool> seen(nn, false);
            int n = int(i);
            while (!seen[std::size_t(n)]) {
                seen[std::size_t(n)] = true;
                n = parent[std::size_t(n)];
            }
            fail(node_label(m, n) + " is its own ancestor (recursive node hierarchy with no root)");
        }
    }
}

uint64_t saturating_add(uint64_t a, uint64_t b) {
    return a > std::numeric_limits<uint64_t>::max() - b ? std::numeric_limits<uint64_t>::max() : a + b;
}

// Elements of an accessor that can give data: all of them without a bufferView
// (zeros), else at most what the bufferView holds. The assembly refuses an
// accessor that claims more and stops there, so counting what it can hold
// keeps that message (out of bounds) for a file that is broken, not large.
uint64_t readable_elements(const tinygltf::Model& m, const tinygltf::Accessor& a) {
    if (a.bufferView < 0) return a.count;
    if (std::size_t(a.bufferView) >= m.bufferViews.size()) return 0;
    const tinygltf::BufferView& v = m.bufferViews[std::size_t(a.bufferView)];
    const int ncomp = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type));
    const uint64_t elem = uint64_t(std::max(component_size(a.componentType), 0)) * uint64_t(std::max(ncomp, 0));
    if (elem == 0 || a.byteOffset > v.byteLength || v.byteLength - a.byteOffset < elem) return 0;
    const uint64_t stride = std::max<uint64_t>(v.byteStride, elem);
    return std::min<uint64_t>(a.count, (v.byteLength - a.byteOffset - elem) / stride + 1);
}

// Triangles a primitive will give, from its accessor counts alone (nothing is
// read). Broken references count 0: the assembly reports them by name.
uint64_t primitive_triangles(const tinygltf::Model& m, const tinygltf::Primitive& p) {
    if (p.mode < TINYGLTF_MODE_TRIANGLES || p.mode > TINYGLTF_MODE_TRIANGLE_FAN) return 0;
    auto pos = p.attributes.find("POSITION");
    if (pos == p.attributes.end()) return 0;
    const int ref = p.indices >= 0 ? p.indices : pos->second;
    if (ref < 0 || std::size_t(ref) >= m.accessors.size()) return 0;
    const uint64_t k = readable_elements(m, m.accessors[std::size_t(ref)]);
    if (p.mode == TINYGLTF_MODE_TRIANGLES) return k / 3;
    return k >= 3 ? k - 2 : 0;
}

// What the file expands to, counted before anything is expanded: every
// instance of every mesh, so that a small file cannot demand gigabytes
// (an accessor without a bufferView reads as zeros and may claim any count;
// one mesh may be instanced by thousands of nodes).
void check_expansion(const tinygltf::Model& m, const std::vector<int>& roots, const LoadOptions& options) {
    std::vector<uint64_t> mesh_triangles(m.meshes.size(), 0);
    for (std::size_t i = 0; i < m.meshes.size(); ++i)
        for (const auto& p : m.meshes[i].primitives)
            mesh_triangles[i] = saturating_add(mesh_triangles[i], primitive_triangles(m, p));
    uint64_t triangles = 0, primitives = 0;
    traverse(m, roots, [&](int n, const glm::dmat4&) {
        const int mesh = m.nodes[std::size_t(n)].mesh;
        if (mesh < 0 || std::size_t(mesh) >= m.meshes.size()) return;
        triangles = saturating_add(triangles, mesh_triangles[std::size_t(mesh)]);
        primitives = saturating_add(primitives, m.meshes[std::size_t(mesh)].primitives.size());
    });
    auto text = [](uint64_t v) {
        return v == std::numeric_limits<uint64_t>::max() ? std::string("more than 2^64-1") : std::to_string(v);
    };
    if (triangles > options.max_triangles) {
        fail("expands to " + text(triangles) + " triangles (every mesh instance counted), more than the limit of " +
             std::to_string(options.max_triangles) + " (" + options.max_triangles_name + "): refused before loading");
    }
    // Each primitive instance costs work even when empty: the same bound.
    if (primitives > options.max_triangles) {
        fail("has " + text(primitives) + " primitive instances (every mesh instance counted), more than the limit of " +
             std::to_string(options.max_triangles) + " (" + options.max_triangles_name + "): refused before loading");
    }
}

void walk(const tinygltf::Model& m, Scene& out, std::vector<std::string>* warnings, const LoadOptions& options,
          std::vector<gltf::VertexOrigin>* origins = nullptr) {
    const std::vector<int> roots = scene_roots(m, warnings);
    check_expansion(m, roots, options);
    Assembler assemble(m, out, warnings, origins);
    traverse(m, roots, [&](int n, const glm::dmat4& world) { assemble.node(n, world); });
    assemble.summarise();
    if (out.indices.empty()) {
        fail("no triangles" + (assemble.skipped() ? " (" + std::to_string(assemble.skipped()) +
                                                        " non-triangle or position-less primitives skipped)"
                                                  : std::string()));
    }
}

std::string trim(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    for (auto& ch : s)
        if (ch == '\n') ch = ';';
    return s;
}

Scene load_impl(const unsigned char* data, std::size_t size, const std::string& name,
                const std::optional<fs::path>& base_dir, std::vector<std::string>* warnings, const LoadOptions& options,
                gltf::LoadedModel* keep = nullptr) {
    const RawInput in = split_input(data, size);
    const PreScan ps = prescan(in, base_dir);

    FsContext ctx;
    for (const auto& b : ps.external_buffers) ctx.allowed[b.key] = {b.real, b.byte_length};
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(&no_image_loader, nullptr);
    loader.SetFsCallbacks({&fs_file_exists, &fs_expand_file_path, &fs_read_whole_file, &fs_write_whole_file, &ctx});

    tinygltf::Model model;
    std::string err, warn;
    const std::string dir = base_dir ? base_dir->string() : std::string();
    bool ok = false;
    if (in.binary) {
        ok = loader.LoadBinaryFromMemory(&model, &err, &warn, data, static_cast<unsigned int>(size), dir);
    } else {
        ok =
            loader.LoadASCIIFromString(&model, &err, &warn, in.json_text, static_cast<unsigned int>(in.json_size), dir);
    }
    // tinygltf's warnings are only about images it did not load: by design.
    if (!ok) {
        if (!ctx.read_error.empty()) fail(ctx.read_error);
        // tinygltf fails some checks without a word (a field of the wrong type
        // it was not asked to report): never an empty reason.
        fail("malformed glTF: " +
             (trim(err).empty() ? std::string("tinygltf refused it without giving a reason") : printable(trim(err))));
    }

    // tinygltf drops primitives it cannot parse: that would shift the numbering.
    if (model.meshes.size() != ps.primitives_per_mesh.size()) fail("malformed glTF: meshes could not be parsed");
    for (std::size_t i = 0; i < model.meshes.size(); ++i) {
        if (model.meshes[i].primitives.size() != ps.primitives_per_mesh[i]) {
            fail("malformed glTF: mesh " + std::to_string(i) + " has primitives tinygltf could not parse (" +
                 printable(trim(err)) + ")");
        }
    }
    if (warnings) {
        for (const auto& e : ps.extensions_used) {
            if (e == "KHR_draco_mesh_compression" || e == "EXT_meshopt_compression") {
                warnings->push_back("extension " + e + " used but not required: uncompressed fallback data read");
            }
        }
    }

    Scene scene;
    scene.name = name;
    walk(model, scene, warnings, options, keep ? &keep->origins : nullptr);
    if (keep) keep->model = std::make_shared<tinygltf::Model>(std::move(model));
    return scene;
}

// Runs `load`, its failures named after `source` (the path or the name given).
template <class Load>
auto naming_failures(const std::string& source, Load&& load) {
    try {
        return load();
    } catch (const Problem& p) {
        throw SceneError(source + ": " + p.what);
    } catch (const std::bad_alloc&) {
        throw SceneError(source + ": out of memory while loading");
    } catch (const std::out_of_range& e) {
        // A container's range check in tinygltf on data the pre-scan did not
        // foresee: the file is bad input (exit 2, by name), not a failed build.
        throw SceneError(source + ": malformed glTF: an index out of range while parsing (" + printable(e.what()) +
                         ")");
    }
}

// The file at `path`, read and loaded; `keep` as load_impl's.
Scene load_file(const std::string& path, std::vector<std::string>* warnings, const LoadOptions& options,
                gltf::LoadedModel* keep) {
    std::error_code ec;
    const fs::file_type type = fs::status(path, ec).type();
    if (type == fs::file_type::not_found) fail("file not found");
    if (type == fs::file_type::directory) fail("is a directory, not a glTF file");
    // A FIFO would block the read until someone writes it, a device such as
    // /dev/zero never ends: only regular files are scenes.
    if (type == fs::file_type::none) fail("cannot read the file (" + ec.message() + ")");
    if (type != fs::file_type::regular)
        fail(std::string("is ") + file_kind(type) + ", not a glTF file: scenes are read from regular files only");
    std::vector<unsigned char> bytes;
    if (!read_file(path, bytes)) fail("cannot read the file");
    const fs::path dir = fs::absolute(fs::path(path)).lexically_normal().parent_path();
    return load_impl(bytes.data(), bytes.size(), fs::path(path).filename().string(), dir, warnings, options, keep);
}

}  // namespace

std::size_t json_depth_over(const char* text, std::size_t size, std::size_t limit) {
    std::size_t depth = 0;
    bool in_string = false;
    for (std::size_t i = 0; i < size; ++i) {
        const char c = text[i];
        if (in_string) {
            if (c == '\\')
                ++i;
            else if (c == '"')
                in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            if (++depth > limit) return depth;
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
    return 0;
}

Scene load_gltf(const std::string& path, std::vector<std::string>* warnings, const LoadOptions& options) {
    return naming_failures(path, [&] { return load_file(path, warnings, options, nullptr); });
}

Scene load_gltf_from_memory(const void* data, std::size_t size, const std::string& name,
                            std::vector<std::string>* warnings, const LoadOptions& options) {
    return naming_failures(name, [&] {
        return load_impl(static_cast<const unsigned char*>(data), size, name, std::nullopt, warnings, options);
    });
}

namespace gltf {

LoadedModel load_model(const std::string& path, std::vector<std::string>* warnings, const LoadOptions& options) {
    LoadedModel out;
    out.scene = naming_failures(path, [&] { return load_file(path, warnings, options, &out); });
    return out;
}

LoadedModel load_model_from_memory(const void* data, std::size_t size, const std::string& name,
                                   std::vector<std::string>* warnings, const LoadOptions& options) {
    LoadedModel out;
    out.scene = naming_failures(name, [&] {
        return load_impl(static_cast<const unsigned char*>(data), size, name, std::nullopt, warnings, options, &out);
    });
    return out;
}

std::vector<double> read_accessor(const tinygltf::Model& m, int index, int components, const std::string& what,
                                  bool normalized) {
    if (index < 0 || std::size_t(index) >= m.accessors.size())
        fail(what + ": accessor " + std::to_string(index) + " does not exist");
    const AccessorReader r(m, index, components, what, normalized);
    std::vector<double> out;
    out.reserve(r.count() * std::size_t(components));
    for (std::size_t i = 0; i < r.count(); ++i)
        for (int c = 0; c < components; ++c) out.push_back(r.get(i, c));
    return out;
}

const char* component_type_name(int type) { return component_name(type); }

std::string node_name(const tinygltf::Model& m, int node) { return node_label(m, node); }

}  // namespace gltf

}  // namespace bvh::scenes
