// bvhsim: build a BVH for a scene and report it. The command line is
// cli/options.h, the run cli/run_pipeline.h, the exit codes cli/failure.h.
#include "cli/failure.h"
#include "cli/options.h"
#include "cli/run_pipeline.h"
#include "process/temp_registry.h"

#include <CLI/CLI.hpp>

#include <systemc>  // declares sc_main with C linkage

#include <cstdlib>
#include <iostream>

// libsystemc.so brings a main() that calls sc_main(); bvhsim has its own main()
// (each simulation elaborates a fresh context), so sc_main only satisfies the link.
int sc_main(int, char**) { return 0; }

using namespace bvh;
using namespace bvh::cli;

int main(int argc, char** argv) {
    setenv("SC_COPYRIGHT_MESSAGE", "DISABLE", 0);  // no SystemC banner on stderr
    process::remove_temps_on_signals();            // a killed run leaves no *.tmp* output behind
    Options o;
    if (const auto rc = read_config_file(argc, argv, o)) return *rc;
    CLI::App app{"bvhsim: binned-SAH BVH builder model (Doyle, Fowler, Manzke 2013)"};
    add_options(app, o);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 1;
    }
    if (const auto rc = check_options(app, o)) return *rc;
    if (o.print_config) {
        std::cout << config::to_json(o.cfg).dump(2) << '\n';
        return 0;
    }
    if (o.print_parameters) {
        std::cout << config::parameters_json(o.cfg).dump(2) << '\n';
        return 0;
    }
    try {
        return run(o);
    } catch (const std::exception& e) {
        return fail(3, e.what());
    }
}
