// The temporary files of this process's outputs, so that SIGTERM, SIGINT or
// SIGHUP (a killed run, a closed terminal) removes them instead of leaving `*.tmp*` files behind.
// The handler may only call async-signal-safe functions, so the paths live in
// fixed slots of plain characters and the handler does no more than unlink()
// them and re-raise the signal with its default action (the exit status still
// says which signal ended the run).
#pragma once

#include <string>

namespace bvh::process {

// Installs the handler for SIGTERM, SIGINT and SIGHUP (once; later calls do nothing).
void remove_temps_on_signals();

// Registers a temporary path; returns its slot. Throws std::runtime_error naming
// the path when it is too long or every slot is taken (more outputs at once than
// a run ever opens).
int register_temp(const std::string& path);
void unregister_temp(int slot);  // the file was renamed or removed

}  // namespace bvh::process
