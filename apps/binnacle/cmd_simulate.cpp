// binnacle simulate: a swing of a Poisson ship, as the CSV that analyze reads; and with --nmea, a whole
// simulated voyage as an NMEA 0183 log (binnacle/simulation/voyage.hpp, docs/voyage.md).
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <fmt/format.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/sea/geomagnetism.hpp"
#include "binnacle/ship/simulator.hpp"
#include "binnacle/core/swing_csv.hpp"
#include "binnacle/simulation/gnss_legs.hpp"
#include "binnacle/ship/ship_file.hpp"
#include "binnacle/core/text.hpp"
#include "binnacle/simulation/voyage.hpp"
#include "binnacle/simulation/voyage_file.hpp"
#include "binnacle/system/atomic_file.hpp"
#include "commands.hpp"
#include "ship_input.hpp"

namespace binnacle::cli {

namespace {
struct SimulateOptions {
    std::string ship;
    std::string coefficients;
    double lambda = 1.0;
    double H = 18000, Z = 45000;
    bool H_given = false, Z_given = false;
    std::string courses;
    double step = 45;
    bool magnetic = false;
    double noise_deviation = 0, noise_hk = 0;
    std::uint64_t seed = 1;
    bool no_hk = false;
    bool json = false;
    std::string output;
    // --nmea: a simulated voyage (docs/voyage.md)
    std::string nmea;
    std::string timestamps;
    std::string truth;
    std::string data_dir;
    bool seed_given = false;
};

std::vector<double> course_list(const SimulateOptions& o) {
    std::vector<double> out;
    if (!o.courses.empty()) {
        std::size_t start = 0;
        for (;;) {
            const std::size_t comma = o.courses.find(',', start);
            const std::string part = o.courses.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
            try {
                out.push_back(Course::parse(part).degrees());
            } catch (const InputError& e) {
                throw e.with_context("--courses", 0, "");
            }
            if (out.size() > 100000) throw InputError("more than 100000 courses", "--courses");
            if (comma == std::string::npos) break;
            start = comma + 1;
        }
        return out;
    }
    const double n = 360.0 / o.step;
    if (std::fabs(n - std::round(n)) > 1e-9 * n)
        throw InputError(fmt::format("{:g}° does not divide 360° into whole steps", o.step), "--step");
    const int count = static_cast<int>(std::round(n));
    for (int i = 0; i < count; ++i) out.push_back(i * 360.0 / count);
    return out;
}

// ---------------------------------------------------------------------------------------------------
// simulate --nmea: the voyage file (docs/voyage.md, "The voyage file"), read by
// binnacle/simulation/voyage_file.hpp.

/// A buffered output: standard output, or an atomic file (binnacle/system/atomic_file.hpp) renamed over
/// the target by commit() (removed if never committed), so a failure never leaves a half-written file.
class StreamOut {
public:
    explicit StreamOut(const std::string& path) {
        buf_.reserve(1u << 20);
        if (path.empty() || path == "-") return;
        file_.emplace(path);
    }
    void write(std::string_view s) {
        buf_.append(s.data(), s.size());
        if (buf_.size() >= (1u << 20)) flush();
    }
    void commit() {
        flush();
        if (!file_) {
            std::fflush(stdout);
            return;
        }
        file_->commit();
    }

private:
    void flush() {
        if (buf_.empty()) return;
        if (!file_) {
            if (std::fwrite(buf_.data(), 1, buf_.size(), stdout) != buf_.size())
                throw std::runtime_error("cannot write to standard output");
        } else {
            file_->write(buf_);
        }
        buf_.clear();
    }

    std::optional<binnacle::system::AtomicFile> file_;
    std::string buf_;
};

int run_voyage(const SimulateOptions& o) {
    const std::string src = display_name(o.nmea);
    const std::filesystem::path base =
        o.nmea == "-" ? std::filesystem::path(".") : std::filesystem::path(o.nmea).parent_path();
    const std::string text = read_input(o.nmea, 16u << 20);
    voyage::Spec spec =
        voyage::parse_voyage_file(text, src, base, [](const std::string& path) { return read_input(path); }).spec;
    if (o.seed_given) spec.seed = o.seed;
    if (!o.timestamps.empty()) spec.timestamps = voyage::parse_timestamps(o.timestamps, "--timestamps", "");
    const bool to_stdout = o.output.empty() || o.output == "-";
    if (!o.truth.empty()) {
        if (o.truth == "-" && to_stdout)
            throw InputError("the log goes to standard output: give the truth a file (or the log -o FILE)", "--truth");
        if (!to_stdout && o.truth != "-" &&
            std::filesystem::weakly_canonical(o.truth) == std::filesystem::weakly_canonical(o.output))
            throw InputError("the truth and the log cannot be the same file", "--truth");
    }
    const GeomagneticModel model("wmm2025", o.data_dir.empty() ? GeomagneticModel::default_data_dir() : o.data_dir);
    const voyage::Voyage v = [&] {
        try {
            return blame(src, [&] { return voyage::Voyage(std::move(spec), model); });
        } catch (const InputError& e) {
            throw e.with_context(src, 0, "");
        }
    }();
    // Everything is checked: only now open the outputs.
    StreamOut log(o.output);
    std::optional<StreamOut> truth;
    if (!o.truth.empty()) {
        truth.emplace(o.truth);
        truth->write(voyage::truth_csv_header());
    }
    blame(src, [&] {
        return v.run([&](std::string_view line) { log.write(line); },
                     truth ? voyage::TruthSink([&](const voyage::Truth& t) { truth->write(voyage::truth_csv_row(t)); })
                           : voyage::TruthSink());
    });
    if (truth) truth->commit();
    log.commit();
    return exit_ok;
}

// ---------------------------------------------------------------------------------------------------
// simulate gnss: a GNSS swing's legs (binnacle/simulation/gnss_legs.hpp), the CSV that swing gnss reads.

struct GnssSimOptions {
    std::string ship, current = "0,0", courses, variation = "0", speed_harmonic, leeway, current_change, truth, output;
    double H = 18000, Z = 45000;
    bool H_given = false, Z_given = false;
    GnssSwingScenario s;
};

/// "X,Y": two numbers (a pair option's value). Throws InputError naming `option` and the field.
std::pair<double, double> number_pair(const std::string& text, const char* option, const char* first,
                                      const char* second, bool first_is_direction) {
    const std::size_t comma = text.find(',');
    if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos)
        throw InputError(fmt::format("{} is not {},{}", quote_input(text), first, second), option);
    auto number = [&](const std::string& part, const char* field) {
        std::size_t used = 0;
        double v = 0;
        try {
            v = std::stod(part, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (part.empty() || used != part.size() || !std::isfinite(v))
            throw InputError(fmt::format("{} is not a number", quote_input(part)), option, 0, field);
        return v;
    };
    const std::string a = text.substr(0, comma), b = text.substr(comma + 1);
    const double x = first_is_direction ? with_option(option, [&] { return Course::parse(a).degrees(); }) : number(a, first);
    return {x, number(b, second)};
}

int run_gnss(GnssSimOptions& o) {
    GnssSwingScenario s = o.s;
    s.field = EarthField{o.H, o.Z};
    if (!std::isfinite(o.Z)) throw InputError("must be a finite number (nT)", "--Z");
    std::string source = "the example ship";
    if (!o.ship.empty()) {
        s.ship = read_ship(o.ship, s.field, o.H_given, o.Z_given).horizontal;
        source = display_name(o.ship);
    } else {
        // The ship of examples/ship.json (tests/cli checks that the two agree).
        if (!o.H_given) s.field.H = 17500;
        if (!o.Z_given) s.field.Z = 46000;
        s.ship = parse_ship_file(R"({"H": 17500, "Z": 46000, "a": -0.055, "b": 0.004, "c": 0.010, "d": 0.012,
                                     "e": -0.095, "f": -0.006, "P": -200, "Q": -100})",
                                 "the example ship", {s.field, true, true})
                     .ship.horizontal;
    }
    const auto [set, drift] = number_pair(o.current, "--current", "SET", "DRIFT", true);
    if (drift < 0 || drift > 20) throw InputError("the drift must lie in [0, 20] kn", "--current", 0, "DRIFT");
    s.current_set_deg = set, s.current_drift_kn = drift;
    s.variation_deg = with_option("--variation", [&] { return Correction::parse(o.variation).degrees(); });
    if (!o.courses.empty()) {
        SimulateOptions c;
        c.courses = o.courses;
        s.compass_courses_deg = course_list(c);
    }
    if (!o.speed_harmonic.empty()) {
        const auto [kn, toward] = number_pair(o.speed_harmonic, "--speed-harmonic", "KN", "TOWARD", false);
        s.speed_harmonic_kn = kn;
        s.speed_harmonic_toward_deg = with_option("--speed-harmonic", [&] {
            return Course::parse(o.speed_harmonic.substr(o.speed_harmonic.find(',') + 1)).degrees();
        });
        (void)toward;
    }
    if (!o.leeway.empty()) {
        const auto [deg, from] = number_pair(o.leeway, "--leeway", "DEG", "WIND_FROM", false);
        if (std::fabs(deg) > 30) throw InputError("a leeway of more than 30° is not a ship under way", "--leeway", 0, "DEG");
        s.leeway_deg = deg;
        s.wind_from_deg = with_option("--leeway", [&] { return Course::parse(o.leeway.substr(o.leeway.find(',') + 1)).degrees(); });
        (void)from;
    }
    if (!o.current_change.empty()) {
        const auto [e, n] = number_pair(o.current_change, "--current-change", "EAST", "NORTH", false);
        if (std::fabs(e) > 20 || std::fabs(n) > 20)
            throw InputError("a change of more than 20 kn is not a current", "--current-change");
        s.current_change_east_kn = e, s.current_change_north_kn = n;
    }
    if (!o.truth.empty() && (o.truth == "-" || o.truth == o.output))
        throw InputError("the legs go to standard output or --output: give the truth a file of its own", "--truth");
    const auto legs = blame(source, [&] { return simulate_gnss_legs(s); });
    std::vector<GnssLeg> plain;
    for (const auto& l : legs) plain.push_back(l.leg);
    std::ostringstream out;
    out << fmt::format("# binnacle simulate gnss: {} legs at {:g} kn through the water, current {:g} kn towards {:g}°, "
                       "variation {:g}°, seed {}\n",
                       legs.size(), s.speed_kn, s.current_drift_kn, s.current_set_deg, s.variation_deg, s.seed);
    write_gnss_legs_csv(out, plain);
    std::string truth;
    if (!o.truth.empty()) {
        truth = "compass_course,true_heading,deviation\n";
        for (const auto& l : legs)
            truth += exact_decimal(l.leg.compass_course_deg) + "," + exact_decimal(l.true_heading_deg) + "," +
                     exact_decimal(l.deviation_deg) + "\n";
    }
    write_output(o.output, out.str());
    if (!o.truth.empty()) write_output(o.truth, truth);
    return exit_ok;
}

void add_simulate_gnss(CLI::App* parent, const std::shared_ptr<GnssSimOptions>& o, CLI::App*& out) {
    CLI::App* cmd = parent->add_subcommand(
        "gnss", "a simulated GNSS swing: the legs CSV of a Poisson ship steered on compass courses in a current");
    out = cmd;
    GnssSwingScenario& s = o->s;
    cmd->add_option("--ship", o->ship,
                    "ship JSON as for binnacle simulate (default: the ship of examples/ship.json); - for stdin")
        ->check(names_file());
    cmd->add_option("--H", o->H, "Earth's horizontal intensity, nT (default: the one --ship gives, else 17500)")
        ->check(finite_positive())
        ->each([o](const std::string&) { o->H_given = true; });
    cmd->add_option("--Z", o->Z, "Earth's vertical intensity, nT, positive down (default: the one --ship gives, else 46000)")
        ->each([o](const std::string&) { o->Z_given = true; });
    cmd->add_option("--speed", s.speed_kn, "speed through the water, knots (default 6)")->check(finite_range(0.5, 40.0));
    cmd->add_option("--current", o->current,
                    "the current: SET,DRIFT, degrees true it flows towards and knots (default 0,0)");
    cmd->add_option("--variation", o->variation, "variation: 4.5E, 2W, -2 (default 0)");
    cmd->add_option("--courses", o->courses, "comma-separated compass courses (default 0,45,90,135,180,225,270,315)");
    cmd->add_option("--samples", s.samples_per_leg, "1-s GNSS samples of each leg (default 120)")
        ->check(CLI::Range(1, 100000));
    cmd->add_option("--noise", s.velocity_noise_kn, "GNSS velocity noise, each component of each sample, knots (default 0.08)")
        ->check(finite_range(0.0, 5.0));
    cmd->add_option("--yaw", s.yaw_amplitude_deg, "the helmsman's sinusoidal yaw about the course, degrees (default 2)")
        ->check(finite_range(0.0, 30.0));
    cmd->add_option("--yaw-period", s.yaw_period_s, "its period, seconds (default 20)")->check(finite_range(1.0, 3600.0));
    cmd->add_option("--speed-sd", s.speed_sd_kn, "each leg's own offset of the speed through the water, knots sd (default 0.05, what swing gnss assumes)")
        ->check(finite_range(0.0, 5.0));
    cmd->add_option("--compass-sd", s.compass_sd_deg, "each leg's error of the compass course as steered, degrees sd (default 0.3, what swing gnss assumes)")
        ->check(finite_range(0.0, 10.0));
    cmd->add_option("--speed-harmonic", o->speed_harmonic,
                    "KN,TOWARD: the speed through the water KN knots faster heading TOWARD (wind, sea), slower opposite");
    cmd->add_option("--leeway", o->leeway, "DEG,WIND_FROM: the leeway with the wind on the beam, degrees, and where the "
                                           "wind blows from");
    cmd->add_option("--current-change", o->current_change,
                    "EAST,NORTH: the current's change from the first leg to the last, knots");
    cmd->add_option("--seed", s.seed, "random seed (default 1)");
    cmd->add_option("--truth", o->truth,
                    "also write the truth to this file (atomically): compass_course,true_heading,deviation of each leg")
        ->check(names_file());
    cmd->add_option("-o,--output", o->output, "write to this file (atomically) instead of standard output")
        ->check(names_file());
    describe(*cmd,
             "  binnacle simulate gnss --current 70,0.8 --speed 6 --variation 4.5E | binnacle swing gnss - --variation 4.5E\n"
             "  binnacle simulate gnss --current 70,0.8 --speed 6 --variation 4.5E --seed 3 -o legs.csv --truth truth.csv\n"
             "  binnacle simulate gnss --ship examples/ship.json --courses 0,30,60,90,120,150,180,210,240,270,300,330 \\\n"
             "      --current 200,1.5 --speed 4 --leeway 3,270\n"
             "The legs file has the columns compass_course,cog,sog,n,cog_sd,sog_sd (binnacle swing gnss reads it);\n"
             "the truth goes to its own file (--truth), since the legs reader refuses columns it does not know.\n"
             "--variation here is the true variation the ship sees: give swing gnss the same.\n");
}
}  // namespace

Runner add_simulate(CLI::App& app) {
    auto o = std::make_shared<SimulateOptions>();
    CLI::App* cmd = app.add_subcommand("simulate", "simulate a swing of a Poisson ship (the tests' referee)");
    cmd->add_option("--ship", o->ship,
                    "ship JSON: Poisson parameters a..f, P, Q (nT) and optionally H, Z (nT); or coefficients {A..E} "
                    "(degrees) and lambda; - for stdin")->check(names_file());
    cmd->add_option("--coefficients", o->coefficients, "instead of --ship: exact coefficients A,B,C,D,E in degrees");
    cmd->add_option("--lambda", o->lambda, "with --coefficients: the shielding factor (default 1)")
        ->check(finite_range(0.05, 5.0));
    cmd->add_option("--H", o->H, "Earth's horizontal intensity, nT (default 18000)")
        ->check(finite_positive())
        ->each([o](const std::string&) { o->H_given = true; });
    cmd->add_option("--Z", o->Z, "Earth's vertical intensity, nT, positive down (default 45000)")
        ->each([o](const std::string&) { o->Z_given = true; });
    auto* courses = cmd->add_option("--courses", o->courses, "comma-separated courses in degrees, e.g. 0,45,90");
    cmd->add_option("--step", o->step, "instead of --courses: every STEP degrees from 000 (default 45)")
        ->check(finite_range(0.01, 180.0))
        ->excludes(courses);
    cmd->add_flag("--magnetic", o->magnetic, "the courses are magnetic courses (default: compass courses)");
    cmd->add_option("--noise-deviation", o->noise_deviation, "Gaussian noise on the deviation, degrees (sd)")
        ->check(finite_range(0.0, 30.0));
    cmd->add_option("--noise-hk", o->noise_hk, "Gaussian noise on H_k/H, relative sd (0.01 = 1 %)")
        ->check(finite_range(0.0, 0.5));
    cmd->add_option("--seed", o->seed, "random seed for the noise (default 1; with --nmea the file's \"seed\", else 1)")
        ->each([o](const std::string&) { o->seed_given = true; });
    cmd->add_flag("--no-hk", o->no_hk, "leave out the hk_ratio column");
    cmd->add_flag("--json", o->json, "print JSON: the ship's exact coefficients, lambda and the observations");
    cmd->add_option("-o,--output", o->output, "write to this file (atomically) instead of standard output")->check(names_file());
    auto* nmea = cmd->add_option("--nmea", o->nmea,
                                 "instead of a swing: a simulated voyage from VOYAGE.json (docs/voyage.md) written as an NMEA "
                                 "0183 log; - for stdin")->check(names_file());
    cmd->add_option("--timestamps", o->timestamps,
                    "with --nmea: prefix each line with its UTC time: iso (2026-06-01T12:00:00.100Z), unix "
                    "(1780315200.100) or none (default: the file's \"timestamps\", else iso)");
    cmd->add_option("--truth", o->truth, "with --nmea: also write the truth, one CSV row a second (atomically)")->check(names_file());
    cmd->add_option("--data-dir", o->data_dir, "with --nmea: the directory of the WMM files (default $BINNACLE_DATA, else the shipped data)")->check(names_file());
    for (const char* other : {"--ship", "--coefficients", "--lambda", "--H", "--Z", "--courses", "--step", "--magnetic",
                              "--noise-deviation", "--noise-hk", "--no-hk", "--json"})
        nmea->excludes(cmd->get_option(other));
    auto gnss_opt = std::make_shared<GnssSimOptions>();
    CLI::App* gnss = nullptr;
    add_simulate_gnss(cmd, gnss_opt, gnss);
    describe(*cmd,
             "  binnacle simulate --ship examples/ship.json --step 45 > swing.csv\n"
             "  binnacle simulate gnss --current 70,0.8 --speed 6 --variation 4.5E | binnacle swing gnss - --variation 4.5E\n"
             "  binnacle simulate --nmea examples/voyage.json -o voyage.nmea --truth voyage_truth.csv --seed 7\n"
             "  binnacle simulate --coefficients 0.5,6,-4,2,0.3 --lambda 0.92 --step 15 --noise-deviation 0.3 --seed 7\n"
             "  binnacle simulate --ship examples/ship.json --courses 0,90,180,270 --magnetic --json\n");
    return [o, cmd, gnss, gnss_opt]() {
        if (gnss->parsed()) {
            for (const CLI::Option* opt : cmd->get_options())
                if (opt->count() > 0 && opt != cmd->get_help_ptr())
                    throw InputError("give simulate gnss its options after the word gnss", opt->get_name());
            return run_gnss(*gnss_opt);
        }
        if (!o->nmea.empty()) return run_voyage(*o);
        if (!o->timestamps.empty()) throw InputError("only with --nmea", "--timestamps");
        if (!o->truth.empty()) throw InputError("only with --nmea", "--truth");
        if (!o->data_dir.empty()) throw InputError("only with --nmea", "--data-dir");
        EarthField field{o->H, o->Z};
        if (!std::isfinite(o->Z)) throw InputError("must be a finite number (nT)", "--Z");
        PoissonShip ship;
        if (!o->ship.empty() && !o->coefficients.empty())
            throw InputError("give either --ship or --coefficients, not both", "--coefficients");
        if (!o->ship.empty()) ship = read_ship(o->ship, field, o->H_given, o->Z_given).horizontal;
        else if (!o->coefficients.empty())
            ship = PoissonShip::from_coefficients(from_degrees(parse_coefficient_list(o->coefficients, "--coefficients")),
                                                  o->lambda, field);
        else throw InputError("no ship: give --ship FILE.json or --coefficients A,B,C,D,E", "--ship");
        SimulationNoise noise{o->noise_deviation, o->noise_hk, o->seed};
        const std::string source = o->ship.empty() ? "--coefficients" : display_name(o->ship);
        const auto course_degrees = course_list(*o);
        const auto obs = blame(source, [&] {
            return simulate_swing(ship, field, course_degrees, noise, o->magnetic ? SwingCourses::magnetic : SwingCourses::compass,
                                  !o->no_hk);
        });
        if (o->json) {
            nlohmann::ordered_json arr = nlohmann::ordered_json::array();
            for (const auto& ob : obs) {
                nlohmann::ordered_json row = {{"compass_course", ob.compass_course_deg}, {"deviation", ob.deviation_deg}};
                if (ob.has_hk_ratio) row["hk_ratio"] = ob.hk_ratio;
                arr.push_back(row);
            }
            const Coefficients c = ship.coefficients(field);
            nlohmann::ordered_json j = {{"coefficients", to_json(to_degrees(c))},
                                {"lambda", ship.lambda()},
                                {"H", field.H},
                                {"Z", field.Z},
                                {"observations", arr}};
            write_output(o->output, j.dump(2) + "\n");
        } else {
            std::ostringstream out;
            write_swing_csv(out, obs);
            write_output(o->output, out.str());
        }
        return exit_ok;
    };
}

}  // namespace binnacle::cli
