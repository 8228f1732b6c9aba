// The subcommands of the binnacle CLI. Each adds itself to the app and returns what to run.
#pragma once

#include "binnacle/error.hpp"
#include "cli_common.hpp"

namespace binnacle::cli {

Runner add_simulate(CLI::App& app);
Runner add_analyze(CLI::App& app);
Runner add_table(CLI::App& app);
Runner add_convert(CLI::App& app);
Runner add_actualize(CLI::App& app);
Runner add_accuracy(CLI::App& app);
Runner add_study(CLI::App& app);

}  // namespace binnacle::cli
