// The command table (command_table.hpp). Compiled into both executables: with BINNACLE_FULL_PROGRAM
// defined for binnacle-full, which carries every command; without it for binnacle, which leaves card and
// serve (and so cairo and cpp-httplib) to binnacle-full.
#include "command_table.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <system_error>

#include "commands.hpp"

#ifndef BINNACLE_LIBEXEC_DIR
#error "BINNACLE_LIBEXEC_DIR (where binnacle-full is installed) must be defined by the build"
#endif

#ifdef BINNACLE_FULL_PROGRAM
#define BINNACLE_HEAVY(add) add
#else
#define BINNACLE_HEAVY(add) nullptr
#endif

namespace binnacle::cli {

namespace {
constexpr Command commands[] = {
    {"simulate", add_simulate},   {"analyze", add_analyze},     {"table", add_table},     {"convert", add_convert},
    {"actualize", add_actualize}, {"accuracy", add_accuracy},   {"study", add_study},     {"vessel", add_vessel},
    {"compass", add_compass_cmd}, {"swing", add_swing},         {"history", add_history}, {"export", add_export},
    {"import", add_import},       {"status", add_status},       {"field", add_field},     {"sun", add_sun},
    {"observe", add_observe},     {"latitude", add_latitude},   {"adjust", add_adjust},   {"correct", add_correct},
    {"nmea", add_nmea},           {"plot", add_plot},
    {"card", BINNACLE_HEAVY(add_card)},  // cairo, fontconfig (and X11 through cairo)
    {"serve", BINNACLE_HEAVY(add_serve)},  // cpp-httplib (and OpenSSL, brotli)
    {"options", BINNACLE_HEAVY(add_options)},  // reads every command, card and serve among them
};
}  // namespace

std::span<const Command> command_table() { return commands; }

bool is_full_program() {
#ifdef BINNACLE_FULL_PROGRAM
    return true;
#else
    return false;
#endif
}

const char* full_program_install_dir() { return BINNACLE_LIBEXEC_DIR; }

int exec_full_program(char** argv) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    // Beside it (the build tree), then <prefix>/libexec/binnacle of the tree it is installed in (the
    // package's /usr, or an install moved or unpacked as a whole), then where the build said it would be.
    fs::path full = self.parent_path() / "binnacle-full";
    if (ec || !fs::exists(full, ec)) full = self.parent_path().parent_path() / "libexec" / "binnacle" / "binnacle-full";
    if (ec || !fs::exists(full, ec)) full = fs::path(full_program_install_dir()) / "binnacle-full";
    if (!self.empty()) ::setenv("BINNACLE_PROGRAM", self.c_str(), 1);
    ::execv(full.c_str(), argv);
    std::cerr << "binnacle: cannot run " << full.string() << " (which carries this command): " << std::strerror(errno)
              << '\n';
    return exit_failure;
}

}  // namespace binnacle::cli
