// binnacle swing gnss: the swing without a gyro, the current solved from the velocity circle
// (binnacle/core/gnss_swing.hpp, docs/gnss-swing.md); and the pieces `swing record --gnss` shares.
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/calendar.hpp"
#include "binnacle/sea/sun.hpp"
#include "binnacle/core/text.hpp"
#include "commands.hpp"
#include "gnss_swing_report.hpp"
#include "swing_gnss.hpp"
#include "variation_input.hpp"

namespace binnacle::cli {

CLI::Option* add_gnss_swing_options(CLI::App* cmd, GnssSwingInputs& in, bool variation_required) {
    const GnssSwingOptions d;
    CLI::Option* v = cmd->add_option(
        "--variation", in.variation,
        std::string("variation for the legs without a variation column: 4.5E, 2W, -2, or WMM (WMM2025 at --lat/--lon "
                    "on --date)") + (variation_required ? "" : "; with --gnss"));
    if (variation_required) v->required();
    cmd->add_option("--data-dir", in.data_dir, "with --variation WMM: the directory of the WMM files (default: see "
                                               "binnacle field --help)")->check(names_file());
    cmd->add_option("--reference", in.reference,
                    "a deviation observed directly on one leg's compass course (a transit, a charted mark's bearing): "
                    "KK,DEVIATION[,SD], e.g. 045,3.5E,0.3 (SD its standard error, degrees, default 0.3): checked "
                    "against the circle, then one more equation");
    cmd->add_option("--cog-sd", in.fit.cog_sd_deg,
                    fmt::format("standard error of a leg's mean COG, degrees, for legs without cog_sd (default {:g})",
                                d.cog_sd_deg))
        ->check(finite_range(1e-6, 90.0));
    cmd->add_option("--sog-sd", in.fit.sog_sd_kn,
                    fmt::format("standard error of a leg's mean SOG, knots, for legs without sog_sd (default {:g})",
                                d.sog_sd_kn))
        ->check(finite_range(1e-6, 10.0));
    cmd->add_option("--speed-sd", in.fit.speed_sd_kn,
                    fmt::format("how far one leg's speed through the water differs from the others', knots "
                                "(default {:g})",
                                d.speed_sd_kn))
        ->check(finite_range(1e-6, 10.0));
    cmd->add_option("--compass-sd", in.fit.compass_sd_deg,
                    fmt::format("standard error of a leg's compass course as steered and read, degrees (default {:g})",
                                d.compass_sd_deg))
        ->check(finite_range(1e-6, 30.0));
    return v;
}

void add_m_variation_option(CLI::App* cmd, GnssSwingInputs& in) {
    cmd->add_option("--m-variation", in.m_variation,
                    "standard error of the variation, degrees, reported with it (default: WMM's own figure for WMM, "
                    "else 0)")
        ->check(finite_range(0.0, 10.0));
}

GnssSwingRun run_gnss_swing(const std::string& input, const GnssSwingInputs& in,
                            const std::optional<GeoPosition>& where, std::optional<double> decimal_year,
                            const std::string& time_text) {
    GnssSwingRun run;
    if (!in.log.empty()) {
        run.log = find_gnss_legs(in.log, in.log_options);
        run.input = display_name(in.log);
        run.legs = run.log->legs;
        // The log's own time and place: its last leg's end, its legs' mean position.
        if (!run.log->spans.empty() && run.log->spans.back().end_s > 86400.0 * 365) run.unix_time_s = run.log->spans.back().end_s;
        double lat = 0, lon = 0;
        int n = 0;
        for (const GnssLogLegSpan& sp : run.log->spans)
            if (sp.latitude_deg && sp.longitude_deg) lat += *sp.latitude_deg, lon += *sp.longitude_deg, ++n;
        if (n > 0) run.position = GeoPosition{lat / n, lon / n};
    } else {
        run.input = display_name(input);
        const std::string text = read_input(input, 16u << 20);
        std::istringstream s(text);
        run.legs = read_gnss_legs_csv(s, run.input);
    }
    if (!time_text.empty())
        run.unix_time_s = with_option("--time", [&] { return unix_seconds(parse_utc_time(time_text)); });
    if (where) run.position = where;
    if (!decimal_year && run.unix_time_s)
        decimal_year = calendar::decimal_year(static_cast<std::int64_t>(*run.unix_time_s * 1000.0));
    const std::optional<double> m = in.m_variation >= 0 ? std::optional<double>(in.m_variation) : std::nullopt;
    run.variation = resolve_variation(in.variation, m, run.position, decimal_year.value_or(decimal_year_option("")),
                                      in.data_dir);
    run.options = in.fit;
    run.options.variation_deg = run.variation.deg;
    if (!in.reference.empty()) run.options.reference = parse_gnss_reference(in.reference, "--reference");
    try {
        run.swing = gnss_swing(run.legs, run.options);
    } catch (const InputError& e) {
        throw e.with_context(run.input, 0, "");
    }
    return run;
}

void add_gnss_log_options(CLI::App* cmd, GnssSwingInputs& in, CLI::Option* legs) {
    const GnssLogOptions d;
    CLI::Option* log = cmd->add_option("--log", in.log,
                                       "find the legs in this NMEA 0183 log (plain or gzip; - for stdin) of a ship "
                                       "without a gyro: compass HDG (or HDM with --hdm-uncorrected) and GNSS RMC or VTG "
                                       "(docs/gnss-swing.md, Legs from a log), instead of a legs file")
                           ->check(names_file());
    if (legs) log->excludes(legs);
    cmd->add_option("--heading-tolerance", in.log_options.heading_tolerance_deg,
                    fmt::format("with --log: every compass heading of a leg within this of the leg's mean, degrees "
                                "(default {:g})",
                                d.heading_tolerance_deg))
        ->check(finite_range(0.1, 45.0));
    cmd->add_option("--min-leg", in.log_options.min_duration_s,
                    fmt::format("with --log: a leg's least duration, seconds (default {:g})", d.min_duration_s))
        ->check(finite_range(1.0, 86400.0));
    cmd->add_option("--settle", in.log_options.settle_s,
                    fmt::format("with --log: seconds dropped after each turn (default {:g})", d.settle_s))
        ->check(finite_range(0.0, 3600.0));
    cmd->add_flag("--hdm-uncorrected", in.log_options.hdm_is_uncorrected,
                  "with --log: take HDM as the compass heading when the log has no HDG (a fluxgate's raw heading)");
    cmd->add_option("--compass-talker", in.log_options.compass_talker,
                    "with --log: only this talker's HDG/HDM, e.g. HC (default: the one with the most headings)");
}

std::vector<Observation> gnss_swing_observations(const GnssSwingRun& run) {
    std::vector<Observation> out;
    for (std::size_t i = 0; i < run.swing.legs.size(); ++i) {
        const GnssLegResult& l = run.swing.legs[i];
        const GnssLeg& in = run.legs.at(i);
        Observation o;
        o.compass_course_deg = l.compass_course_deg;
        o.deviation_deg = l.deviation_deg;
        o.m_deviation_deg = l.m_deviation_deg;
        o.has_m_deviation = true;
        o.line = l.line;
        o.source = "GNSS velocity circle";
        o.note = fmt::format("COG {} SOG {} kn, true heading {}, m {}°", format_course(Course::from_degrees(in.cog_deg), 2),
                             format_number(in.sog_kn, 3), format_course(Course::from_degrees(l.true_heading_deg), 2),
                             format_number(l.m_deviation_deg, 2));
        if (!in.note.empty()) o.note += "; " + in.note;
        out.push_back(std::move(o));
    }
    return out;
}

std::string gnss_swing_note(const GnssSwingRun& run) {
    const GnssSwing& g = run.swing;
    auto sd = [](const std::optional<double>& v, int decimals, const char* unit) {
        return v ? fmt::format(" ± {}{}", format_number(*v, decimals), unit) : std::string();
    };
    std::string t = fmt::format("GNSS swing (velocity circle, {} legs of {}): current set {}{} true, drift {}{} kn; "
                                "speed through the water {}{} kn; variation {} ({})",
                                g.legs.size(), run.input, format_course(Course::from_degrees(g.current.set_deg), 1),
                                sd(g.current.set_sd_deg, 1, "°"), format_number(g.current.drift_kn, 2),
                                sd(g.current.drift_sd_kn, 2, ""), format_number(g.speed_kn, 2), sd(g.speed_sd_kn, 2, ""),
                                format_correction(Correction::from_degrees(run.variation.deg), 2), run.variation.how);
    if (g.scatter_ratio) t += fmt::format("; scatter ratio {}", format_number(*g.scatter_ratio, 2));
    if (g.reference_check)
        t += fmt::format("; reference on {}: {} observed, {} from the circle ({} sd)",
                         format_course(Course::from_degrees(g.reference_check->reference.compass_course_deg)),
                         format_correction(Correction::from_degrees(g.reference_check->reference.deviation_deg), 2),
                         format_correction(Correction::from_degrees(g.reference_check->circle_deg), 2),
                         format_number(g.reference_check->z, 1, true));
    return t;
}

Runner add_swing_gnss(CLI::App* swing) {
    struct O {
        std::string input, lat, lon, date, output, time, legs_out;
        GnssSwingInputs in;
        int monte_carlo = 0;
        std::uint64_t seed = 1;
        int decimals = 2;
        double step = 15;
        bool json = false;
    };
    auto o = std::make_shared<O>();
    CLI::App* cmd = swing->add_subcommand(
        "gnss", "the swing without a gyro: deviation, current and speed from the GNSS velocity circle of the legs");
    CLI::Option* legs = cmd->add_option("LEGS", o->input,
                                        "legs CSV: header compass_course,cog,sog [,n,cog_sd,sog_sd,variation,note], one "
                                        "steady leg a line (docs/gnss-swing.md); - for stdin; or --log")
                            ->check(names_file());
    add_gnss_swing_options(cmd, o->in, true);
    add_gnss_log_options(cmd, o->in, legs);
    cmd->add_option("--time", o->time,
                    "when the swing was, ISO 8601 UTC, e.g. 2026-12-22T09:30:00Z (default: the log's last leg, else "
                    "none): written in the JSON, for observe cog --current-from to check the fit's age");
    cmd->add_option("--legs-out", o->legs_out,
                    "also write the legs (as read, or as found in --log) as a legs CSV to this file")
        ->check(names_file());
    add_m_variation_option(cmd, o->in);
    cmd->add_option("--lat", o->lat, "latitude of the swing (for --variation WMM): 54.5, 54°30'N");
    cmd->add_option("--lon", o->lon, "longitude of the swing (for --variation WMM): 18.7, 18°42'E");
    cmd->add_option("--date", o->date, "date for --variation WMM: YYYY-MM-DD or decimal year (default today)");
    cmd->add_option("--monte-carlo", o->monte_carlo,
                    "also redraw the legs from their stated errors N times and fit each (the spreads beside the "
                    "first-order standard errors)")
        ->check(CLI::Range(2, 1000000));
    cmd->add_option("--seed", o->seed, "random seed of --monte-carlo (default 1)");
    cmd->add_option("--decimals", o->decimals, "decimals of the text report's degrees and knots (default 2)")
        ->check(CLI::Range(0, 6));
    cmd->add_option("--step", o->step, "table step in degrees of compass course (default 15)")
        ->check(finite_range(0.1, 180.0));
    cmd->add_flag("--json", o->json, "print one JSON object (the contract in the README)");
    cmd->add_option("-o,--output", o->output, "write to this file (atomically) instead of standard output")
        ->check(names_file());
    describe(*cmd,
             "  binnacle swing gnss examples/gnss_legs.csv --variation 4.5E\n"
             "  binnacle swing gnss examples/gnss_legs.csv --variation 4.5E --reference 045,3.5E,0.3 --json\n"
             "  binnacle swing gnss legs.csv --variation WMM --lat 54.5 --lon 18.7 --date 2026-05-01 --monte-carlo 500\n"
             "  binnacle simulate gnss --current 70,0.8 --speed 6 --variation 4.5E | binnacle swing gnss - --variation 4.5E\n"
             "  binnacle swing gnss --log swing.nmea --variation WMM --legs-out legs.csv --json > circle.json\n"
             "Each leg: the means of one steady run at constant revolutions on one compass course (COG, SOG from the\n"
             "GNSS; n the samples' count, cog_sd and sog_sd their standard deviations). The legs' ground velocities\n"
             "lie on a circle of radius the speed through the water round the current: 5 legs at least, 8 for A..E\n"
             "with residuals, spread round the compass. Keep it in the record: binnacle swing record LEGS --gnss.\n");
    return [o, cmd]() {
        if (o->monte_carlo == 0 && cmd->count("--seed") > 0) throw InputError("only with --monte-carlo", "--seed");
        if (o->input.empty() == o->in.log.empty())
            throw InputError("give the legs file LEGS or --log FILE.nmea (one of them)", "swing gnss");
        const GnssSwingRun run =
            run_gnss_swing(o->input, o->in, optional_position(o->lat, o->lon),
                           o->date.empty() ? std::nullopt : std::optional<double>(decimal_year_option(o->date)), o->time);
        if (!o->legs_out.empty()) {
            std::ostringstream csv;
            write_gnss_legs_csv(csv, run.legs);
            write_output(o->legs_out, csv.str());
        }
        GnssSwingReport report;
        report.input = run.input;
        report.variation = run.variation;
        report.legs = run.legs;
        report.options = run.options;
        report.unix_time_s = run.unix_time_s;
        report.position = run.position;
        if (run.log) report.log = &*run.log;
        report.decimals = o->decimals;
        report.step_deg = o->step;
        if (o->monte_carlo > 0) {
            report.monte_carlo_seed = o->seed;
            try {
                report.monte_carlo = gnss_swing_monte_carlo(run.legs, run.options, run.swing, o->monte_carlo, o->seed);
            } catch (const InputError& e) {
                throw e.with_context("--monte-carlo", 0, "");
            }
        }
        write_output(o->output, o->json ? gnss_swing_json(run.swing, report).dump(2) + "\n"
                                        : gnss_swing_text(run.swing, report));
        return exit_ok;
    };
}

}  // namespace binnacle::cli
