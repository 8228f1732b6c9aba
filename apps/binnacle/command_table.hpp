// The commands of the binnacle program, and which of them this executable carries.
//
// Binnacle is two executables built from the same command files (docs/architecture.md, "The program"):
//   binnacle       every command but `card` and `serve`; it does not link cairo (and X11, fontconfig …) or
//                  cpp-httplib (and OpenSSL, brotli), so it starts in a few milliseconds (docs/performance.md);
//   binnacle-full  every command. `binnacle card …`, `binnacle serve …` and the top-level help are run by
//                  exec'ing it with the same arguments (exec_full_program), so the user sees one program.
#pragma once

#include <span>

#include "cli_common.hpp"

namespace binnacle::cli {

struct Command {
    const char* name;
    /// Adds the command's options to the app and returns what to run; nullptr: this executable does not
    /// carry the command, and exec_full_program() runs it.
    Runner (*add)(CLI::App& app);
};

/// Every command, in the order of `binnacle --help` (command_table.cpp).
std::span<const Command> command_table();

/// True in binnacle-full, which carries every command.
bool is_full_program();

/// Replaces this process by binnacle-full with the same arguments (argv[0] kept), found beside this
/// executable or in the install's libexec directory; BINNACLE_PROGRAM is set to this executable, so that
/// the workbench's children run the quick one. Returns only on failure, with the exit status to use.
int exec_full_program(char** argv);

/// The install's directory of binnacle-full (<prefix>/libexec/binnacle).
const char* full_program_install_dir();

}  // namespace binnacle::cli
