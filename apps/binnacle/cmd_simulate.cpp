// binnacle simulate: a swing of a Poisson ship, as the CSV that analyze reads.
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "binnacle/angle.hpp"
#include "binnacle/simulator.hpp"
#include "binnacle/swing_csv.hpp"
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
