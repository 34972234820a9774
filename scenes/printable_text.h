// Text taken from a scene or configuration file or from the command line
// (node names, URIs, extension names, the glTF parser's messages, keys,
// animation names) made safe, and short enough, to print on one terminal line.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace bvh::scenes {

// Escapes what a terminal would act on instead of showing: ASCII control
// characters (\n, \t, \r and \\ by name, others as \xNN), DEL, the C1 controls
// U+0080..U+009F (8-bit CSI and friends) and bytes that are not valid UTF-8
// (as \xNN). A backslash itself becomes "\\" so the escaping cannot be forged.
// Valid UTF-8 outside the controls is kept, so non-English names stay readable.
// A text longer than `max_bytes` is cut there (at a character boundary) and
// ends in "... (N bytes in all)": a message never carries a whole 1 MB name.
constexpr std::size_t kPrintableBytes = 200;
std::string printable(std::string_view text, std::size_t max_bytes = kPrintableBytes);

// What a path that is not a regular file is, for a message that refuses it
// ("a FIFO", "a device", ...): the scene loader's and the output files' one wording.
const char* file_kind(std::filesystem::file_type t);

}  // namespace bvh::scenes
