// binnacle correct: the single-setting correction from a swing -- the corrector changes that bring B, C, D
// (and J) to zero or to targets, in the adjuster's units, and the table predicted after them
// (correction.hpp, docs/correctors.md §8).
#include <charconv>
#include <cmath>

#include <fmt/format.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/ship/correction.hpp"
#include "binnacle/sea/geomagnetism.hpp"
#include "binnacle/sea/latitude.hpp"
#include "commands.hpp"
#include "corrector_input.hpp"
#include "report.hpp"
#include "single_course_inputs.hpp"

namespace binnacle::cli {

namespace {

struct CorrectOptions {
    CompassTableOptions table;
    std::string field, at, date, data_dir;
    std::string correctors, geometry;
    std::string target_b = "0", target_c = "0", target_d;
    std::optional<double> target_j;
    std::optional<double> bar_change, bar_length;
    std::string bar_side;
    std::optional<double> vfi_ratio, heeling_j;
    bool no_spheres = false;
    double step = 15.0, limit = 3.0;
    bool json = false;
    std::string output, new_correctors;
};

/// "H,Z" in nT: two plain decimals (no exponent, no nan), H > 0.
EarthField parse_field(const std::string& text) {
    const auto comma = text.find(',');
    auto num = [&](std::string s, const char* name) {
        while (!s.empty() && s.front() == ' ') s.erase(s.begin());
        while (!s.empty() && s.back() == ' ') s.pop_back();
        double v = 0;
        const bool plain = !s.empty() && s.find_first_not_of("0123456789.+-") == std::string::npos;
        const char* first = s.data();
        if (plain && *first == '+') ++first;
        const auto [p, ec] = plain ? std::from_chars(first, s.data() + s.size(), v)
                                   : std::from_chars_result{s.data(), std::errc::invalid_argument};
        if (!plain || ec != std::errc{} || p != s.data() + s.size() || !std::isfinite(v))
            throw InputError(fmt::format("\"{}\" is not a number of nT", s.substr(0, 30)), "--field", 0, name);
        return v;
    };
    if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos)
        throw InputError(fmt::format("expected H,Z in nT (e.g. 18000,45000), got \"{}\"", text.substr(0, 40)),
                         "--field");
    EarthField f{num(text.substr(0, comma), "H"), num(text.substr(comma + 1), "Z")};
    if (!(f.H > 0.0 && f.H <= 1e5))
        throw InputError("H must be a positive number of nT below 100000", "--field", 0, "H");
    if (std::fabs(f.Z) > 1e5) throw InputError("|Z| must be below 100000 nT", "--field", 0, "Z");
    return f;
}

double parse_target(const std::string& text, const std::string& option) {
    return with_option(option, [&] { return Correction::parse(text).radians(); });
}

nlohmann::ordered_json opt(const std::optional<double>& v) {
    return v ? number_or_null(*v) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json instruction_json(const CorrectorInstruction& i) {
    nlohmann::ordered_json j;
    j["corrector"] = i.corrector;
    j["changed"] = i.changed;
    j["action"] = i.action;
    j["before"] = i.before;
    j["after"] = i.after;
    j["count"] = i.count ? nlohmann::ordered_json(*i.count) : nlohmann::ordered_json(nullptr);
    j["direction"] = i.direction;
    j["depth_m"] = opt(i.depth_m);
    j["depth_cm"] = opt(i.depth_cm);
    j["radius_m"] = opt(i.radius_m);
    j["distance_m"] = opt(i.distance_m);
    j["distance_cm"] = opt(i.distance_cm);
    j["length_m"] = opt(i.length_m);
    j["length_in"] = opt(i.length_in);
    j["reversed"] = i.reversed;
    j["emptied"] = i.emptied;
    return j;
}

std::string record_argument(const CorrectorState& c) {
    return fmt::format("{};{};{};{}", c.kind, c.count ? std::to_string(*c.count) : std::string(), c.side, c.position);
}

}  // namespace

Runner add_correct(CLI::App& app) {
    auto o = std::make_shared<CorrectOptions>();
    CLI::App* cmd = app.add_subcommand(
        "correct",
        "the single-setting correction from a swing: the changes of the spheres, the Flinders bar, the heeling "
        "magnet and the B and C magnets that bring D, J, B and C to zero (or to targets), and the table after them");
    o->table.add_to(*cmd, true);
    auto* field = cmd->add_option("--field", o->field,
                                  "the Earth's field where the swing was made: H,Z in nT (Z positive down), "
                                  "e.g. 18000,45000");
    auto* at = cmd->add_option("--at", o->at,
                               "instead of --field: the position of the swing, LAT,LON (the field from WMM2025)");
    field->excludes(at);
    cmd->add_option("--date", o->date, "with --at: the swing's date, YYYY-MM-DD or a decimal year (default today)")
        ->needs(at);
    cmd->add_option("--data-dir", o->data_dir, "with --at: directory of wmm2025.wmm (default $BINNACLE_DATA, else the shipped data)")
        ->needs(at)->check(names_file());
    cmd->add_option("--correctors", o->correctors,
                    "the correctors as they were during the swing: JSON (examples/correctors.json), or - for stdin")
        ->required();
    cmd->add_option("--geometry", o->geometry,
                    "the binnacle: magnet moments, sphere iron, bar constant and the tray and sphere limits: JSON "
                    "(examples/binnacle_geometry.json), or -")
        ->required();
    cmd->add_option("--target-b", o->target_b, "the B wanted after the correction, degrees (default 0)");
    cmd->add_option("--target-c", o->target_c, "the C wanted, degrees (default 0)");
    auto* td = cmd->add_option("--target-d", o->target_d, "the D wanted, degrees (default 0)");
    cmd->add_option("--target-j", o->target_j, "the heeling coefficient J wanted, degrees per degree (default 0)")
        ->check(finite_range(-1.0, 1.0));
    auto* bc = cmd->add_option("--bar-change", o->bar_change,
                               "change the Flinders bar's effect c by this (dimensionless; the c_change of "
                               "`binnacle latitude --json`)")
                   ->check(finite_range(-1.0, 1.0));
    auto* bl = cmd->add_option("--bar-length", o->bar_length, "instead: the bar wanted, length in metres (0: no bar)")
                   ->check(finite_range(0.0, 3.0));
    cmd->add_option("--bar-side", o->bar_side, "with --bar-length: forward or aft (default: the present side, else forward)")
        ->check(CLI::IsMember({"forward", "aft"}))
        ->needs(bl);
    bc->excludes(bl);
    auto* vfi = cmd->add_option("--vfi-ratio", o->vfi_ratio,
                                "heeling data: the vertical force aboard over ashore, read upright with the present "
                                "correctors (mean of opposite headings)")
                    ->check(finite_range(0.01, 3.0));
    auto* hj = cmd->add_option("--heeling-J", o->heeling_j,
                               "heeling data instead: the heeling coefficient J found with the present correctors, "
                               "degrees of deviation per degree of heel")
                   ->check(finite_range(-5.0, 5.0));
    vfi->excludes(hj);
    cmd->add_flag("--no-spheres", o->no_spheres, "leave the spheres as they are (D is not corrected)")->excludes(td);
    cmd->add_option("--step", o->step, "table course step, degrees; must divide 360 (default 15)");
    cmd->add_option("--limit", o->limit, "largest acceptable deviation, degrees (default 3)")
        ->check(finite_range(0.1, 45.0));
    cmd->add_flag("--json", o->json, "print JSON");
    cmd->add_option("-o,--output", o->output, "write to this file (atomically) instead of standard output")->check(names_file());
    cmd->add_option("--new-correctors", o->new_correctors,
                    "also write the new corrector state to this JSON file (the next run's --correctors)")
        ->check(names_file());
    describe(*cmd,
             "  # the swing's coefficients and λ, the correctors during the swing, the binnacle\n"
             "  binnacle correct --coefficients 0.4,6.5,-4.2,3.8,0.3 --lambda 0.93 --field 18000,45000 \\\n"
             "      --correctors examples/correctors.json --geometry examples/binnacle_geometry.json \\\n"
             "      --vfi-ratio 0.98 --new-correctors after.json\n"
             "  # from `binnacle analyze --json`, at the swing's place (WMM2025), D left as it is, B to 0.5°E\n"
             "  binnacle correct --record analysis.json --at \"54°21'N,18°39'E\" --date 2026-11-28 --no-spheres \\\n"
             "      --target-b 0.5E --correctors examples/correctors.json --geometry examples/binnacle_geometry.json\n"
             "  # with the Flinders bar change from `binnacle latitude` (flinders_bar.c_change)\n"
             "  binnacle correct --coefficients 0.4,6.5,-4.2,3.8,0.3 --lambda 0.93 --field 18000,45000 \\\n"
             "      --bar-change 0.012 --correctors examples/correctors.json --geometry "
             "examples/binnacle_geometry.json --json\n");
    return [o]() {
        // --- inputs, all checked before anything is computed ------------------------------------------
        const CompassTable table = o->table.load(true);
        const std::string table_source = o->table.record.empty() ? "--coefficients" : display_name(o->table.record);
        if (o->correctors == "-" && o->geometry == "-")
            throw InputError("only one of --correctors and --geometry can be read from standard input", "--geometry");
        if (!o->new_correctors.empty() && !o->output.empty() && o->new_correctors == o->output)
            throw InputError("--new-correctors and -o name the same file", "--new-correctors");
        if (!std::isfinite(o->step) || o->step < 0.1 || o->step > 180.0 ||
            std::fabs(360.0 / o->step - std::round(360.0 / o->step)) > 1e-9 * (360.0 / o->step))
            throw InputError(fmt::format("the table step {} does not divide 360° into whole steps (try 5, 10 or 15)",
                                         o->step),
                             "--step");
        CorrectionRequest req;
        req.coefficients = table.coefficients;
        req.lambda = table.lambda;
        std::string field_text;
        if (!o->field.empty()) {
            req.field = parse_field(o->field);
            field_text = "given with --field";
        } else if (!o->at.empty()) {
            const GeoPosition pos = parse_position(o->at, "--at");
            const double t = o->date.empty() ? today_decimal_year()
                                             : with_option("--date", [&] { return parse_decimal_year(o->date); });
            const GeomagneticModel model("wmm2025", o->data_dir.empty() ? GeomagneticModel::default_data_dir()
                                                                        : o->data_dir);
            if (!model.valid_at(t))
                throw InputError(fmt::format("date {:.4f} is outside {}'s validity {:.1f}–{:.1f}", t, model.name(),
                                             model.min_time(), model.max_time()),
                                 "--date");
            req.field = with_option("--at", [&] { return earth_field_at(model, pos, t); });
            field_text = fmt::format("{} at {}, {:.2f}", model.name(), format_position(pos), t);
        } else {
            throw InputError("the Earth's field is needed: give --field H,Z (nT) or --at LAT,LON", "--field");
        }
        req.present = load_corrector_settings(o->correctors);
        const BinnacleGeometry geo = load_binnacle_geometry(o->geometry);
        req.target_B = parse_target(o->target_b, "--target-b");
        req.target_C = parse_target(o->target_c, "--target-c");
        req.target_D = o->target_d.empty() ? 0.0 : parse_target(o->target_d, "--target-d");
        if (o->target_j && !o->vfi_ratio && !o->heeling_j)
            throw InputError("a target J needs the heeling data: give --vfi-ratio or --heeling-J", "--target-j");
        req.target_J = o->target_j.value_or(0.0);
        req.correct_spheres = !o->no_spheres;
        req.bar_c_change = o->bar_change;
        if (o->bar_length) {
            const std::optional<BarSide> side = o->bar_side == "aft"       ? std::optional(BarSide::aft)
                                                : o->bar_side == "forward" ? std::optional(BarSide::forward)
                                                                           : std::nullopt;
            req.bar = wanted_bar(*o->bar_length, side, req.present.bar);
        }
        req.vertical_force_ratio = o->vfi_ratio;
        req.heeling_J = o->heeling_j;

        // --- the correction -------------------------------------------------------------------------------
        CorrectionResult res;
        const std::string cs = display_name(o->correctors), gs = display_name(o->geometry);
        try {
            res = correct_from_swing(req, geo.geometry, geo.limits, o->step, o->limit);
        } catch (const InputError& e) {
            const InputError a = attribute_to_files(e, cs, gs);
            if (!a.source().empty()) throw a;
            const std::string& f = e.field();
            const std::string src = f.rfind("coefficients", 0) == 0 ? table_source
                                    : f == "lambda"                 ? (o->table.lambda || o->table.record.empty()
                                                                           ? std::string("--lambda")
                                                                           : table_source)
                                    : f.rfind("field", 0) == 0      ? (o->field.empty() ? "--at" : "--field")
                                    : f == "target_B"               ? "--target-b"
                                    : f == "target_C"               ? "--target-c"
                                    : f == "target_D"               ? "--target-d"
                                    : f == "vertical_force_ratio"   ? "--vfi-ratio"
                                    : f == "heeling_J"              ? "--heeling-J"
                                    : f == "c_change"               ? "--bar-change"
                                    : f == "bar_c_change"           ? "--bar-change"
                                    : f.rfind("bar_wanted", 0) == 0 ? "--bar-length"
                                    : f == "target_J"               ? "--target-j"
                                    : f == "table_step"             ? "--step"
                                    : f == "limit"                  ? "--limit"
                                                                    : "";
            throw InputError(e.reason(), src, 0, src.empty() ? f : std::string());
        }
        const auto states = corrector_states(res.settings);

        // --- output ---------------------------------------------------------------------------------------
        std::string text;
        if (o->json) {
            nlohmann::ordered_json j;
            j["field"] = {{"H", number_or_null(req.field.H)}, {"Z", number_or_null(req.field.Z)}, {"source", field_text}};
            j["before"] = {{"coefficients", to_json(to_degrees(res.before))},
                           {"lambda", number_or_null(res.lambda_before)},
                           {"J", opt(res.J_before)}};
            j["targets"] = {{"B", number_or_null(rad_to_deg(req.target_B))},
                            {"C", number_or_null(rad_to_deg(req.target_C))},
                            {"D", req.correct_spheres ? number_or_null(rad_to_deg(req.target_D))
                                                      : nlohmann::ordered_json(nullptr)},
                            {"J", (req.vertical_force_ratio || req.heeling_J) ? number_or_null(req.target_J)
                                                                              : nlohmann::ordered_json(nullptr)}};
            j["present_correctors"] = corrector_settings_json(req.present);
            j["correctors"] = corrector_settings_json(res.settings);
            auto ins = nlohmann::ordered_json::array();
            for (const auto& i : res.instructions) ins.push_back(instruction_json(i));
            j["instructions"] = ins;
            nlohmann::ordered_json after;
            after["coefficients"] = to_json(to_degrees(res.after));
            after["exact_coefficients"] = {{"A", number_or_null(res.after.A)}, {"B", number_or_null(res.after.B)},
                                           {"C", number_or_null(res.after.C)}, {"D", number_or_null(res.after.D)},
                                           {"E", number_or_null(res.after.E)}};
            after["lambda"] = number_or_null(res.lambda_after);
            after["J"] = opt(res.J_after);
            after["vertical_force_ratio"] = opt(res.vertical_force_ratio_after);
            after["target_vertical_force_ratio"] = number_or_null(res.target_vertical_force_ratio);
            j["after"] = after;
            j["largest_deviation"] = {{"deviation", number_or_null(res.largest.deviation_deg)},
                                      {"compass_course", number_or_null(res.largest.compass_course_deg)},
                                      {"limit", number_or_null(res.largest.limit_deg)},
                                      {"within_limit", res.largest.within_limit}};
            j["table"] = table_json(res.table);
            auto rec = nlohmann::ordered_json::array();
            for (const auto& c : states)
                rec.push_back({{"kind", c.kind},
                               {"count", c.count ? nlohmann::ordered_json(*c.count) : nlohmann::ordered_json(nullptr)},
                               {"side", c.side},
                               {"position", c.position}});
            j["record_correctors"] = rec;
            j["warnings"] = res.warnings;
            text = j.dump(2) + "\n";
        } else {
            const CoefficientsDeg b = to_degrees(res.before), a = to_degrees(res.after);
            text += fmt::format("Correction from the swing (exact model): H {:.0f} nT, Z {:.0f} nT ({})\n", req.field.H,
                                req.field.Z, field_text);
            auto line = [&](const char* label, const CoefficientsDeg& k, double lam, const std::optional<double>& J) {
                return fmt::format("  {:<8}A {:>7}  B {:>7}  C {:>7}  D {:>7}  E {:>7}   λ {}{}\n", label,
                                   format_number(k.A, 2, true) + "°", format_number(k.B, 2, true) + "°",
                                   format_number(k.C, 2, true) + "°", format_number(k.D, 2, true) + "°",
                                   format_number(k.E, 2, true) + "°", format_number(lam, 4),
                                   J ? "   J " + format_number(*J, 4, true) : std::string());
            };
            text += line("swing", b, res.lambda_before, res.J_before);
            text += fmt::format("  target           B {:>7}  C {:>7}  D {:>7}{}\n", deg(req.target_B), deg(req.target_C),
                                req.correct_spheres ? deg(req.target_D) : std::string("(as is)"),
                                (req.vertical_force_ratio || req.heeling_J)
                                    ? "                  J " + format_number(req.target_J, 4, true)
                                    : std::string());
            text += "\nWhat to do, in this order:\n";
            int n = 0;
            for (const auto& i : res.instructions) {
                text += fmt::format("  {}. {}: {}\n", ++n, i.corrector, i.action);
                if (i.changed) text += fmt::format("     now: {}\n     then: {}\n", i.before, i.after);
            }
            if (req.vertical_force_ratio || req.heeling_J)
                text += fmt::format("  Check: upright, the vertical force instrument should read {} × its shore value "
                                    "(λ′(1 − D′), for J = 0).\n",
                                    format_number(res.target_vertical_force_ratio, 4));
            else
                text += "  (no heeling data: --vfi-ratio or --heeling-J to correct the heeling error)\n";
            text += "\nPredicted after the correction (exact model):\n";
            text += line("after", a, res.lambda_after, res.J_after);
            text += fmt::format("\nResidual deviation table (every {:g}° of compass course)\n", o->step);
            text += format_table_text(res.table, TableEntry::compass);
            text += largest_text(res.largest) + "\n";
            for (const auto& w : res.warnings) text += "WARNING: " + w + "\n";
            text += "Swing the ship after the correction to check the table: the prediction is the corrector model's "
                    "(docs/correctors.md), which leaves out the correctors' induction of one another.\n";
            text += "\nFor the record (binnacle swing record … --corrector):\n";
            for (const auto& c : states) text += fmt::format("  --corrector \"{}\"\n", record_argument(c));
        }
        std::string settings_text;
        if (!o->new_correctors.empty()) settings_text = corrector_settings_json(res.settings).dump(2) + "\n";
        if (!o->new_correctors.empty()) write_output(o->new_correctors, settings_text);
        write_output(o->output, text);
        return exit_ok;
    };
}

}  // namespace binnacle::cli
