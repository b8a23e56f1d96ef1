// chrono_smc_driver: runs Chrono's SMC contact code on the two-body validation tests of
// Sunday et al. (2020) and writes one CSV file per test and backend.
//
//   chrono_smc_driver <test> <output folder>
//
// <test> is t2 .. t7 or "all". The folder must exist; existing files of the same name are
// overwritten.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

#include "tests.h"

namespace {

struct Entry {
    const char* name;
    void (*run)(const std::string&);
    const char* what;
};

const Entry kTests[] = {
    {"t2", smc_driver::run_test2_cohesion, "cohesion: a sphere held under a plate by constant adhesion"},
    {"t3", smc_driver::run_test3_normal_impact, "head-on impact of two spheres, restitution swept"},
    {"t4", smc_driver::run_test4_oblique_impact, "oblique impact of a sphere on a plate"},
    {"t5", smc_driver::run_test5_sliding, "a box (or a non-rotating sphere) sliding to rest"},
    {"t6", smc_driver::run_test6_rolling, "a sphere sliding, then rolling against rolling friction"},
    {"t7", smc_driver::run_test7_spinning, "a sphere spinning on a plate against spinning friction"},
};

void usage(const char* argv0) {
    std::fprintf(stderr, "usage: %s <test> <output folder>\n  <test>: all", argv0);
    for (const auto& t : kTests)
        std::fprintf(stderr, ", %s", t.name);
    std::fprintf(stderr, "\n");
    for (const auto& t : kTests)
        std::fprintf(stderr, "  %s  %s\n", t.name, t.what);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        usage(argv[0]);
        return 2;
    }
    const std::string which = argv[1];
    const std::string dir = argv[2];

    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) {
        std::fprintf(stderr, "%s: not a folder: %s\n", argv[0], dir.c_str());
        return 2;
    }

    bool found = false;
    try {
        for (const auto& t : kTests) {
            if (which == "all" || which == t.name) {
                found = true;
                t.run(dir);
            }
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: %s\n", argv[0], e.what());
        return 1;
    }
    if (!found) {
        std::fprintf(stderr, "%s: unknown test '%s'\n", argv[0], which.c_str());
        usage(argv[0]);
        return 2;
    }
    return 0;
}
