// The option table: every command of the program and every option of each, read from the same CLI11
// definitions that parse the command line and print --help (each command's add_<command>() in its
// cmd_*.cpp). It is the one description of the options: `binnacle options` prints it, the workbench API
// offers a command's options from it (workbench_api.cpp), and tests/golden/walk-options checks that every
// option of every command changes some output when it is left out.
#pragma once

#include <string>
#include <vector>

#include "cli_common.hpp"

namespace binnacle::cli {

/// One option (or positional argument) of a command, as CLI11 holds it.
struct OptionInfo {
    std::string name;                      ///< "--step", "-o,--output" as declared; "INPUT" for a positional
    std::vector<std::string> long_names;   ///< without the dashes: {"step"}
    std::vector<std::string> short_names;  ///< without the dash: {"o"}
    bool positional = false;
    bool flag = false;      ///< takes no value (--json)
    bool required = false;
    bool repeatable = false;  ///< may be given more than once, each time adding a value
    std::string type;         ///< CLI11's type text: "FLOAT", "TEXT", "INT:{compass,magnetic}" …
    std::string default_value;  ///< as --help shows it ("" when none is shown)
    std::string description;
    bool names_file = false;  ///< its value names a file or directory on this machine (names_file())
};

/// One command: "table", "observe sun", "vessel add" (its words separated by one space).
struct CommandInfo {
    std::string path;
    std::string description;
    std::vector<OptionInfo> options;  ///< in the order of --help; --help itself left out
    bool has_subcommands = false;     ///< a group such as "observe": its options are its subcommands'
    /// The footer of its --help after "Examples:" (describe()): the example lines exactly as --help prints
    /// them, newline-terminated; a command without describe() of its own has its parent's at the time it
    /// was added, as --help shows. Empty when --help shows none.
    std::string examples;
};

/// Every command of `program` (an App to which every command of command_table() has been added), depth
/// first in the order of `binnacle --help`.
std::vector<CommandInfo> option_table(CLI::App& program);

/// The values of an enumerated option from its type text (OptionInfo::type, CLI11's "TEXT:{compass,magnetic}"
/// of a CLI::IsMember check): {"compass", "magnetic"}; empty for any other type.
inline std::vector<std::string> enumerated_values(const std::string& type) {
    std::vector<std::string> values;
    const auto open = type.find(":{");
    const auto close = type.rfind('}');
    if (open == std::string::npos || close == std::string::npos || close < open) return values;
    std::string current;
    for (char c : type.substr(open + 2, close - open - 2)) {
        if (c == ',') {
            values.push_back(current), current.clear();
        } else {
            current += c;
        }
    }
    values.push_back(current);
    return values;
}

/// The command whose words are `path` ("observe sun"), or nullptr.
const CommandInfo* find_command(const std::vector<CommandInfo>& table, const std::string& path);

/// The option table as JSON: an array of {"command", "description", "options": [{"name", "long",
/// "short", "positional", "flag", "required", "repeatable", "type", "default", "names_file", "description"}],
/// "examples"}.
nlohmann::ordered_json option_table_json(const std::vector<CommandInfo>& table);

/// A program with every command of command_table() added (as main.cpp builds it: describe_program()), and
/// the option table read from it.
std::vector<CommandInfo> program_option_table();

/// The program itself as a CommandInfo with an empty path: the description, the examples and the options
/// of `binnacle --help` (--version; --help left out, as for every command).
CommandInfo program_info();

}  // namespace binnacle::cli
