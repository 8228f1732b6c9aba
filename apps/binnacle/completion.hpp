// Shell completion for binnacle, written from the option table (option_table.hpp), so that it offers
// exactly the commands and options the program parses: `binnacle options --completion bash|zsh`.
#pragma once

#include <string>
#include <vector>

#include "option_table.hpp"

namespace binnacle::cli {

/// The bash completion script (installed as <datadir>/bash-completion/completions/binnacle). It completes
/// the commands and subcommands, the options of the command being typed, the values of enumerated
/// options (CLI11's "TEXT:{compass,magnetic}"), file names for options that name files and for input
/// files, and vessel names for --vessel and VESSEL from `binnacle vessel list --json` (with the --db
/// already on the line). It needs bash only, not the bash-completion package, and runs under zsh's
/// bashcompinit too.
std::string bash_completion(const std::vector<CommandInfo>& table, const CommandInfo& program);

/// The zsh completion (<datadir>/zsh/vendor-completions/_binnacle): the bash script under zsh's
/// bashcompinit.
std::string zsh_completion(const std::vector<CommandInfo>& table, const CommandInfo& program);

}  // namespace binnacle::cli
