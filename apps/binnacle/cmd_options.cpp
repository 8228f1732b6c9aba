// binnacle options: every option of every command, read from the definitions that parse the command line
// (option_table.hpp) -- for scripts, shell completion and the man pages, and what the workbench offers.
#include <filesystem>

#include <fmt/format.h>

#include "binnacle/sea/geomagnetism.hpp"
#include "binnacle/system/atomic_file.hpp"
#include "binnacle/version.hpp"
#include "command_table.hpp"
#include "commands.hpp"
#include "completion.hpp"
#include "man_pages.hpp"
#include "option_table.hpp"

namespace binnacle::cli {

namespace {
struct OptionsOptions {
    std::vector<std::string> command;
    bool json = false;
    std::string output, man_dir, completion;
};

std::string option_line(const OptionInfo& o) {
    std::string head = o.name;
    if (!o.flag && !o.positional) head += " " + (o.type.empty() ? std::string("VALUE") : o.type);
    if (o.required) head += " (required)";
    if (o.repeatable) head += " (repeatable)";
    return fmt::format("  {:<34} {}\n", head, o.description);
}
}  // namespace

Runner add_options(CLI::App& app) {
    auto o = std::make_shared<OptionsOptions>();
    CLI::App* cmd = app.add_subcommand(
        "options", "every option of every command, for scripts, shell completion and man pages");
    cmd->add_option("COMMAND", o->command, "the command's words, e.g. observe sun (default: every command)");
    cmd->add_flag("--json", o->json,
                  "print a JSON array of {command, description, subcommands, options: [{name, long, short, "
                  "positional, flag, required, repeatable, type, default, names_file, description}], examples}");
    CLI::Option* output =
        cmd->add_option("-o,--output", o->output, "write to this file (atomically) instead of standard output")
            ->check(names_file());
    cmd->add_option("--man", o->man_dir,
                    "write the man pages into this directory (made if missing), each file atomically: binnacle.1 "
                    "and one per command (binnacle-observe-sun.1), or only the named command's and its subcommands'")
        ->check(names_file())
        ->excludes("--json")
        ->excludes(output);
    cmd->add_option("--completion", o->completion, "print the shell completion script for this shell")
        ->check(CLI::IsMember({"bash", "zsh"}))
        ->excludes("--json")
        ->excludes("--man");
    describe(*cmd,
             "  binnacle options table                 # the options of binnacle table\n"
             "  binnacle options observe sun --json    # one command's options as JSON\n"
             "  binnacle options --json > options.json # every command\n"
             "  binnacle options --man man/man1        # the man pages: binnacle.1, binnacle-table.1 ...\n"
             "  binnacle options --completion bash > binnacle.bash  # then: source binnacle.bash\n");
    return [o]() {
        const std::vector<CommandInfo> every_command = program_option_table();
        std::vector<CommandInfo> table = every_command;
        if (!o->command.empty()) {
            std::string path;
            for (const auto& w : o->command) path += (path.empty() ? "" : " ") + w;
            const CommandInfo* c = find_command(table, path);
            if (c == nullptr)
                throw InputError(fmt::format("no such command: binnacle {} (binnacle --help lists them)", path),
                                 "COMMAND");
            // A group ("observe") gives itself and its subcommands.
            std::vector<CommandInfo> chosen;
            for (const CommandInfo& x : table)
                if (x.path == path || x.path.rfind(path + " ", 0) == 0) chosen.push_back(x);
            table = std::move(chosen);
        }
        if (!o->man_dir.empty()) {
            const ManSettings settings{binnacle::version_string, GeomagneticModel::installed_data_dir(),
                                       full_program_install_dir()};
            std::vector<ManPage> pages = man_pages(program_info(), table, settings);
            if (!o->command.empty()) pages.erase(pages.begin());  // binnacle.1 only with every command
            std::error_code ec;
            std::filesystem::create_directories(o->man_dir, ec);
            if (ec) throw InputError(fmt::format("cannot make the directory: {}", ec.message()), o->man_dir);
            for (const ManPage& page : pages)
                binnacle::system::write_file_atomically((std::filesystem::path(o->man_dir) / (page.name + ".1")).string(),
                                                        page.roff);
            return exit_ok;
        }
        std::string text;
        if (!o->completion.empty()) {
            text = o->completion == "bash" ? bash_completion(every_command, program_info())
                                            : zsh_completion(every_command, program_info());
        } else if (o->json) {
            text = option_table_json(table).dump(2) + "\n";
        } else {
            for (const CommandInfo& c : table) {
                if (c.has_subcommands && c.options.empty()) continue;
                text += fmt::format("binnacle {}: {}\n", c.path, c.description);
                for (const OptionInfo& x : c.options) text += option_line(x);
                text += "\n";
            }
        }
        write_output(o->output, text);
        return exit_ok;
    };
}

}  // namespace binnacle::cli
