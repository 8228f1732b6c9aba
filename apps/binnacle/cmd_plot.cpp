// binnacle plot curve|napier|accuracy|history|gnss: the pictures adjusters use, as SVG (docs/pictures.md).
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "binnacle/core/analysis.hpp"
#include "binnacle/core/angle.hpp"
#include "binnacle/core/gnss_swing.hpp"
#include "binnacle/render/pictures.hpp"
#include "binnacle/record/record.hpp"
#include "binnacle/core/swing_csv.hpp"
#include "commands.hpp"
#include "single_course_inputs.hpp"

namespace binnacle::cli {

namespace {

struct PlotOptions {
    // TABLE: the compass record, or the coefficients, or (curve, napier) the fit of --swing.
    std::string vessel, compass, db, coefficients;
    std::optional<double> lambda;
    std::string swing;
    double limit = 3.0;
    double m_delta = 0.5, m_hk = 0.01, m_h = 0.01, m_lambda = 0.01;  // as `binnacle accuracy`
    std::string course;
    std::string title, output;
};

void add_table_options(CLI::App* cmd, PlotOptions& o, bool swing_fit) {
    auto* v = cmd->add_option("--vessel", o.vessel,
                              "the table of this vessel's latest full adjustment in the compass record (id, IMO number "
                              "or name)");
    cmd->add_option("--compass", o.compass, "the compass (name or id; default the vessel's only or standard compass)")
        ->needs(v);
    add_db_option(cmd, o.db);
    auto* c = cmd->add_option("--coefficients", o.coefficients,
                              std::string("instead of --vessel: the table's A,B,C,D,E in degrees (E/W accepted)") +
                                  (swing_fit ? "; without either, the table fitted to --swing"
                                             : "; without either, an ideal compass (all 0)"));
    c->excludes(v);
    cmd->add_option("--lambda", o.lambda, "the shielding factor λ (with --coefficients, or instead of the record's)")
        ->check(finite_range(0.05, 3.0));
}

void add_common(CLI::App* cmd, PlotOptions& o) {
    cmd->add_option("--title", o.title, "the picture's title (default: what it shows, and of which table)");
    cmd->add_option("-o,--output", o.output, "write the SVG to this file (atomically) instead of standard output")->check(names_file());
}

std::vector<Observation> read_swing(const std::string& name) {
    const std::string text = read_input(name);
    std::istringstream in(text);
    return read_swing_csv(in, display_name(name));
}

struct LoadedTable {
    CompassTable table;
    bool lambda_known = false;
    std::string source;       ///< the input that described the ship, for messages
    std::string description;  ///< for titles and notes
};

/// The table of the compass's latest full adjustment, λ optional (the curve pictures do not need it).
LoadedTable record_table(const PlotOptions& o) {
    const RecordTable rt = load_record_table(o.db, o.vessel, o.compass, o.lambda, true, "--vessel", false);
    LoadedTable t;
    t.table = rt.table;
    t.lambda_known = rt.lambda_known;
    t.source = "--vessel";
    t.description = fmt::format("{}, {} compass, table of {}", rt.vessel.name, rt.compass.name, rt.adjustment.date);
    return t;
}

/// TABLE for curve and napier: the record, the coefficients, or the fit of the swing.
LoadedTable curve_table(const PlotOptions& o, const std::vector<Observation>& obs) {
    if (!o.vessel.empty()) return record_table(o);
    LoadedTable t;
    if (!o.coefficients.empty()) {
        t.table.coefficients = from_degrees(parse_coefficient_list(o.coefficients, "--coefficients"));
        if (o.lambda) t.table.lambda = *o.lambda, t.lambda_known = true;
        t.source = "--coefficients";
        t.description = "table of --coefficients";
        return t;
    }
    if (o.swing.empty())
        throw InputError("no table: give --vessel (the compass record), --coefficients A,B,C,D,E, or --swing CSV to fit "
                         "one",
                         "--coefficients");
    t.source = display_name(o.swing);
    const SwingAnalysis an = blame(t.source, [&] { return analyze_swing(obs); });
    t.table.coefficients = an.coefficients;
    if (o.lambda) t.table.lambda = *o.lambda, t.lambda_known = true;
    else if (an.lambda) t.table.lambda = an.lambda->lambda, t.lambda_known = true;
    t.description = o.swing == "-" ? std::string("table fitted to the swing") : "table fitted to " + t.source;
    return t;
}

TableLabel label_of(const LoadedTable& t, const std::string& title) {
    TableLabel l;
    l.title = title;
    if (t.lambda_known) l.lambda = t.table.lambda;
    l.note = t.description;
    return l;
}

int run_curve(const PlotOptions& o, bool napier) {
    std::vector<Observation> obs;
    if (!o.swing.empty()) obs = read_swing(o.swing);
    const LoadedTable t = curve_table(o, obs);
    return blame(t.source, [&] {
        std::string title = o.title;
        if (title.empty()) {
            title = napier ? "Napier diagram: " : "Deviation curve: ";
            title += t.description;
            if (!obs.empty() && t.source != display_name(o.swing)) title += ", observations of " + display_name(o.swing);
            else if (!obs.empty()) title += ", and its observations";
        }
        std::string svg;
        if (napier) {
            NapierPictureOptions p;
            p.label = label_of(t, title);
            svg = napier_diagram_svg(t.table.coefficients, obs, p);
        } else {
            CurvePictureOptions p;
            p.label = label_of(t, title);
            if (o.limit > 0) p.limit_deg = o.limit;
            else p.limit_deg.reset();
            svg = deviation_curve_svg(t.table.coefficients, obs, p);
        }
        write_output(o.output, svg);
        return exit_ok;
    });
}

int run_accuracy(const PlotOptions& o) {
    LoadedTable t;
    if (!o.vessel.empty()) {
        const RecordTable r = load_record_table(o.db, o.vessel, o.compass, o.lambda, true);
        t.table = r.table;
        t.source = "--vessel";
        const Vessel v = r.record->find_vessel(o.vessel);
        t.description = fmt::format("{}, {} compass, table of {}", v.name, r.compass.name, r.adjustment.date);
    } else if (!o.coefficients.empty()) {
        t.table.coefficients = from_degrees(parse_coefficient_list(o.coefficients, "--coefficients"));
        t.table.lambda = o.lambda.value_or(1.0);
        t.source = "--coefficients";
        t.description = o.lambda ? "table of --coefficients" : "table of --coefficients, \u03bb 1 (no --lambda)";
    } else {
        t.table.lambda = o.lambda.value_or(1.0);
        t.source = "--lambda";
        t.description = "an ideal compass (A\u2026E 0), as in the seed";
    }
    AccuracyPictureOptions p;
    if (!o.course.empty()) p.observed_course_deg = with_option("--course", [&] { return Course::parse(o.course).degrees(); });
    p.title = o.title;
    p.note = t.description;
    ActualizeErrors e;
    e.m_delta_deg = o.m_delta;
    e.m_hk = o.m_hk;
    e.m_h = o.m_h;
    e.m_lambda = o.m_lambda;
    return blame(t.source, [&] {
        write_output(o.output, accuracy_svg(t.table, e, p));
        return exit_ok;
    });
}

struct GnssPlotOptions {
    std::string legs, variation, reference, title, output;
    std::optional<double> exaggeration;
};

/// `plot gnss`: the velocity-circle swing of the legs (core/gnss_swing.hpp), drawn.
int run_gnss(const GnssPlotOptions& o) {
    const std::string source = display_name(o.legs);
    const std::string text = read_input(o.legs);
    std::istringstream in(text);
    const std::vector<GnssLeg> legs = read_gnss_legs_csv(in, source);
    GnssSwingOptions so;
    so.variation_deg = with_option("--variation", [&] { return Correction::parse(o.variation).degrees(); });
    if (!o.reference.empty()) so.reference = parse_gnss_reference(o.reference, "--reference");
    return blame(source, [&] {
        const GnssSwing sw = [&] {
            try {
                return gnss_swing(legs, so);
            } catch (const InputError& e) {
                throw e.with_context(source, 0, "");  // "3 legs: …" names the legs' file
            }
        }();
        VelocityCirclePictureOptions p;
        p.title = o.title.empty() ? (o.legs == "-" ? std::string("GNSS swing: the velocity circle")
                                                   : "GNSS swing: the velocity circle of " + source)
                                  : o.title;
        p.note = fmt::format("variation {}{}", format_correction(Correction::from_degrees(so.variation_deg), 1),
                             so.reference ? fmt::format(", reference {} on {}",
                                                        format_correction(Correction::from_degrees(so.reference->deviation_deg), 1),
                                                        format_course(Course::from_degrees(so.reference->compass_course_deg), 0))
                                          : std::string());
        p.swing_options = so;
        p.residual_exaggeration = o.exaggeration;
        write_output(o.output, velocity_circle_svg(sw, legs, p));
        return exit_ok;
    });
}

int run_history(const PlotOptions& o) {
    const Record r(record_path(o.db), Record::Mode::read_only);
    const Vessel v = r.find_vessel(o.vessel);
    const Compass c = r.find_compass(v.id, o.compass);
    HistoryPictureOptions p;
    p.title = o.title.empty() ? fmt::format("History of B and C: {}, {} compass", v.name, c.name) : o.title;
    p.note = fmt::format("{}{}, {} compass", v.name, v.imo.empty() ? std::string() : " (IMO " + v.imo + ")", c.name);
    const std::string svg = history_svg(r.adjustments(c.id), r.actualizations(c.id), p);
    write_output(o.output, svg);
    return exit_ok;
}

}  // namespace

Runner add_plot(CLI::App& app) {
    CLI::App* cmd = app.add_subcommand("plot", "the pictures adjusters use, as SVG: curve, napier, accuracy, history, gnss");
    cmd->require_subcommand(1);
    describe(*cmd,
             "  binnacle plot curve --swing examples/swing.csv -o curve.svg          # the fitted curve and its data\n"
             "  binnacle plot curve --vessel 9074729 --swing new-swing.csv           # the table against a new swing\n"
             "  binnacle plot napier --coefficients 0.29,1.02,-1.13,1.28,0.35 -o napier.svg\n"
             "  binnacle plot accuracy --vessel 9074729 --course 045 -o accuracy.svg\n"
             "  binnacle plot history --vessel 9074729 -o history.svg\n"
             "  binnacle plot gnss examples/gnss_legs.csv --variation 4.5E -o circle.svg\n"
             "  cat swing.csv | binnacle plot curve --swing -                        # the swing from standard input\n");

    auto oc = std::make_shared<PlotOptions>();
    CLI::App* curve = cmd->add_subcommand("curve", "the exact deviation curve of the table, with the observations and their "
                                                   "residuals, and the ±limit band");
    add_table_options(curve, *oc, true);
    curve->add_option("--swing", oc->swing, "the observations: a swing CSV as `binnacle analyze` reads it, - for stdin")->check(names_file());
    curve->add_option("--limit", oc->limit, "the ±limit band, degrees (default 3; 0: none)")->check(finite_range(0.0, 90.0));
    add_common(curve, *oc);
    describe(*curve,
             "  binnacle plot curve --swing examples/swing.csv -o curve.svg\n"
             "  binnacle plot curve --coefficients 0.29,1.02,-1.13,1.28,0.35 --lambda 0.922 --limit 2\n"
             "  binnacle plot curve --vessel 9074729 --swing - < todays-swing.csv > curve.svg\n");

    auto on = std::make_shared<PlotOptions>();
    CLI::App* napier = cmd->add_subcommand("napier", "the Napier diagram of the table, with the observations");
    add_table_options(napier, *on, true);
    napier->add_option("--swing", on->swing, "the observations: a swing CSV, - for stdin")->check(names_file());
    add_common(napier, *on);
    describe(*napier,
             "  binnacle plot napier --swing examples/swing.csv -o napier.svg\n"
             "  binnacle plot napier --coefficients 0.29,1.02,-1.13,1.28,0.35\n");

    auto oa = std::make_shared<PlotOptions>();
    CLI::App* accuracy = cmd->add_subcommand("accuracy", "m_ΔB and m_ΔC of the single-course method by compass course "
                                                         "(the seed's Fig. 1)");
    add_table_options(accuracy, *oa, false);
    accuracy->add_option("--m-delta", oa->m_delta, "standard error of the deviation, degrees (default 0.5)")
        ->check(finite_range(0.0, 30.0));
    accuracy->add_option("--m-hk", oa->m_hk, "relative standard error of H_k (default 0.01)")->check(finite_range(0.0, 0.5));
    accuracy->add_option("--m-h", oa->m_h, "relative standard error of H (default 0.01)")->check(finite_range(0.0, 0.5));
    accuracy->add_option("--m-lambda", oa->m_lambda, "relative standard error of λ (default 0.01)")
        ->check(finite_range(0.0, 0.5));
    accuracy->add_option("--course", oa->course, "mark this compass course (e.g. the leading line's)");
    add_common(accuracy, *oa);
    describe(*accuracy,
             "  binnacle plot accuracy -o fig1.svg                                    # the seed's Fig. 1\n"
             "  binnacle plot accuracy --vessel 9074729 --course 045 --m-delta 0.3\n"
             "  binnacle plot accuracy --coefficients 0.29,1.02,-1.13,1.28,0.35 --lambda 0.922 --m-lambda 0.005\n");

    auto oh = std::make_shared<PlotOptions>();
    CLI::App* history = cmd->add_subcommand("history", "B and C of one compass over the years, from the compass record");
    history->add_option("--vessel", oh->vessel, "the vessel (id, IMO number or name)")->required();
    history->add_option("--compass", oh->compass, "the compass (name or id; default the vessel's only or standard compass)");
    add_db_option(history, oh->db);
    add_common(history, *oh);
    describe(*history, "  binnacle plot history --vessel 9074729 -o history.svg\n"
                       "  binnacle plot history --vessel Example --compass steering --db ship.db\n");

    auto og = std::make_shared<GnssPlotOptions>();
    CLI::App* gnss = cmd->add_subcommand("gnss", "the velocity circle of a GNSS swing (no gyro): the legs' ground "
                                                 "velocities, the current, the true headings, the residuals, and the "
                                                 "legs' deviations with the fitted curve");
    gnss->add_option("LEGS", og->legs, "the legs as `binnacle swing gnss` reads them: CSV with compass_course,cog,sog "
                                       "(optional n, cog_sd, sog_sd, variation, note), - for stdin")
        ->required()
        ->check(names_file());
    gnss->add_option("--variation", og->variation, "magnetic variation for legs without their own, e.g. 4.5E, 2W, -1.5")
        ->required();
    gnss->add_option("--reference", og->reference,
                     "a deviation observed directly on one compass course: KK,DEV[,SD], e.g. 090,1.5E,0.3 (checked "
                     "against the circle, then used in the fit)");
    gnss->add_option("--exaggeration", og->exaggeration,
                     "draw the residual arrows this many times longer (default: the largest about a tenth of the "
                     "circle's radius)")
        ->check(finite_range(0.001, 1000.0));
    gnss->add_option("--title", og->title, "the picture's title (default: what it shows, and of which legs)");
    gnss->add_option("-o,--output", og->output, "write the SVG to this file (atomically) instead of standard output")
        ->check(names_file());
    describe(*gnss,
             "  binnacle plot gnss examples/gnss_legs.csv --variation 4.5E -o circle.svg\n"
             "  binnacle plot gnss legs.csv --variation 3W --reference 090,1.5E,0.3 --exaggeration 20 -o circle.svg\n"
             "  cat legs.csv | binnacle plot gnss - --variation -2.5 > circle.svg\n");

    return [=]() -> int {
        if (gnss->parsed()) return run_gnss(*og);
        if (curve->parsed()) return run_curve(*oc, false);
        if (napier->parsed()) return run_curve(*on, true);
        if (accuracy->parsed()) return run_accuracy(*oa);
        if (history->parsed()) return run_history(*oh);
        return exit_failure;
    };
}

}  // namespace binnacle::cli
