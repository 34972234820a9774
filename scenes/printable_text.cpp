#include "scenes/printable_text.h"

#include <cstdint>
#include <string>

namespace bvh::scenes {

namespace {

void append_hex(std::string& out, unsigned char byte) {
    static const char* digits = "0123456789abcdef";
    out += "\\x";
    out += digits[byte >> 4];
    out += digits[byte & 15];
}

// Length of the valid UTF-8 sequence starting at text[i] (2..4), 0 if none.
// Overlong forms and surrogates are invalid (RFC 3629).
std::size_t utf8_length(std::string_view text, std::size_t i, uint32_t& code) {
    const auto b0 = static_cast<unsigned char>(text[i]);
    std::size_t n = 0;
    uint32_t min = 0;
    if (b0 >= 0xC2 && b0 <= 0xDF)
        n = 2, code = b0 & 0x1Fu, min = 0x80;
    else if (b0 >= 0xE0 && b0 <= 0xEF)
        n = 3, code = b0 & 0x0Fu, min = 0x800;
    else if (b0 >= 0xF0 && b0 <= 0xF4)
        n = 4, code = b0 & 0x07u, min = 0x10000;
    else
        return 0;
    if (i + n > text.size()) return 0;
    for (std::size_t k = 1; k < n; ++k) {
        const auto b = static_cast<unsigned char>(text[i + k]);
        if ((b & 0xC0) != 0x80) return 0;
        code = code << 6 | (b & 0x3Fu);
    }
    if (code < min || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return 0;
    return n;
}

}  // namespace

std::string printable(std::string_view text, std::size_t max_bytes) {
    if (text.size() > max_bytes) {
        std::size_t cut = max_bytes;  // not inside a UTF-8 sequence
        for (int k = 0; k < 3 && cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80; ++k) --cut;
        return printable(text.substr(0, cut), max_bytes) + "... (" + std::to_string(text.size()) + " bytes in all)";
    }
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size();) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c >= 0x20 && c < 0x7F) {
            if (c == '\\') out += '\\';
            out += char(c);
            ++i;
        } else if (c == '\n') {
            out += "\\n", ++i;
        } else if (c == '\t') {
            out += "\\t", ++i;
        } else if (c == '\r') {
            out += "\\r", ++i;
        } else if (c < 0x80) {  // other C0 controls and DEL
            append_hex(out, c), ++i;
        } else {
            uint32_t code = 0;
            const std::size_t n = utf8_length(text, i, code);
            if (n == 0 || (code >= 0x80 && code <= 0x9F)) {
                // Invalid byte, or a C1 control: escape the bytes one by one.
                const std::size_t bytes = n == 0 ? 1 : n;
                for (std::size_t k = 0; k < bytes; ++k) append_hex(out, static_cast<unsigned char>(text[i + k]));
                i += bytes;
            } else {
                out.append(text.substr(i, n));
                i += n;
            }
        }
    }
    return out;
}

const char* file_kind(std::filesystem::file_type t) {
    using std::filesystem::file_type;
    switch (t) {
        case file_type::directory: return "a directory";
        case file_type::fifo: return "a FIFO";
        case file_type::character:
        case file_type::block: return "a device";
        case file_type::socket: return "a socket";
        default: return "of an unknown type";
    }
}

}  // namespace bvh::scenes
