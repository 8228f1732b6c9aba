// binnacle latitude: B and C with the magnetic latitude -- the permanent/induced split from two or more
// places, the Flinders bar, the table at the destination and the voyage forecast (docs/latitude.md).
#include <algorithm>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cmath>
#include <regex>

#include <fmt/format.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/ship/correction.hpp"
#include "binnacle/sea/geomagnetism.hpp"
#include "binnacle/sea/latitude.hpp"
#include "binnacle/sea/latitude_study.hpp"
#include "commands.hpp"
#include "corrector_input.hpp"
#include "report.hpp"
#include "single_course_inputs.hpp"

namespace binnacle::cli {

namespace {

struct LatitudeOptions {
    CompassTableOptions table;
    std::string at;
    std::string se;
    std::vector<std::string> places;
    std::vector<std::string> to;
    std::string induced_fraction;
    std::string date;
    double limit = 3.0;
    double change_limit = 1.0;
    double step_nm = 60.0;
    double step = 15.0;
    std::string data_dir;
    bool json = false;
    std::string output;
    std::string geometry, correctors;  ///< the binnacle and its correctors: the Flinders bar's length
};

std::string trim(const std::string& s) {
    const char* ws = " \t\r\n";
    const auto b = s.find_first_not_of(ws);
    if (b == std::string::npos) return {};
    return s.substr(b, s.find_last_not_of(ws) - b + 1);
}

std::vector<std::string> split_commas(const std::string& text) {
    std::vector<std::string> out;
    std::size_t start = 0;
    for (;;) {
        const std::size_t comma = text.find(',', start);
        out.push_back(
            trim(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return out;
}

/// A plain positive decimal (no exponent, no nan/inf): a standard error in degrees, 0 < v ≤ 90.
double parse_std_error(const std::string& text, const std::string& option, const std::string& field) {
    double v = 0;
    const bool plain = !text.empty() && text.find_first_not_of("0123456789.+") == std::string::npos;
    const char* first = text.data();
    if (plain && *first == '+') ++first;
    const auto [p, ec] = plain ? std::from_chars(first, text.data() + text.size(), v)
                               : std::from_chars_result{text.data(), std::errc::invalid_argument};
    if (!plain || ec != std::errc{} || p != text.data() + text.size() || !std::isfinite(v) || v <= 0.0 ||
        v > 90.0)
        throw InputError(
            fmt::format("\"{}\" is not a standard error in degrees (a positive number, e.g. 0.25)", text),
            option, 0, field);
    return v;
}

double parse_coefficient(const std::string& text, const std::string& option, const std::string& field) {
    try {
        return Correction::parse(text).degrees();
    } catch (const InputError& e) {
        throw InputError(e.reason(), option, 0, field);
    }
}

LatitudeKnownPlace parse_place(const std::string& text, const std::string& option) {
    static const std::regex iso(R"(\d{4}-\d{2}-\d{2})");
    auto f = split_commas(text);
    LatitudeKnownPlace p;
    if (!f.empty() && std::regex_match(f.back(), iso)) {
        try {
            p.decimal_year = decimal_year_from_date(f.back());
        } catch (const InputError& e) {
            throw InputError(e.reason(), option, 0, "date");
        }
        f.pop_back();
    }
    if (f.size() != 4 && f.size() != 6)
        throw InputError(
            fmt::format("expected LAT,LON,B,C[,SE_B,SE_C][,YYYY-MM-DD] with B, C and their standard "
                        "errors in degrees (e.g. \"33°55'S,18°25'E,-2.1,0.4\"), got \"{}\"",
                        text),
            option);
    p.position = parse_position(f[0], f[1], option);
    p.B_deg = parse_coefficient(f[2], option, "B");
    p.C_deg = parse_coefficient(f[3], option, "C");
    if (f.size() == 6) {
        p.B_se_deg = parse_std_error(f[4], option, "SE_B");
        p.C_se_deg = parse_std_error(f[5], option, "SE_C");
    }
    return p;
}

/// Pads to a display width (the degree sign and primes are one column, several bytes).
std::string pad(const std::string& s, std::size_t width) {
    std::size_t cols = 0;
    for (unsigned char ch : s) cols += (ch & 0xC0) != 0x80;
    return std::string(width > cols ? width - cols : 0, ' ') + s;
}

const char* side_name(BarSide s) {
    switch (s) {
        case BarSide::forward:
            return "forward";
        case BarSide::aft:
            return "aft";
        case BarSide::none:
            break;
    }
    return "none";
}

const char* error_source_name(SplitErrorSource s) {
    switch (s) {
        case SplitErrorSource::a_priori:
            return "a_priori";
        case SplitErrorSource::scatter:
            return "scatter";
        case SplitErrorSource::none:
            break;
    }
    return "none";
}

nlohmann::ordered_json opt_json(const std::optional<double>& v, double factor = 1.0) {
    return v ? number_or_null(*v * factor) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json table_rows_json(const std::vector<TableRow>& rows) {
    auto a = nlohmann::ordered_json::array();
    for (const auto& r : rows)
        a.push_back({{"compass_course", number_or_null(r.compass_course_deg)},
                     {"deviation", number_or_null(r.deviation_deg)},
                     {"magnetic_course", number_or_null(r.magnetic_course_deg)}});
    return a;
}

nlohmann::ordered_json split_json(const PermanentInducedSplit& s) {
    nlohmann::ordered_json j;
    j["method"] = s.method == SplitMethod::least_squares ? "least_squares" : "induced_fraction";
    j["places"] = s.places;
    j["P"] = number_or_null(s.P);
    j["Q"] = number_or_null(s.Q);
    j["c"] = number_or_null(s.c);
    j["f"] = number_or_null(s.f);
    j["error_source"] = error_source_name(s.error_source);
    const auto& e = s.std_errors;
    j["P_se"] = e ? number_or_null(e->P) : nullptr;
    j["Q_se"] = e ? number_or_null(e->Q) : nullptr;
    j["c_se"] = e ? number_or_null(e->c) : nullptr;
    j["f_se"] = e ? number_or_null(e->f) : nullptr;
    j["cov_Pc"] = e ? number_or_null(e->cov_Pc) : nullptr;
    j["cov_Qf"] = e ? number_or_null(e->cov_Qf) : nullptr;
    j["z_separation"] = number_or_null(s.z_separation);
    auto degs = [](const std::vector<double>& v) {
        auto a = nlohmann::ordered_json::array();
        for (double x : v) a.push_back(number_or_null(rad_to_deg(x)));
        return a;
    };
    j["residual_B"] = degs(s.residual_B);
    j["residual_C"] = degs(s.residual_C);
    j["chi_square_B"] = opt_json(s.chi_square_B);
    j["chi_square_C"] = opt_json(s.chi_square_C);
    return j;
}

nlohmann::ordered_json bar_json(const FlindersBarAdvice& a) {
    nlohmann::ordered_json j;
    j["c"] = number_or_null(a.c);
    j["c_se"] = opt_json(a.c_se);
    j["c_change"] = number_or_null(a.c_change);
    j["side"] = side_name(a.side);
    j["significant"] =
        a.significant ? nlohmann::ordered_json(*a.significant) : nlohmann::ordered_json(nullptr);
    j["B_change_here"] = number_or_null(rad_to_deg(a.B_change_here));
    j["B_change_destination"] = opt_json(a.B_change_there, deg_per_rad);
    j["induced_C_here"] = number_or_null(rad_to_deg(a.induced_C_here));
    j["advice"] = a.advice;
    return j;
}

nlohmann::ordered_json voyage_point_json(const VoyagePoint& p) {
    nlohmann::ordered_json j;
    j["leg"] = p.leg;
    j["distance_nm"] = number_or_null(p.distance_nm);
    j["lat"] = number_or_null(p.position.lat_deg);
    j["lon"] = number_or_null(p.position.lon_deg);
    j["waypoint"] = p.waypoint;
    j["H"] = number_or_null(p.field.H);
    j["Z"] = number_or_null(p.field.Z);
    j["B"] = number_or_null(rad_to_deg(p.coefficients.B));
    j["C"] = number_or_null(rad_to_deg(p.coefficients.C));
    j["usable"] = p.usable;
    j["largest_deviation"] = p.usable ? number_or_null(p.largest.deviation_deg) : nullptr;
    j["largest_deviation_course"] = p.usable ? number_or_null(p.largest.compass_course_deg) : nullptr;
    j["table_change"] = p.usable ? number_or_null(p.change.change_deg) : nullptr;
    j["table_change_course"] = p.usable ? number_or_null(p.change.compass_course_deg) : nullptr;
    j["over_limit"] = p.over_limit;
    j["over_change"] = p.over_change;
    return j;
}

}  // namespace

Runner add_latitude(CLI::App& app) {
    auto o = std::make_shared<LatitudeOptions>();
    CLI::App* cmd = app.add_subcommand("latitude",
                                       "B and C with the magnetic latitude: split the permanent (P, Q) and "
                                       "induced (cZ, fZ) parts from B and C "
                                       "known at two or more places, advise the Flinders bar, predict the "
                                       "table at the destination and along a "
                                       "voyage (WMM2025), and warn where it leaves the limit");
    o->table.add_to(*cmd, true);
    cmd->add_option("--at", o->at,
                    "where the table's B and C hold (the present position): LAT,LON, e.g. "
                    "\"54°21'N,18°39'E\" or 54.35,18.65")
        ->required();
    cmd->add_option(
        "--se", o->se,
        "standard errors of the table's B and C, degrees: SE_B,SE_C (with --record: its std_errors)");
    cmd->add_option(
           "--place", o->places,
           "another place where B and C were found (repeatable): LAT,LON,B,C[,SE_B,SE_C][,YYYY-MM-DD], "
           "degrees; the date (default --date) picks the field there")
        ->allow_extra_args(false);
    cmd->add_option(
           "--to", o->to,
           "a waypoint LAT,LON (repeatable, in order); the last is the destination; the voyage runs from "
           "--at along WGS84 geodesics")
        ->allow_extra_args(false);
    cmd->add_option("--induced-fraction", o->induced_fraction,
                    "one known place only: the share of B (and C) here that is induced, 0…1: F or F_B,F_C "
                    "(default: the bracket all-permanent / all-induced)");
    cmd->add_option("--date", o->date,
                    "date of the table and the voyage: YYYY-MM-DD or a decimal year (default today, UTC; "
                    "2025.0–2030.0)");
    cmd->add_option("--limit", o->limit, "largest acceptable deviation, degrees (default 3, the Register's)")
        ->check(finite_range(0.1, 45.0));
    cmd->add_option("--change-limit", o->change_limit,
                    "largest acceptable change from the present table, degrees (default 1)")
        ->check(finite_range(0.1, 45.0));
    cmd->add_option("--step-nm", o->step_nm,
                    "voyage sampling step, nautical miles (default 60; 1 nm = 1852 m)")
        ->check(finite_range(1.0, 1000.0));
    cmd->add_option("--step", o->step, "table course step, degrees; must divide 360 (default 15)");
    cmd->add_option(
        "--data-dir", o->data_dir,
        "directory holding wmm2025.wmm and wmm2025.wmm.cof (default $BINNACLE_DATA, else the shipped "
        "data)")
        ->check(names_file());
    auto* geometry = cmd->add_option("--geometry", o->geometry,
                                     "the binnacle (examples/binnacle_geometry.json): with --correctors, the "
                                     "Flinders bar length for the advised change of c");
    auto* correctors = cmd->add_option("--correctors", o->correctors,
                                       "with --geometry: the correctors fitted now (examples/correctors.json), "
                                       "for the bar fitted now");
    geometry->needs(correctors);
    correctors->needs(geometry);
    cmd->add_flag("--json", o->json, "print JSON");
    cmd->add_option("-o,--output", o->output, "write to this file (atomically) instead of standard output")->check(names_file());
    describe(
        *cmd,
        "  # B and C known at Gdańsk (the table) and at Cape Town: split, Flinders bar, voyage to Singapore\n"
        "  binnacle latitude --coefficients 0.3,1.2,-0.8,1.1,-0.2 --lambda 0.95 --at \"54°21'N,18°39'E\" \\\n"
        "      --place \"33°55'S,18°25'E,-3.4,-0.9\" --to \"36°N,6°W\" --to \"1°16'N,103°50'E\" --date "
        "2026-03-01\n"
        "  # with standard errors (degrees) of B and C at both places\n"
        "  binnacle latitude --record analysis.json --at 54.35,18.65 --se 0.2,0.2 \\\n"
        "      --place \"33°55'S,18°25'E,-3.4,-0.9,0.3,0.3,2025-11-20\" --json\n"
        "  # one place only: the all-permanent / all-induced bracket at the destination\n"
        "  binnacle latitude --coefficients 0.3,1.2,-0.8,1.1,-0.2 --lambda 0.95 --at \"54°21'N,18°39'E\" \\\n"
        "      --to \"0°,5°W\" --limit 3 --change-limit 1 --step-nm 120\n");
    return [o]() {
        // --- the options' texts -----------------------------------------------------------------------
        LatitudeStudyRequest rq;
        std::optional<Coefficients> record_se;
        rq.table = o->table.load(true, o->table.record.empty() ? nullptr : &record_se);
        rq.table_std_errors = record_se;
        rq.table_source = o->table.record.empty() ? "--coefficients" : display_name(o->table.record);
        rq.here = parse_position(o->at, "--at");
        rq.decimal_year = o->date.empty() ? today_decimal_year()
                                          : with_option("--date", [&] { return parse_decimal_year(o->date); });
        for (std::size_t i = 0; i < o->places.size(); ++i)
            rq.places.push_back(parse_place(o->places[i], fmt::format("--place {}", i + 1)));
        for (std::size_t i = 0; i < o->to.size(); ++i)
            rq.waypoints.push_back(parse_position(o->to[i], fmt::format("--to {}", i + 1)));
        if (!o->induced_fraction.empty()) {
            const auto f = split_commas(o->induced_fraction);
            if (f.size() != 1 && f.size() != 2)
                throw InputError(
                    fmt::format("expected F or F_B,F_C (shares 0…1), got \"{}\"", o->induced_fraction),
                    "--induced-fraction");
            std::vector<double> v;
            for (std::size_t i = 0; i < f.size(); ++i) {
                double x = 0;
                const bool plain =
                    !f[i].empty() && f[i].find_first_not_of("0123456789.") == std::string::npos;
                const auto [p, ec] = plain ? std::from_chars(f[i].data(), f[i].data() + f[i].size(), x)
                                           : std::from_chars_result{f[i].data(), std::errc::invalid_argument};
                if (!plain || ec != std::errc{} || p != f[i].data() + f[i].size() || x < 0.0 || x > 1.0)
                    throw InputError(fmt::format("\"{}\" is not a share between 0 and 1", f[i]),
                                     "--induced-fraction", 0, i == 0 ? "F_B" : "F_C");
                v.push_back(x);
            }
            rq.induced_fraction = {v[0], v.size() == 2 ? v[1] : v[0]};
        }
        if (!o->se.empty()) {
            const auto f = split_commas(o->se);
            if (f.size() != 2)
                throw InputError(
                    fmt::format("expected SE_B,SE_C in degrees (e.g. 0.2,0.2), got \"{}\"", o->se), "--se");
            rq.here_se_deg = {parse_std_error(f[0], "--se", "SE_B"), parse_std_error(f[1], "--se", "SE_C")};
        }
        rq.limit_deg = o->limit;
        rq.change_limit_deg = o->change_limit;
        rq.step_nm = o->step_nm;
        rq.table_step_deg = o->step;
        rq.data_dir = o->data_dir;

        // The binnacle, for the bar's length (the same function as `binnacle correct --bar-change`).
        std::optional<CorrectorSettings> fitted_now;
        std::optional<BinnacleGeometry> binnacle;
        if (!o->geometry.empty()) {
            if (o->correctors == "-" && o->geometry == "-")
                throw InputError("only one of --correctors and --geometry can be read from standard input",
                                 "--geometry");
            fitted_now = load_corrector_settings(o->correctors);
            binnacle = load_binnacle_geometry(o->geometry);
            rq.bar_sizer = [&](double c_change) {
                try {
                    const BarSetting b =
                        bar_for_c_change(c_change, fitted_now->bar, binnacle->geometry, binnacle->limits);
                    return FlindersBarLength{b.side, b.length_m, b.length_in};
                } catch (const InputError& e) {
                    const InputError a =
                        attribute_to_files(e, display_name(o->correctors), display_name(o->geometry));
                    if (!a.source().empty()) throw a;
                    throw InputError(e.reason(), "--geometry", 0, e.field());
                }
            };
        }

        const LatitudeStudy study = study_latitude(rq);
        const CompassTable& table = rq.table;
        const double t = study.decimal_year;
        const GeoPosition& here = rq.here;
        const EarthField& field_here = study.field_here;
        const auto& places = study.places;
        const auto& place_positions = study.place_positions;
        const auto& place_dates = study.place_dates;
        const auto& scenarios = study.scenarios;
        const auto& dest = study.destination;
        const auto& field_dest = study.field_destination;
        const auto& largest_here = study.largest_here;
        const auto& rows_here = study.table_here;
        const auto& all_warnings = study.warnings;
        const auto& notes = study.notes;
        const std::size_t legs = rq.waypoints.size();
        const char* mode = study.mode == LatitudeMode::split              ? "split"
                           : study.mode == LatitudeMode::induced_fraction ? "induced_fraction"
                                                                          : "bracket";

        // --- output -----------------------------------------------------------------------------------
        std::string text;
        if (o->json) {
            nlohmann::ordered_json j;
            j["model"] = study.model_name;
            j["date"] = t;
            j["mode"] = mode;
            j["lambda"] = number_or_null(table.lambda);
            j["limit"] = o->limit;
            j["change_limit"] = o->change_limit;
            j["step_nm"] = o->step_nm;
            j["table_step"] = o->step;
            nlohmann::ordered_json present;
            present["lat"] = here.lat_deg;
            present["lon"] = here.lon_deg;
            present["H"] = number_or_null(field_here.H);
            present["Z"] = number_or_null(field_here.Z);
            present["coefficients"] = to_json(to_degrees(table.coefficients));
            present["largest_deviation"] = number_or_null(largest_here.deviation_deg);
            present["largest_deviation_course"] = number_or_null(largest_here.compass_course_deg);
            present["within_limit"] = largest_here.within_limit;
            present["table"] = table_rows_json(rows_here);
            j["present"] = present;
            auto jp = nlohmann::ordered_json::array();
            for (std::size_t i = 0; i < places.size(); ++i) {
                nlohmann::ordered_json p;
                p["source"] = i == 0 ? "table" : "place";
                p["lat"] = place_positions[i].lat_deg;
                p["lon"] = place_positions[i].lon_deg;
                p["date"] = place_dates[i];
                p["H"] = number_or_null(places[i].field.H);
                p["Z"] = number_or_null(places[i].field.Z);
                p["B"] = number_or_null(rad_to_deg(places[i].B));
                p["C"] = number_or_null(rad_to_deg(places[i].C));
                p["B_se"] = opt_json(places[i].B_se, deg_per_rad);
                p["C_se"] = opt_json(places[i].C_se, deg_per_rad);
                jp.push_back(p);
            }
            j["places"] = jp;
            if (dest) {
                nlohmann::ordered_json d;
                d["lat"] = dest->lat_deg;
                d["lon"] = dest->lon_deg;
                d["H"] = number_or_null(field_dest->H);
                d["Z"] = number_or_null(field_dest->Z);
                j["destination"] = d;
            } else {
                j["destination"] = nullptr;
            }
            auto js = nlohmann::ordered_json::array();
            for (const auto& s : scenarios) {
                nlohmann::ordered_json x;
                x["name"] = s.name;
                x["split"] = split_json(s.split);
                x["flinders_bar"] = s.bar ? bar_json(*s.bar) : nlohmann::ordered_json(nullptr);
                if (s.bar) {
                    if (s.bar_length) {
                        nlohmann::ordered_json b;
                        b["side"] = side_name(s.bar_length->side);
                        b["length_m"] = number_or_null(s.bar_length->length_m);
                        b["length_in"] = number_or_null(s.bar_length->length_in);
                        x["flinders_bar"]["bar_setting"] = b;
                    } else {
                        x["flinders_bar"]["bar_setting"] = nullptr;
                    }
                }
                if (s.destination) {
                    nlohmann::ordered_json d;
                    d["coefficients"] = to_json(to_degrees(*s.destination));
                    d["B_se"] = opt_json(s.destination_bc->B_se, deg_per_rad);
                    d["C_se"] = opt_json(s.destination_bc->C_se, deg_per_rad);
                    d["induced_B"] = number_or_null(rad_to_deg(s.destination_bc->induced_B));
                    d["induced_C"] = number_or_null(rad_to_deg(s.destination_bc->induced_C));
                    d["usable"] = s.destination_largest.has_value();
                    d["largest_deviation"] = s.destination_largest
                                                 ? number_or_null(s.destination_largest->deviation_deg)
                                                 : nullptr;
                    d["largest_deviation_course"] =
                        s.destination_largest ? number_or_null(s.destination_largest->compass_course_deg)
                                              : nullptr;
                    d["within_limit"] = s.destination_largest && s.destination_largest->within_limit;
                    d["table_change"] =
                        s.destination_change ? number_or_null(s.destination_change->change_deg) : nullptr;
                    d["table_change_course"] = s.destination_change
                                                   ? number_or_null(s.destination_change->compass_course_deg)
                                                   : nullptr;
                    d["table"] = s.destination_largest
                                     ? table_rows_json(s.destination_table)
                                     : nlohmann::ordered_json::array();
                    x["destination"] = d;
                } else {
                    x["destination"] = nullptr;
                }
                if (s.voyage) {
                    nlohmann::ordered_json v;
                    v["total_nm"] = number_or_null(s.voyage->total_nm);
                    v["max_abs_deviation"] = number_or_null(s.voyage->max_abs_deviation_deg);
                    v["max_abs_change"] = number_or_null(s.voyage->max_abs_change_deg);
                    v["first_over_limit"] =
                        s.voyage->first_over_limit
                            ? voyage_point_json(s.voyage->points[*s.voyage->first_over_limit])
                            : nlohmann::ordered_json(nullptr);
                    v["first_over_change"] =
                        s.voyage->first_over_change
                            ? voyage_point_json(s.voyage->points[*s.voyage->first_over_change])
                            : nlohmann::ordered_json(nullptr);
                    auto pts = nlohmann::ordered_json::array();
                    for (const auto& p : s.voyage->points) pts.push_back(voyage_point_json(p));
                    v["points"] = pts;
                    x["voyage"] = v;
                } else {
                    x["voyage"] = nullptr;
                }
                x["warnings"] = s.warnings;
                js.push_back(x);
            }
            j["scenarios"] = js;
            j["notes"] = notes;
            j["warnings"] = all_warnings;
            text = j.dump(2) + "\n";
        } else {
            const CoefficientsDeg cd = to_degrees(table.coefficients);
            text += fmt::format("B and C with the magnetic latitude ({}, date {:.4f}), λ = {}\n",
                                study.model_name, t, format_number(table.lambda, 3));
            text += fmt::format("present table at {}   H {:.0f} nT   Z {:.0f} nT\n", format_position(here),
                                field_here.H, field_here.Z);
            text += fmt::format("  A {}°  B {}°  C {}°  D {}°  E {}°   largest deviation {} on {} ({} {}°)\n",
                                format_number(cd.A, 2, true), format_number(cd.B, 2, true),
                                format_number(cd.C, 2, true), format_number(cd.D, 2, true),
                                format_number(cd.E, 2, true),
                                format_correction(Correction::from_degrees(largest_here.deviation_deg), 1),
                                format_course(Course::from_degrees(largest_here.compass_course_deg), 0),
                                largest_here.within_limit ? "within" : "BEYOND", format_number(o->limit, 1));
            text += "places where B and C are known (degrees; H, Z in nT):\n";
            for (std::size_t i = 0; i < places.size(); ++i) {
                const auto& p = places[i];
                text += fmt::format("  {}  {}  {:.4f}  H {:>6.0f}  Z {:>7.0f}  B {:>7}  C {:>7}{}{}\n", i + 1,
                                    format_position(place_positions[i]), place_dates[i], p.field.H, p.field.Z,
                                    format_number(rad_to_deg(p.B), 2, true),
                                    format_number(rad_to_deg(p.C), 2, true),
                                    p.B_se ? fmt::format("  ± {} / {}", format_number(rad_to_deg(*p.B_se), 2),
                                                         format_number(rad_to_deg(*p.C_se), 2))
                                           : std::string(),
                                    i == 0 ? "  (the table)" : "");
            }
            for (const auto& s : scenarios) {
                const auto& sp = s.split;
                const auto& e = sp.std_errors;
                text += fmt::format("\n{}\n", s.label);
                if (sp.method == SplitMethod::least_squares)
                    text += fmt::format("  {} places, Z spread {} × mean H; standard errors: {}\n", sp.places,
                                        format_number(sp.z_separation, 2),
                                        sp.error_source == SplitErrorSource::a_priori
                                            ? "propagated from the given errors of B and C"
                                        : sp.error_source == SplitErrorSource::scatter
                                            ? "from the scatter about the fitted lines"
                                            : "none (two places interpolate exactly: give --se and "
                                              "SE_B,SE_C per place)");
                auto pm = [&](double v, std::optional<double> se, int dec) {
                    return se ? fmt::format("{} ± {}", format_number(v, dec, true), format_number(*se, dec))
                              : format_number(v, dec, true);
                };
                text += fmt::format("  permanent  P = {} nT    Q = {} nT\n",
                                    pm(sp.P, e ? std::optional(e->P) : std::nullopt, 1),
                                    pm(sp.Q, e ? std::optional(e->Q) : std::nullopt, 1));
                text += fmt::format("  induced    c = {}    f = {}\n",
                                    pm(sp.c, e ? std::optional(e->c) : std::nullopt, 4),
                                    pm(sp.f, e ? std::optional(e->f) : std::nullopt, 4));
                const SemicircularPrediction& ph = s.here;
                text += fmt::format("  here       induced B {}  induced C {}  (of B {}  C {})\n",
                                    deg(ph.induced_B), deg(ph.induced_C), deg(table.coefficients.B),
                                    deg(table.coefficients.C));
                if (sp.places > 2) {
                    text += "  residuals  B:";
                    for (double r : sp.residual_B) text += " " + deg(r);
                    text += "   C:";
                    for (double r : sp.residual_C) text += " " + deg(r);
                    text += "\n";
                }
                if (s.bar) text += "  Flinders bar: " + s.bar->advice + "\n";
                if (s.bar_length) {
                    const FlindersBar& now = fitted_now->bar;
                    const bool fitted = now.side != BarSide::none && now.length_m > 0.0;
                    const std::string then =
                        s.bar_length->side == BarSide::none || s.bar_length->length_m == 0.0
                            ? std::string("no bar")
                            : fmt::format("the bar {} of the compass, {} m ({} in) long",
                                          side_name(s.bar_length->side), format_number(s.bar_length->length_m, 3),
                                          format_number(s.bar_length->length_in, 1));
                    const std::string was =
                        fitted ? fmt::format("now {}, {} m", side_name(now.side), format_number(now.length_m, 3))
                               : std::string("now no bar");
                    text += fmt::format("  with this binnacle: {} ({}); then `binnacle correct --bar-change {}` "
                                        "re-corrects B with the fore-and-aft magnets\n",
                                        then, was, format_number(s.bar->c_change, 6, true));
                }
                if (s.destination_bc) {
                    const auto& d = *s.destination_bc;
                    text += fmt::format("  destination {}  H {:.0f} nT  Z {:.0f} nT\n", format_position(*dest),
                                        field_dest->H, field_dest->Z);
                    text += fmt::format(
                        "    B {}  C {}  (induced B {}  C {})\n",
                        pm(rad_to_deg(d.B), d.B_se ? std::optional(rad_to_deg(*d.B_se)) : std::nullopt, 2) +
                            "°",
                        pm(rad_to_deg(d.C), d.C_se ? std::optional(rad_to_deg(*d.C_se)) : std::nullopt, 2) +
                            "°",
                        deg(d.induced_B), deg(d.induced_C));
                    if (s.destination_largest)
                        text += fmt::format(
                            "    largest deviation {} on {} ({} {}°); change from the present table "
                            "{} on {}\n",
                            format_correction(Correction::from_degrees(s.destination_largest->deviation_deg),
                                              1),
                            format_course(Course::from_degrees(s.destination_largest->compass_course_deg), 0),
                            s.destination_largest->within_limit ? "within" : "BEYOND",
                            format_number(o->limit, 1),
                            format_number(s.destination_change->change_deg, 1, true) + "°",
                            format_course(Course::from_degrees(s.destination_change->compass_course_deg), 0));
                }
            }
            // The deviation tables side by side: present, then each scenario at the destination.
            text += fmt::format("\ndeviation table (every {:g}° of compass course)\n", o->step);
            text += pad("compass", 8) + pad("present", 10);
            bool any_dest = false;
            for (const auto& s : scenarios)
                if (s.destination_largest) {
                    any_dest = true;
                    text += pad(s.name == "split"              ? "there"
                                : s.name == "induced_fraction" ? "assumed"
                                : s.name == "all_permanent"    ? "all-perm."
                                                               : "all-ind.",
                                11);
                }
            text += "\n";
            std::vector<std::vector<TableRow>> dest_rows;
            for (const auto& s : scenarios)
                if (s.destination_largest) dest_rows.push_back(s.destination_table);
            for (std::size_t i = 0; i < rows_here.size(); ++i) {
                text += pad(format_course(Course::from_degrees(rows_here[i].compass_course_deg), 0), 8) +
                        pad(format_correction(Correction::from_degrees(rows_here[i].deviation_deg), 1), 10);
                for (const auto& r : dest_rows)
                    text += pad(format_correction(Correction::from_degrees(r[i].deviation_deg), 1), 11);
                text += "\n";
            }
            if (!any_dest && !dest) text += "(no --to: no destination)\n";
            for (const auto& s : scenarios) {
                if (!s.voyage) continue;
                const auto& v = *s.voyage;
                text +=
                    fmt::format("\nvoyage{}: {} leg(s), {:.0f} nm, sampled every {:g} nm (WMM at {:.4f})\n",
                                scenarios.size() > 1 ? " -- " + s.label : std::string(), legs,
                                v.total_nm, o->step_nm, t);
                text += fmt::format("{}{}{}{}{}{}{}{}{}\n", pad("leg", 3), pad("nm", 7), pad("position", 22),
                                    pad("H", 7), pad("Z", 8), pad("B", 8), pad("C", 8), pad("max |δ|", 10),
                                    pad("change", 14));
                for (const auto& p : v.points) {
                    text += pad(fmt::format("{}", p.leg), 3) + pad(fmt::format("{:.0f}", p.distance_nm), 7) +
                            pad(format_position(p.position), 22) + pad(fmt::format("{:.0f}", p.field.H), 7) +
                            pad(fmt::format("{:.0f}", p.field.Z), 8) + pad(deg(p.coefficients.B, 1), 8) +
                            pad(deg(p.coefficients.C, 1), 8);
                    if (p.usable)
                        text +=
                            pad(format_number(std::fabs(p.largest.deviation_deg), 1) + "°", 10) +
                            pad(std::fabs(p.change.change_deg) < 0.05
                                    ? std::string("0.0°")
                                    : format_number(std::fabs(p.change.change_deg), 1) + "° on " +
                                          format_course(Course::from_degrees(p.change.compass_course_deg), 0),
                                14);
                    else
                        text += pad("unusable", 10) + pad("", 14);
                    text += p.over_limit ? "  > limit" : (p.over_change ? "  > change" : "");
                    text += p.waypoint ? "  *" : "";
                    text += "\n";
                }
                text +=
                    "(* waypoint; change = the largest |predicted − present deviation| and the compass "
                    "course where it is)\n";
            }
            if (!all_warnings.empty()) text += "\n";
            for (const auto& w : all_warnings) text += "WARNING: " + w + "\n";
            for (const auto& n : notes) text += "note: " + n + "\n";
            if (study.mode == LatitudeMode::bracket)
                text +=
                    "note: one known place cannot separate the permanent and induced parts: the truth lies "
                    "between the two columns when both parts have the same sign; give --place for the "
                    "split\n";
        }
        write_output(o->output, text);
        return exit_ok;
    };
}

}  // namespace binnacle::cli
