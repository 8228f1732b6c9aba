// Shared pieces of the binnacle CLI: input, atomic output, the coefficient list, JSON helpers.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "binnacle/sea/bearing.hpp"
#include "binnacle/core/coefficient_list.hpp"
#include "binnacle/core/coefficients.hpp"
#include "binnacle/core/error.hpp"

namespace binnacle::cli {

/// Exit statuses: POSIX habit, documented in the README.
inline constexpr int exit_ok = 0;
inline constexpr int exit_failure = 1;
inline constexpr int exit_bad_input = 2;

/// What a subcommand runs once the command line is parsed. Returns the exit status.
using Runner = std::function<int()>;

/// Reads the whole input: a file name, or "-" for standard input. Refuses more than `max_bytes`.
/// Throws InputError naming the file when it cannot be read.
std::string read_input(const std::string& name, std::size_t max_bytes = 64u << 20);

/// The name used in messages: "stdin" for "-", else the name itself.
std::string display_name(const std::string& name);

/// Writes `text` to `path` ("-" or empty: standard output) atomically: to a temporary file in the same
/// directory, flushed, then renamed over the target, so a failure never leaves a half-written file.
void write_output(const std::string& path, const std::string& text);

/// Writes all of `text` to the open descriptor (again after EINTR). Throws std::runtime_error naming
/// `path` and the system's reason.
void write_fully(int fd, std::string_view text, const std::string& path);

/// True when the text looks like JSON (first non-blank character '{').
bool looks_like_json(const std::string& text);

nlohmann::ordered_json to_json(const CoefficientsDeg& c);

/// A number for JSON: the value, or null if it is not finite (never a NaN in output).
nlohmann::ordered_json number_or_null(double v);

/// Runs `f`; a DomainError (an unphysical ship or request) becomes an InputError naming `source`, the
/// input that described the ship.
template <class F>
auto blame(const std::string& source, F&& f) -> decltype(f()) {
    try {
        return f();
    } catch (const DomainError& e) {
        throw InputError(e.what(), source);
    }
}

/// Validators for floating-point options. CLI11's Range, PositiveNumber and NonNegativeNumber let "nan"
/// through (every comparison with NaN is false); these refuse NaN and infinity, then check the range.
CLI::Validator finite_range(double lo, double hi);
CLI::Validator finite_positive();
CLI::Validator finite_non_negative();

/// Marks an option whose value names a file or directory on this machine (--output, --record, --data-dir
/// …): `cmd->add_option("-o,--output", …)->check(names_file())`. It checks nothing and adds nothing to
/// --help; the option table reads it (OptionInfo::names_file), and the workbench API never takes such an
/// option from a request (the file would be the server's).
CLI::Validator names_file();
/// The name names_file() gives its validator.
inline constexpr const char* names_file_validator = "names_file";

/// Marks an option that takes one of `values`, which the library's parser of the option checks (and
/// names the option in its error): --help shows them as "TEXT:{pdf,svg,png}", as for CLI::IsMember, and the
/// option table reads them (enumerated_values()) for the man pages and the shell completion. It checks
/// nothing itself, so that the one check stays the library's.
CLI::Validator one_of(const std::vector<std::string>& values);

/// Today (UTC, 00:00) as a decimal year, NOAA's convention (binnacle::decimal_year_from_date): the default
/// date of the commands that use the WMM.
double today_decimal_year();

/// Runs `f`, the parser of one option's text: an InputError gets the option's name as its source (unless
/// it has one), and a DomainError becomes an InputError naming the option.
template <class F>
auto with_option(const std::string& option, F&& f) -> decltype(f()) {
    try {
        return f();
    } catch (const InputError& e) {
        throw e.with_context(option, 0, "");
    } catch (const DomainError& e) {
        throw InputError(e.what(), option);
    }
}

/// A position from one option's text "LAT,LON" ("54°21'N,18°39'E", "54.35,18.65"), or from its two parts;
/// the longitude reduced to [−180, 180). Throws InputError naming `option` and the field
/// ("latitude"/"longitude").
GeoPosition parse_position(const std::string& text, const std::string& option);
GeoPosition parse_position(const std::string& lat, const std::string& lon, const std::string& option);

/// True when a --variation text asks for the World Magnetic Model: "WMM" or "WMM2025", any case.
bool names_wmm(const std::string& text);

/// Adds the footer of --help: examples_heading, then `examples` (lines of "  binnacle …  # what it does").
/// The option table reads it back (CommandInfo::examples) for the man pages.
void describe(CLI::App& app, const std::string& examples);
inline constexpr const char* examples_heading = "\nExamples:\n";

/// The program itself (the top-level App): its description, --version (printing `version_text`), one
/// command required, and the examples of `binnacle --help`. main.cpp and the option table both use it.
void describe_program(CLI::App& app, const std::string& version_text);
/// After every command is added: a subcommand that gave no examples of its own shows none, rather than
/// the ones CLI11 copied from its parent when it was made (the program's, a group's).
void clear_inherited_examples(CLI::App& program);

}  // namespace binnacle::cli

namespace binnacle::cli {

/// The exact coefficients from `--coefficients A,B,C,D,E` (degrees) or from an input file: the JSON that
/// `binnacle analyze --json` prints, or a swing CSV (analysed on the spot). Exactly one must be given.
Coefficients load_coefficients(const std::string& list, const std::string& input);

}  // namespace binnacle::cli
