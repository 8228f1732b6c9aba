#include "binnacle/ship/adjustment_session.hpp"

#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "binnacle/core/coefficient_list.hpp"
#include "binnacle/core/error.hpp"

namespace binnacle {

namespace {

double header_number(const std::string& value, const std::string& src, long line, const std::string& key) {
    try {
        std::size_t used = 0;
        const double v = std::stod(value, &used);
        if (used == value.size() && std::isfinite(v)) return v;
    } catch (const std::exception&) {
    }
    throw InputError(fmt::format("\"{}\" is not a number", value.substr(0, 24)), src, line, key);
}

}  // namespace

std::vector<CardinalPoint> parse_adjust_plan(const std::string& text, const std::string& source) {
    std::vector<CardinalPoint> out;
    std::size_t start = 0;
    for (;;) {
        const std::size_t comma = text.find(',', start);
        const std::string part = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        try {
            out.push_back(cardinal_point_from(part, "plan"));
        } catch (const InputError& e) {
            throw e.with_context(source, 0, "");
        } catch (const DomainError& e) {
            throw InputError(e.what(), source);
        }
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return out;
}

std::string adjust_plan_text(const std::vector<CardinalPoint>& plan) {
    std::string s;
    for (CardinalPoint p : plan) {
        if (!s.empty()) s.push_back(',');
        s.append(to_string(p));
    }
    return s;
}

std::string adjust_coefficients_text(const CoefficientsDeg& c) {
    return fmt::format("{},{},{},{},{}", exact_decimal(c.A), exact_decimal(c.B), exact_decimal(c.C), exact_decimal(c.D),
                       exact_decimal(c.E));
}

std::string adjust_session_header(const AdjustOptions& o, const std::vector<CardinalPoint>& plan) {
    std::string h = std::string(adjust_session_magic) + "\n";
    h += "# One reading per line: HEADING READING [after READING] [check], or vfi RATIO (docs/adjustment.md).\n";
    if (!plan.empty()) h += fmt::format("# option plan {}\n", adjust_plan_text(plan));  // none: the default plan
    if (o.lambda) h += fmt::format("# option lambda {}\n", exact_decimal(*o.lambda));
    h += fmt::format("# option sigma {}\n", exact_decimal(o.sigma_deg));
    h += fmt::format("# option prior {}\n", adjust_coefficients_text(o.prior));
    h += fmt::format("# option limit {}\n", exact_decimal(o.limit_deg));
    h += fmt::format("# option tolerance {}\n", exact_decimal(o.tolerance_deg));
    h += fmt::format("# option hemisphere {}\n", o.z_sign > 0 ? "north" : "south");
    if (o.spheres != SphereLine::automatic) h += fmt::format("# option spheres {}\n", to_string(o.spheres));
    return h;
}

AdjustSessionFile read_adjust_session(const std::string& text, const std::string& source) {
    AdjustSessionFile s;
    std::istringstream in(text);
    std::string line;
    long n = 0;
    while (std::getline(in, line)) {
        ++n;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (n == 1) {
            if (line != adjust_session_magic)
                throw InputError(
                    fmt::format("not a binnacle adjust session (its first line must be \"{}\")", adjust_session_magic),
                    source, 1);
            continue;
        }
        const std::size_t first = line.find_first_not_of(" \t");
        if (first == std::string::npos) continue;
        if (line.compare(first, 9, "# option ") == 0) {
            std::istringstream w(line.substr(first + 9));
            std::string key, value;
            w >> key >> value;
            AdjustOptions& file = s.options;
            // The plan's errors name --plan, the option a plan is given with (the file's own plan was one).
            if (key == "plan") s.plan = parse_adjust_plan(value, "--plan");
            else if (key == "lambda") file.lambda = header_number(value, source, n, key);
            else if (key == "sigma") file.sigma_deg = header_number(value, source, n, key);
            else if (key == "prior") file.prior = parse_coefficient_list(value, source);
            else if (key == "limit") file.limit_deg = header_number(value, source, n, key);
            else if (key == "tolerance") file.tolerance_deg = header_number(value, source, n, key);
            else if (key == "hemisphere" && (value == "north" || value == "south")) file.z_sign = value == "north" ? 1 : -1;
            else if (key == "spheres" && (value == "athwartship" || value == "fore-and-aft"))
                file.spheres = value == "athwartship" ? SphereLine::athwartship : SphereLine::fore_and_aft;
            else throw InputError(fmt::format("unknown session option \"{}\"", key.substr(0, 24)), source, n, "option");
            continue;
        }
        if (line[first] == '#') continue;
        s.readings.push_back(parse_adjust_line(line, source, n));
    }
    return s;
}

}  // namespace binnacle
