// binnacle: the command-line tool. Exit 0 success, 1 failure, 2 bad input (one line on stderr naming the
// input, line, field and reason).
#include <algorithm>
#include <exception>
#include <string_view>
#include <iostream>
#include <functional>
#include <utility>
#include <vector>

#include "binnacle/core/error.hpp"
#include "binnacle/core/text.hpp"
#include "build_commit.hpp"
#include "command_table.hpp"
#include "commands.hpp"

int main(int argc, char** argv) {
    using namespace binnacle::cli;
    // `binnacle --version` alone is answered before any CLI11 object is made (a seventh of its start-up
    // instructions: docs/performance.md); the text is the one set_version_flag() prints below.
    const std::string version_text = binnacle::cli::version_text();
    if (argc == 2 && std::string_view(argv[1]) == "--version") {
        std::cout << version_text << std::endl;
        return std::cout ? exit_ok : exit_failure;
    }
    CLI::App app;
    describe_program(app, version_text);
    // Each command adds itself to the app; the one the user named runs (command_table.cpp). Building a
    // command's options costs start-up time (CLI11 makes every option, validator and help text), so only
    // the command named by the first argument is built in full; the others are added as bare names, so
    // that the parse sees the same set of commands. `--version` builds none; anything else (--help, a
    // typo, nothing) builds every command, as the top-level help lists them all. A command this
    // executable does not carry, and the full listing, are left to binnacle-full (command_table.hpp).
    const auto table = command_table();
    const std::string_view named = argc > 1 ? std::string_view(argv[1]) : std::string_view();
    const auto found = std::find_if(table.begin(), table.end(), [&](const Command& c) { return named == c.name; });
    const Command* chosen = found == table.end() ? nullptr : &*found;
    const bool build_all = chosen == nullptr && named != "--version";
    if (!is_full_program() && (build_all || (chosen && chosen->add == nullptr))) return exec_full_program(argv);
    std::vector<std::pair<CLI::App*, Runner>> commands;
    for (const Command& c : table) {
        if (build_all || &c == chosen) {
            Runner run = c.add(app);
            commands.emplace_back(app.get_subcommands(std::function<bool(CLI::App*)>{}).back(), std::move(run));
        } else {
            app.add_subcommand(c.name);
        }
    }
    clear_inherited_examples(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        // One line, like every other bad input; CLI11 quotes the argument as given, so it is escaped.
        std::cerr << "binnacle: " << binnacle::quote_input(e.what()) << " (see binnacle --help)\n";
        return exit_bad_input;
    }
    try {
        for (const auto& [sub, run] : commands)
            if (sub->parsed()) return run();
        return exit_failure;
    } catch (const binnacle::InputError& e) {
        std::cerr << "binnacle: " << e.what() << '\n';  // escaped by InputError itself
        return exit_bad_input;
    } catch (const binnacle::DomainError& e) {
        std::cerr << "binnacle: " << binnacle::quote_input(e.what()) << '\n';
        return exit_bad_input;
    } catch (const std::exception& e) {
        // Any other message may quote a file name or a system's text: escaped like input.
        std::cerr << "binnacle: " << binnacle::quote_input(e.what()) << '\n';
        return exit_failure;
    }
}
