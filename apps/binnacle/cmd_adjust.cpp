// binnacle adjust: Airy's method, guided, course by course, resumable from a session file
// (docs/adjustment.md); --simulate plays the adjuster on a simulated ship.
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>

#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

#include "binnacle/ship/adjustment.hpp"
#include "binnacle/ship/adjustment_session.hpp"
#include "binnacle/system/atomic_file.hpp"
#include "binnacle/core/angle.hpp"
#include "binnacle/simulation/simulated_adjuster.hpp"
#include "binnacle/core/table.hpp"
#include "commands.hpp"
#include "ship_input.hpp"

namespace binnacle::cli {

namespace {

struct AdjustCliOptions {
    std::string session;
    std::vector<std::string> steps;
    std::string plan;
    double lambda = 0;
    double sigma = 0.3;
    std::string prior;
    double limit = 3.0;
    double tolerance = 1.0;
    bool south = false;
    std::string spheres;
    bool finish = false;
    bool json = false;
    std::string input;  // stdin by default
    CLI::Option* input_opt = nullptr;  // given: read even with --finish
    // --simulate
    std::string simulate;
    std::uint64_t seed = 1;
    double reading_sd = 0.3, setting_sd = 0.1, vfi_sd = 0.005;
    bool vfi = false;
    CLI::Option *lambda_opt = nullptr, *sigma_opt = nullptr, *prior_opt = nullptr, *plan_opt = nullptr,
                *limit_opt = nullptr, *south_opt = nullptr, *tolerance_opt = nullptr,
                *spheres_opt = nullptr;
};

std::vector<CardinalPoint> parse_plan(const std::string& text) { return parse_adjust_plan(text, "--plan"); }

/// The session from the options (a new session) or from its file (resumed): the settings, the plan and the
/// readings so far, replayed.
struct LoadedSession {
    AdjustOptions options;
    std::vector<CardinalPoint> plan;
    std::vector<AdjustReading> readings;
    bool exists = false;
};

AdjustOptions options_from_cli(const AdjustCliOptions& o) {
    AdjustOptions a;
    if (o.lambda_opt->count()) a.lambda = o.lambda;
    a.sigma_deg = o.sigma;
    if (!o.prior.empty()) a.prior = parse_coefficient_list(o.prior, "--prior");
    a.limit_deg = o.limit;
    a.tolerance_deg = o.tolerance;
    a.z_sign = o.south ? -1 : +1;
    if (o.spheres == "athwartship") a.spheres = SphereLine::athwartship;
    else if (o.spheres == "fore-and-aft") a.spheres = SphereLine::fore_and_aft;
    return a;
}

LoadedSession load_session(const AdjustCliOptions& o) {
    LoadedSession s;
    s.options = options_from_cli(o);
    s.plan = o.plan.empty() ? std::vector<CardinalPoint>{} : parse_plan(o.plan);
    if (o.session.empty()) return s;
    struct stat st{};
    if (::stat(o.session.c_str(), &st) != 0) {
        if (errno == ENOENT) return s;
        throw InputError(fmt::format("cannot read: {}", std::strerror(errno)), o.session);
    }
    // An empty file (made by hand to name the session) is a new session: its header is written first, or
    // the readings appended to it would make a file the next run refuses.
    if (st.st_size == 0) return s;
    s.exists = true;
    const AdjustSessionFile f = read_adjust_session(read_input(o.session, 4u << 20), o.session);
    const AdjustOptions& file = f.options;
    const std::vector<CardinalPoint>& file_plan = f.plan;
    s.readings = f.readings;
    // The session keeps the settings it was started with; a different one on the command line is refused.
    auto clash = [&](CLI::Option* opt, bool differs, const std::string& was) {
        if (opt->count() && differs)
            throw InputError(fmt::format("the session was started with {} {}: start a new session file to change it",
                                         opt->get_name(), was),
                             opt->get_name());
    };
    const AdjustOptions cli = s.options;
    clash(o.lambda_opt, cli.lambda != file.lambda, file.lambda ? fmt::format("{}", *file.lambda) : "(none)");
    clash(o.sigma_opt, cli.sigma_deg != file.sigma_deg, fmt::format("{}", file.sigma_deg));
    clash(o.prior_opt, cli.prior != file.prior, adjust_coefficients_text(file.prior));
    clash(o.limit_opt, cli.limit_deg != file.limit_deg, fmt::format("{}", file.limit_deg));
    clash(o.tolerance_opt, cli.tolerance_deg != file.tolerance_deg, fmt::format("{}", file.tolerance_deg));
    clash(o.south_opt, cli.z_sign != file.z_sign, file.z_sign > 0 ? "north" : "south");
    clash(o.spheres_opt, cli.spheres != file.spheres, to_string(file.spheres));
    if (o.plan_opt->count() && parse_plan(o.plan) != file_plan)
        throw InputError(fmt::format("the session was started with --plan {}: start a new session file to change it",
                                     adjust_plan_text(file_plan)),
                         "--plan");
    s.options = file;
    s.plan = file_plan;
    return s;
}

/// A deviation or correction in degrees in navigators' notation ("3.5°E").
std::string correction_text(double deg_value, int decimals = 1) {
    return format_correction(Correction::from_degrees(deg_value), decimals);
}

std::string estimate_text(const AdjustEstimate& e) {
    const auto c = as_array(e.coefficients), s = as_array(e.std_error);
    static const char* names = "ABCDE";
    std::string out = "estimate now:";
    for (std::size_t i = 0; i < 5; ++i)
        out += fmt::format(" {} {}±{:.1f}{}", names[i], format_number(c[i], 1, true), s[i], e.determined[i] ? "" : "?");
    out += "  (degrees; ? = not yet observed, from the prior)";
    return out;
}

nlohmann::ordered_json estimate_json(const AdjustEstimate& e) {
    nlohmann::ordered_json j;
    j["coefficients"] = to_json(e.coefficients);
    j["std_error"] = to_json(e.std_error);
    nlohmann::ordered_json det = nlohmann::ordered_json::object();
    static const char* names[] = {"A", "B", "C", "D", "E"};
    for (std::size_t i = 0; i < 5; ++i) det[names[i]] = static_cast<bool>(e.determined[i]);
    j["determined"] = det;
    j["lambda"] = e.lambda;
    nlohmann::ordered_json pts = nlohmann::ordered_json::array();
    for (std::size_t k = 0; k < 8; ++k)
        pts.push_back({{"heading", to_string(static_cast<CardinalPoint>(k))},
                       {"deviation", e.on_point_deg[k]},
                       {"std_error", e.on_point_se_deg[k]}});
    j["on_headings"] = pts;
    j["largest"] = {{"deviation", number_or_null(e.largest_deg)},
                    {"compass_course", number_or_null(e.largest_at_compass_course_deg)},
                    {"std_error", number_or_null(e.largest_se_deg)}};
    j["readings"] = e.readings;
    j["chi2"] = e.chi2;
    j["dof"] = e.dof;
    return j;
}

nlohmann::ordered_json step_json(const AdjustInstruction& s) {
    nlohmann::ordered_json j;
    j["type"] = "step";
    j["step"] = s.step;
    j["input"] = s.reading.text;
    if (s.reading.kind == AdjustReading::Kind::vfi) {
        j["corrector"] = to_string(s.corrector);
        j["vfi_ratio"] = s.reading.vfi_ratio;
        j["vfi_target_ratio"] = s.vfi_target_ratio;
    } else {
        j["heading"] = to_string(s.reading.point);
        j["magnetic_heading"] = s.heading_deg;
        j["compass_reading"] = s.compass_reading_deg;
        j["deviation"] = s.reading.deviation_deg;
        j["corrector"] = to_string(s.corrector);
        j["removal"] = to_string(s.removal);
        j["remove"] = s.remove_deg;
        j["target_deviation"] = s.target_deviation_deg;
        j["bring_compass_to"] = s.bring_compass_to_deg;
        j["coefficient_change"] = s.coefficient_change_deg;
        if (s.reading.after_deviation_deg) j["after_deviation"] = *s.reading.after_deviation_deg;
    }
    j["direction"] = s.direction;
    j["estimate"] = estimate_json(s.after);
    j["next"] = s.next ? nlohmann::ordered_json(to_string(*s.next)) : nlohmann::ordered_json(nullptr);
    j["warnings"] = s.warnings;
    return j;
}

std::string step_text(const AdjustInstruction& s) {
    std::string out;
    if (s.reading.kind == AdjustReading::Kind::vfi) {
        out += fmt::format("step {} · vertical force instrument {:.3f} × the shore value\n", s.step, s.reading.vfi_ratio);
        out += fmt::format("  heeling magnet: bring the instrument to {:.3f} × the shore value (λ(1 − D) = {:.3f} × "
                           "{:.3f})\n",
                           s.vfi_target_ratio, s.after.lambda, 1.0 - deg_to_rad(s.after.coefficients.D));
        out += fmt::format("  {}\n", s.direction);
    } else {
        out += fmt::format("step {} · {} ({:03.0f}° magnetic) · compass {:05.1f}° · deviation {}\n", s.step,
                           to_string(s.reading.point), s.heading_deg, s.compass_reading_deg, correction_text(s.reading.deviation_deg));
        if (s.removal == Removal::check) {
            out += "  check only: nothing moved\n";
        } else {
            const char* how = s.removal == Removal::all    ? "remove all"
                              : s.removal == Removal::half ? "remove half"
                                                           : "remove what the estimate puts on it";
            out += fmt::format("  {}: {} ({}): bring the compass to {:05.1f}°\n", to_string(s.corrector), how,
                               correction_text(s.remove_deg), s.bring_compass_to_deg);
            out += fmt::format("  {}\n", s.direction);
            const char* k = s.corrector == AdjustCorrector::b_magnets   ? "B"
                            : s.corrector == AdjustCorrector::c_magnets ? "C"
                                                                        : "D";
            out += fmt::format("  this moves {} by {}°; {} is left on {}\n", k, format_number(s.coefficient_change_deg, 2, true),
                               correction_text(s.target_deviation_deg), to_string(s.reading.point));
        }
    }
    out += "  " + estimate_text(s.after) + "\n";
    if (s.next) {
        const std::size_t k = static_cast<std::size_t>(*s.next);
        out += fmt::format("  next: {} — expect about {} ± {:.1f}° there\n", to_string(*s.next),
                           correction_text(s.after.on_point_deg[k]), s.after.on_point_se_deg[k]);
    } else {
        out += "  the plan is done: read any heading again for a second round, or finish (done)\n";
    }
    for (const auto& w : s.warnings) out += "  warning: " + w + "\n";
    return out;
}

std::string report_text(const AdjustReport& r) {
    const AdjustEstimate& e = r.estimate;
    std::string out = "end of the adjustment\n";
    out += "  " + estimate_text(e) + "\n";
    out += "  predicted residual deviation on the headings (magnetic):";
    for (std::size_t k = 0; k < 8; ++k)
        out += fmt::format(" {} {}", to_string(static_cast<CardinalPoint>(k)), correction_text(e.on_point_deg[k]));
    out += "\n";
    if (std::isfinite(e.largest_deg))
        out += fmt::format("  largest residual: {} ± {:.1f}° near compass course {:05.1f}°\n", correction_text(e.largest_deg),
                           e.largest_se_deg, e.largest_at_compass_course_deg);
    out += fmt::format("  check swing needed: {}\n", r.check_swing_needed ? "yes" : "no");
    for (const auto& why : r.reasons) out += "    - " + why + "\n";
    for (const auto& a : r.advice) out += "  advice: " + a + "\n";
    return out;
}

nlohmann::ordered_json report_json(const AdjustReport& r) {
    nlohmann::ordered_json j;
    j["type"] = "report";
    j["estimate"] = estimate_json(r.estimate);
    j["check_swing_needed"] = r.check_swing_needed;
    j["reasons"] = r.reasons;
    j["advice"] = r.advice;
    j["done"] = {{"B", r.b_done}, {"C", r.c_done}, {"D", r.d_done}, {"heeling_magnet", r.heeling_done}};
    if (std::isfinite(r.estimate.largest_deg)) {
        const Coefficients c = from_degrees(r.estimate.coefficients);
        nlohmann::ordered_json rows = nlohmann::ordered_json::array();
        for (const TableRow& row : deviation_table(c, 15.0))
            rows.push_back({{"compass_course", row.compass_course_deg}, {"deviation", row.deviation_deg}});
        j["table"] = rows;
    }
    return j;
}

void emit(const std::string& text) {
    std::cout << text;
    std::cout.flush();
}

int run_simulation(const AdjustCliOptions& o) {
    EarthField field;
    const PoissonShip3D ship = read_ship(o.simulate, field, false, false);
    AdjustOptions ao = options_from_cli(o);
    if (!ao.lambda) ao.lambda = ship.horizontal.lambda();
    const std::vector<CardinalPoint> plan = o.plan.empty() ? std::vector<CardinalPoint>{} : parse_plan(o.plan);
    SimulatedAdjusterOptions so;
    so.reading_sd_deg = o.reading_sd;
    so.setting_sd_deg = o.setting_sd;
    so.vfi_sd = o.vfi_sd;
    so.seed = o.seed;
    const SimulatedAdjustment r =
        blame(o.simulate, [&] { return simulate_adjustment(ship, field, ao, plan, so, o.vfi); });
    const CoefficientsDeg before = to_degrees(r.true_before), after = to_degrees(r.true_after);
    const LargestDeviation big_before = largest_deviation(r.true_before), big_after = largest_deviation(r.true_after);
    if (o.json) {
        for (const auto& s : r.steps) emit(step_json(s).dump() + "\n");
        nlohmann::ordered_json rep = report_json(r.report);
        rep["simulated"] = {{"before", to_json(before)},
                            {"after", to_json(after)},
                            {"largest_before", big_before.deviation_deg},
                            {"largest_after", big_after.deviation_deg},
                            {"J_before", r.true_J_before},
                            {"J_after", r.true_J_after}};
        emit(rep.dump() + "\n");
        return exit_ok;
    }
    emit(fmt::format("# simulated ship {} in H {:.0f} nT, Z {:.0f} nT; the adjuster reads δ within ±{}° and sets the "
                     "card within ±{}° (seed {})\n",
                     display_name(o.simulate), field.H, field.Z, o.reading_sd, o.setting_sd, o.seed));
    for (const auto& s : r.steps) emit("> " + s.reading.text + "\n" + step_text(s));
    emit(report_text(r.report));
    emit(fmt::format("the simulator's truth:\n  before: A {} B {} C {} D {} E {} (largest {}), J {:.2f}°/° of heel\n"
                     "  after:  A {} B {} C {} D {} E {} (largest {}), J {:.2f}°/° of heel\n",
                     correction_text(before.A, 2), correction_text(before.B, 2), correction_text(before.C, 2), correction_text(before.D, 2), correction_text(before.E, 2),
                     correction_text(big_before.deviation_deg), r.true_J_before, correction_text(after.A, 2), correction_text(after.B, 2), correction_text(after.C, 2),
                     correction_text(after.D, 2), correction_text(after.E, 2), correction_text(big_after.deviation_deg), r.true_J_after));
    return exit_ok;
}

int run_adjust(const AdjustCliOptions& o) {
    if (!o.simulate.empty()) {
        if (!o.session.empty() || !o.steps.empty())
            throw InputError("--simulate plays the whole session itself: no --session or --step with it", "--simulate");
        return run_simulation(o);
    }
    LoadedSession loaded = load_session(o);
    AirySession session(loaded.options, loaded.plan);
    for (const AdjustReading& r : loaded.readings) session.add(r);
    if (loaded.exists && !o.json)
        std::cerr << fmt::format("binnacle adjust: resumed {} with {} step{}\n", o.session, session.steps().size(),
                                 session.steps().size() == 1 ? "" : "s");
    if (!o.session.empty() && !loaded.exists) system::append_durably(o.session, adjust_session_header(session.options(), session.plan()));

    auto take = [&](const std::string& line, const std::string& src, long n) {
        const AdjustReading r = parse_adjust_line(line, src, n);
        AirySession trial = session;           // nothing is kept (or written) unless the step is good
        const AdjustInstruction ins = with_option(src, [&] { return trial.add(r); });
        if (!o.session.empty()) system::append_durably(o.session, r.text + "\n");  // a reading taken survives a crash
        session = std::move(trial);
        emit(o.json ? step_json(ins).dump() + "\n" : step_text(ins));
    };
    // --input names where the readings are: they are read whenever it is given, --finish or not (the end of
    // the input ends with the report anyway, docs/adjustment.md §1.6); --step is the other source of readings.
    const bool input_given = o.input_opt->count() > 0;
    if (input_given && !o.steps.empty())
        throw InputError("--step and --input both give the readings: give one of them", "--input");
    bool finish = o.finish;
    if (!o.steps.empty()) {
        long n = 0;
        for (const auto& s : o.steps) take(s, "--step", ++n);
    } else if (!o.finish || input_given) {
        const bool tty = ::isatty(STDIN_FILENO) != 0 && o.input == "-";
        std::ifstream file;
        std::istream* in = &std::cin;
        if (o.input != "-") {
            file.open(o.input);
            if (!file) throw InputError("cannot read", o.input);
            in = &file;
        }
        const std::string src = display_name(o.input);
        std::string line;
        long n = 0;
        auto prompt = [&] {
            if (!tty) return;
            const auto next = session.steps().empty() ? std::optional<CardinalPoint>(session.plan().front())
                                                      : session.steps().back().next;
            std::cerr << fmt::format("step {}{} (HEADING READING, vfi RATIO, done)> ", session.steps().size() + 1,
                                     next ? " on " + to_string(*next) : "");
        };
        prompt();
        finish = true;  // the end of the input ends the session's report
        while (std::getline(*in, line)) {
            ++n;
            if (!line.empty() && line.back() == '\r') line.pop_back();
            const std::size_t first = line.find_first_not_of(" \t");
            if (first == std::string::npos || line[first] == '#') {
                prompt();
                continue;
            }
            if (line.compare(first, 4, "done") == 0 || line.compare(first, 3, "end") == 0) break;
            try {
                take(line, src, n);
            } catch (const InputError& e) {
                if (!tty) throw;
                std::cerr << "binnacle: " << e.what() << " (not taken; try again)\n";
            }
            prompt();
        }
    }
    if (finish) emit(o.json ? report_json(session.report()).dump() + "\n" : report_text(session.report()));
    return exit_ok;
}

}  // namespace

Runner add_adjust(CLI::App& app) {
    auto o = std::make_shared<AdjustCliOptions>();
    CLI::App* cmd = app.add_subcommand("adjust", "the full adjustment: Airy's method, guided course by course");
    cmd->add_option("--session", o->session,
                    "session file: created with the settings on first use, every good reading appended (and synced), "
                    "replayed when the command runs again (resume)")->check(names_file());
    cmd->add_option("--step", o->steps,
                    "one reading, instead of standard input (repeatable): \"N 356.5\", \"E 3.5W\", \"S 181 after 180.5\", "
                    "\"NE 2E check\", \"vfi 1.18\"");
    o->input_opt = cmd->add_option("--input", o->input, "read the readings from this file instead of standard input ('-')")
                       ->default_val("-")
                       ->check(names_file());
    o->plan_opt = cmd->add_option("--plan", o->plan, "the order of headings, e.g. E,N,W,S,NE,SE (default N,E,S,W,NE,SE)");
    o->lambda_opt = cmd->add_option("--lambda", o->lambda,
                                    "λ before the adjustment (last adjustment, or H_k on eight headings): needed for "
                                    "the heeling magnet (vfi); sets the spheres' side effect")
                        ->check(finite_range(0.3, 1.5));
    o->sigma_opt = cmd->add_option("--sigma", o->sigma, "standard error of one reading of δ, degrees")
                       ->check(finite_range(0.01, 10))
                       ->capture_default_str();
    o->prior_opt = cmd->add_option("--prior", o->prior,
                                   "coefficients A,B,C,D,E expected before the first reading, degrees (default 0,0,0,0,0; e.g. "
                                   "the last adjustment's)");
    o->limit_opt = cmd->add_option("--limit", o->limit, "the Register's limit of the residual deviation, degrees")
                       ->check(finite_range(0.1, 30))
                       ->capture_default_str();
    o->tolerance_opt = cmd->add_option("--tolerance", o->tolerance,
                                       "what a good adjustment leaves on any heading, degrees (advice for a second round)")
                           ->check(finite_range(0.1, 30))
                           ->capture_default_str();
    o->south_opt = cmd->add_flag("--south", o->south, "south of the magnetic equator (the heeling magnet's direction)");
    o->spheres_opt = cmd->add_option("--spheres", o->spheres,
                                     "the line the quadrantal spheres are on: athwartship (for a positive D) or "
                                     "fore-and-aft (a negative D); default: the first sphere move decides")
                         ->check(CLI::IsMember({"athwartship", "fore-and-aft"}));
    cmd->add_flag("--finish", o->finish, "print the end-of-adjustment report (after any --step)");
    cmd->add_flag("--json", o->json, "one JSON object per line: each step's instruction, then the report");
    cmd->add_option("--simulate", o->simulate,
                    "teaching mode: play the whole session on the simulated ship of this JSON file (as for simulate; "
                    "g, h, k, R for the heeling magnet)")->check(names_file());
    cmd->add_option("--seed", o->seed, "--simulate: random seed")->capture_default_str();
    cmd->add_option("--reading-sd", o->reading_sd, "--simulate: the adjuster's reading error, degrees")
        ->check(finite_range(0, 10))
        ->capture_default_str();
    cmd->add_option("--setting-sd", o->setting_sd, "--simulate: the adjuster's setting error, degrees")
        ->check(finite_range(0, 10))
        ->capture_default_str();
    cmd->add_option("--vfi-sd", o->vfi_sd, "--simulate: the vertical force instrument's relative error")
        ->check(finite_range(0, 0.5))
        ->capture_default_str();
    cmd->add_flag("--vfi", o->vfi, "--simulate: set the heeling magnet with the instrument after the spheres");
    describe(*cmd,
             "  binnacle adjust --session mv-example.adj --lambda 0.9     # then type: N 343.5 / E 104.2 / ... / done\n"
             "  binnacle adjust --session mv-example.adj --step \"S 183.0\" --json\n"
             "  binnacle adjust --session mv-example.adj --finish        # the residual estimate, check swing or not\n"
             "  binnacle adjust --simulate examples/ship_unadjusted.json --vfi   # a whole simulated session\n"
             "Headings are magnetic: steady the ship by gyro, sun or transit, with the variation applied.");
    return [o] { return run_adjust(*o); };
}

}  // namespace binnacle::cli
