// A fidelity level's outcome as bytes, so that a level run in a child process
// (process/child_process.h) comes back to the parent whole: its exit code and
// message if it failed, else its HwReport and the tree it built. The format is
// private to one binary (host byte order, no version): both ends are the same
// bvhsim.
#pragma once

#include "core/bvh.h"
#include "results/hw_results.h"

#include <string>

namespace bvh::process {

struct LevelOutcome {
    int exit_code = 0;   // 0, or the command's exit code for `error`
    std::string error;   // what failed, as the command prints it
    hw::HwResult build;  // when exit_code is 0
};

std::string encode_level(const LevelOutcome& outcome);
// Throws std::runtime_error for bytes that are not a whole outcome.
LevelOutcome decode_level(const std::string& bytes);

}  // namespace bvh::process
