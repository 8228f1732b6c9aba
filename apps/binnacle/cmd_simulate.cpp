// binnacle simulate: a swing of a Poisson ship, as the CSV that analyze reads.
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "binnacle/angle.hpp"
#include "binnacle/simulator.hpp"
#include "binnacle/swing_csv.hpp"
#include "commands.hpp"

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
};

double number_field(const nlohmann::ordered_json& j, const char* key, const std::string& source, double fallback) {
    if (!j.contains(key)) return fallback;
    if (!j[key].is_number()) throw InputError("must be a number", source, 0, key);
    const double v = j[key].get<double>();
    if (!std::isfinite(v)) throw InputError("must be a finite number", source, 0, key);
    return v;
}

/// The ship file: Poisson parameters {a..f (dimensionless), P, Q (nT)} or {coefficients {A..E} (degrees),
/// lambda}, with optional H, Z (nT).
PoissonShip read_ship(const std::string& name, EarthField& field, bool H_given, bool Z_given) {
    const std::string text = read_input(name);
    const std::string src = display_name(name);
    nlohmann::ordered_json j;
    try {
        j = nlohmann::ordered_json::parse(text);
    } catch (const nlohmann::json::exception& e) {
        throw InputError(fmt::format("not valid JSON ({})", e.what()), src);
    }
    if (!j.is_object()) throw InputError("expected a JSON object with the ship's Poisson parameters", src);
    static const char* known[] = {"name", "note", "H", "Z", "a", "b", "c", "d", "e", "f", "P", "Q", "coefficients", "lambda"};
    for (auto it = j.begin(); it != j.end(); ++it) {
        bool ok = false;
        for (const char* k : known) ok = ok || it.key() == k;
        if (!ok)
            throw InputError("unknown key (known: name, note, H, Z, a, b, c, d, e, f, P, Q, coefficients, lambda)", src,
                             0, it.key());
    }
    if (!H_given) field.H = number_field(j, "H", src, field.H);
    if (!Z_given) field.Z = number_field(j, "Z", src, field.Z);
    if (!(field.H > 0)) throw InputError("the Earth's horizontal intensity must be positive (nT)", src, 0, "H");
    if (j.contains("coefficients")) {
        for (const char* k : {"a", "b", "c", "d", "e", "f", "P", "Q"})
            if (j.contains(k)) throw InputError("give either Poisson parameters or coefficients, not both", src, 0, k);
        const auto& c = j["coefficients"];
        if (!c.is_object()) throw InputError("must be an object {A, B, C, D, E} in degrees", src, 0, "coefficients");
        for (auto it = c.begin(); it != c.end(); ++it)
            if (it.key().size() != 1 || std::string("ABCDE").find(it.key()) == std::string::npos)
                throw InputError("unknown key (known: A, B, C, D, E)", src, 0, "coefficients." + it.key());
        CoefficientsDeg d;
        d.A = number_field(c, "A", src, 0);
        d.B = number_field(c, "B", src, 0);
        d.C = number_field(c, "C", src, 0);
        d.D = number_field(c, "D", src, 0);
        d.E = number_field(c, "E", src, 0);
        const double lambda = number_field(j, "lambda", src, 1.0);
        if (!(lambda >= 0.05 && lambda <= 5.0))
            throw InputError("must be a shielding factor between 0.05 and 5 (usually 0.7–1.0)", src, 0, "lambda");
        return PoissonShip::from_coefficients(from_degrees(d), lambda, field);
    }
    PoissonShip s;
    s.a = number_field(j, "a", src, 0);
    s.b = number_field(j, "b", src, 0);
    s.c = number_field(j, "c", src, 0);
    s.d = number_field(j, "d", src, 0);
    s.e = number_field(j, "e", src, 0);
    s.f = number_field(j, "f", src, 0);
    s.P = number_field(j, "P", src, 0);
    s.Q = number_field(j, "Q", src, 0);
    if (!(s.lambda() > 0)) throw InputError("these a and e give a shielding factor λ = 1 + (a+e)/2 ≤ 0", src, 0, "a");
    return s;
}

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
}  // namespace

Runner add_simulate(CLI::App& app) {
    auto o = std::make_shared<SimulateOptions>();
    CLI::App* cmd = app.add_subcommand("simulate", "simulate a swing of a Poisson ship (the tests' referee)");
    cmd->add_option("--ship", o->ship,
                    "ship JSON: Poisson parameters a..f, P, Q (nT) and optionally H, Z (nT); or coefficients {A..E} "
                    "(degrees) and lambda; - for stdin");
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
    cmd->add_option("--seed", o->seed, "random seed for the noise (default 1)");
    cmd->add_flag("--no-hk", o->no_hk, "leave out the hk_ratio column");
    cmd->add_flag("--json", o->json, "print JSON: the ship's exact coefficients, lambda and the observations");
    cmd->add_option("-o,--output", o->output, "write to this file (atomically) instead of standard output");
    describe(*cmd,
             "  binnacle simulate --ship examples/ship.json --step 45 > swing.csv\n"
             "  binnacle simulate --coefficients 0.5,6,-4,2,0.3 --lambda 0.92 --step 15 --noise-deviation 0.3 --seed 7\n"
             "  binnacle simulate --ship examples/ship.json --courses 0,90,180,270 --magnetic --json\n");
    return [o]() {
        EarthField field{o->H, o->Z};
        if (!std::isfinite(o->Z)) throw InputError("must be a finite number (nT)", "--Z");
        PoissonShip ship;
        if (!o->ship.empty() && !o->coefficients.empty())
            throw InputError("give either --ship or --coefficients, not both", "--coefficients");
        if (!o->ship.empty()) ship = read_ship(o->ship, field, o->H_given, o->Z_given);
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
