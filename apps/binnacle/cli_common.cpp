#include "cli_common.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/calendar.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/core/json_input.hpp"
#include "binnacle/sea/geomagnetism.hpp"
#include "binnacle/system/atomic_file.hpp"

namespace binnacle::cli {

namespace {
/// The option's text as a finite double, or an error message.
std::string finite_value(const std::string& text, double& v) {
    const char* b = text.data();
    const char* e = b + text.size();
    while (b < e && *b == ' ') ++b;
    if (b < e && *b == '+') ++b;
    const auto [p, ec] = std::from_chars(b, e, v);
    if (ec != std::errc() || p != e) return "\"" + text + "\" is not a number";
    if (!std::isfinite(v)) return "\"" + text + "\" is not a finite number";
    return {};
}
}  // namespace

CLI::Validator finite_range(double lo, double hi) {
    return CLI::Validator(
        [lo, hi](std::string& text) -> std::string {
            double v = 0;
            if (std::string err = finite_value(text, v); !err.empty()) return err;
            if (v < lo || v > hi) return fmt::format("{} is outside {} … {}", text, lo, hi);
            return {};
        },
        fmt::format("in [{} - {}]", lo, hi), "finite_range");
}

CLI::Validator names_file() {
    return CLI::Validator([](std::string&) { return std::string(); }, "", names_file_validator);
}

CLI::Validator one_of(const std::vector<std::string>& values) {
    std::string description;
    for (const auto& v : values) description += (description.empty() ? "{" : ",") + v;
    return CLI::Validator([](std::string&) { return std::string(); }, description + "}", "one_of");
}

CLI::Validator finite_positive() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            double v = 0;
            if (std::string err = finite_value(text, v); !err.empty()) return err;
            if (!(v > 0)) return text + " is not positive";
            return {};
        },
        "POSITIVE", "finite_positive");
}

CLI::Validator finite_non_negative() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            double v = 0;
            if (std::string err = finite_value(text, v); !err.empty()) return err;
            if (v < 0) return text + " is negative";
            return {};
        },
        "NONNEGATIVE", "finite_non_negative");
}

double today_decimal_year() { return calendar::decimal_year(calendar::civil_from_days(calendar::today_utc())); }

GeoPosition parse_position(const std::string& lat, const std::string& lon, const std::string& option) {
    GeoPosition p;
    try {
        p.lat_deg = parse_latitude(lat);
    } catch (const InputError& e) {
        throw InputError(e.reason(), option, 0, "latitude");
    }
    try {
        p.lon_deg = wrap_180(parse_longitude(lon));
    } catch (const InputError& e) {
        throw InputError(e.reason(), option, 0, "longitude");
    }
    return p;
}

GeoPosition parse_position(const std::string& text, const std::string& option) {
    const auto comma = text.find(',');
    if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos)
        throw InputError(fmt::format("expected LAT,LON (e.g. \"54°21'N,18°39'E\" or 54.35,18.65), got \"{}\"",
                                     text.size() > 60 ? text.substr(0, 60) + "..." : text),
                         option);
    auto trimmed = [](std::string t) {
        const char* ws = " \t\r\n";
        const auto b = t.find_first_not_of(ws);
        return b == std::string::npos ? std::string() : t.substr(b, t.find_last_not_of(ws) - b + 1);
    };
    return parse_position(trimmed(text.substr(0, comma)), trimmed(text.substr(comma + 1)), option);
}

bool names_wmm(const std::string& text) {
    std::string t;
    for (char c : text) t += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return t == "wmm" || t == "wmm2025";
}

std::string display_name(const std::string& name) { return name == "-" ? "stdin" : name; }

std::string read_input(const std::string& name, std::size_t max_bytes) {
    std::string out;
    auto slurp = [&](std::istream& in) {
        char buf[65536];
        while (in) {
            in.read(buf, sizeof buf);
            out.append(buf, static_cast<std::size_t>(in.gcount()));
            if (out.size() > max_bytes)
                throw InputError(fmt::format("larger than {} MiB: refusing to read it", max_bytes >> 20), display_name(name));
        }
        if (in.bad()) throw InputError("read error", display_name(name));
    };
    if (name == "-") {
        slurp(std::cin);
        return out;
    }
    std::error_code ec;
    if (std::filesystem::is_directory(name, ec)) throw InputError("is a directory, not a file", name);
    std::ifstream f(name, std::ios::binary);
    if (!f) throw InputError(fmt::format("cannot open: {}", std::strerror(errno)), name);
    slurp(f);
    return out;
}

void write_fully(int fd, std::string_view text, const std::string& path) { binnacle::system::write_fully(fd, text, path); }

void write_output(const std::string& path, const std::string& text) {
    if (path.empty() || path == "-") {
        std::cout << text << std::flush;
        if (!std::cout) throw std::runtime_error("cannot write to standard output");
        return;
    }
    binnacle::system::write_file_atomically(path, text);
}

bool looks_like_json(const std::string& text) {
    for (char ch : text) {
        if (ch == ' ' || ch == '\t' || ch == '\r' || ch == '\n') continue;
        return ch == '{' || ch == '[';
    }
    return false;
}

nlohmann::ordered_json number_or_null(double v) { return binnacle::number_or_null(v); }  // core/json_input.hpp

nlohmann::ordered_json to_json(const CoefficientsDeg& c) {
    return {{"A", number_or_null(c.A)}, {"B", number_or_null(c.B)}, {"C", number_or_null(c.C)},
            {"D", number_or_null(c.D)}, {"E", number_or_null(c.E)}};
}

void describe(CLI::App& app, const std::string& examples) { app.footer(std::string(examples_heading) + examples); }

namespace {
void clear_inherited(CLI::App& app, std::vector<std::string>& ancestors) {
    for (CLI::App* sub : app.get_subcommands(std::function<bool(CLI::App*)>{})) {
        // CLI11 gives a new subcommand its parent's footer: unless the subcommand described itself, that
        // is some ancestor's examples, not its own.
        if (!sub->get_footer().empty() &&
            std::find(ancestors.begin(), ancestors.end(), sub->get_footer()) != ancestors.end())
            sub->footer("");
        ancestors.push_back(sub->get_footer());
        clear_inherited(*sub, ancestors);
        ancestors.pop_back();
    }
}
}  // namespace

void clear_inherited_examples(CLI::App& program) {
    std::vector<std::string> ancestors{program.get_footer()};
    clear_inherited(program, ancestors);
}

void describe_program(CLI::App& app, const std::string& version_text) {
    app.description("binnacle -- ship magnetic compass deviation: swing analysis, deviation table, the single-course "
                    "method, the compass record");
    app.set_version_flag("--version", version_text);
    app.require_subcommand(1);
    describe(app,
             "  binnacle analyze examples/swing.csv            # coefficients A..E, λ and the table\n"
             "  binnacle table --coefficients 0.3,-4.2,2.9,1.1,-0.2 --step 10\n"
             "  binnacle convert --coefficients 0.3,-4.2,2.9,1.1,-0.2 --magnetic 090 --variation 3W\n"
             "  binnacle simulate --ship examples/ship.json --step 45 -o swing.csv\n"
             "  binnacle actualize --course 045 --deviation 2.9E --hk-ratio 0.951 --lambda 0.922 \\\n"
             "      --coefficients 0.29,1.02,-1.13,1.28,0.35         # B and C restored on one course\n"
             "  binnacle vessel add --name Example --imo 9074729      # the compass record: vessel, compass,\n"
             "  binnacle status --vessel 9074729                      #   swing record, actualize, status\n"
             "Run 'binnacle COMMAND --help' for each command. Exit status: 0 ok, 1 failure, 2 bad input.");
}

}  // namespace binnacle::cli

#include <sstream>

#include "binnacle/core/analysis.hpp"
#include "binnacle/core/analysis_file.hpp"
#include "binnacle/core/swing_csv.hpp"

namespace binnacle::cli {

Coefficients load_coefficients(const std::string& list, const std::string& input) {
    if (!list.empty() && !input.empty())
        throw InputError("give either --coefficients or an input file, not both", "--coefficients");
    if (!list.empty()) return from_degrees(parse_coefficient_list(list, "--coefficients"));
    if (input.empty())
        throw InputError("no coefficients: give --coefficients A,B,C,D,E (degrees) or a swing CSV / analysis JSON",
                         "--coefficients");
    const std::string text = read_input(input);
    if (looks_like_json(text)) return from_degrees(read_analysis_json(text, display_name(input)).coefficients);
    std::istringstream in(text);
    const auto obs = read_swing_csv(in, display_name(input));
    try {
        return analyze_swing(obs).coefficients;
    } catch (const InputError& e) {
        throw e.with_context(display_name(input), 0, "");
    }
}

}  // namespace binnacle::cli
