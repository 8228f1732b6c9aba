// The man pages of the program, written from the option table (option_table.hpp): binnacle(1) and one page
// per command and subcommand, named as git names its own (binnacle-observe(1), binnacle-observe-sun(1)).
// Every option, description and example is the very text --help prints, so the pages cannot disagree
// with it (tests/cli/test_man_pages.sh compares the rendered pages with --help).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "option_table.hpp"

namespace binnacle::cli {

/// What the pages say that is not in the option table: the version on every page's .TH line, and the
/// install's paths for binnacle(1)'s FILES.
struct ManSettings {
    std::string version;          ///< binnacle::version_string
    std::string data_dir;         ///< the installed WMM directory (GeomagneticModel::installed_data_dir())
    std::string full_program_dir; ///< where binnacle-full is installed (full_program_install_dir())
};

struct ManPage {
    std::string name;  ///< "binnacle-observe-sun": the file is name + ".1"
    std::string roff;  ///< the page in man(7) macros
};

/// Text as roff input: a backslash becomes \e, every '-' \- (an ASCII hyphen-minus, as typed on the
/// command line), every character outside ASCII the escape \[uXXXX] of its code point (so that groff needs
/// no preconv), and a line that starts with '.' or '\'' gets \& before it (not a request). Invalid UTF-8
/// becomes \[uFFFD].
std::string roff_text(std::string_view text);

/// The page's name for a command's words: "" → "binnacle", "observe sun" → "binnacle-observe-sun".
std::string man_page_name(const std::string& path);

/// binnacle(1) from `program` (program_info()), then one page per command of `table`, in its order.
std::vector<ManPage> man_pages(const CommandInfo& program, const std::vector<CommandInfo>& table,
                               const ManSettings& settings);

/// One command's page (`table` gives its subcommands and its group).
ManPage command_man_page(const CommandInfo& command, const std::vector<CommandInfo>& table,
                         const ManSettings& settings);

}  // namespace binnacle::cli
