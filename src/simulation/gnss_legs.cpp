// A simulated GNSS swing (binnacle/simulation/gnss_legs.hpp).
#include "binnacle/simulation/gnss_legs.hpp"

#include <cmath>
#include <random>

#include "binnacle/core/angle.hpp"

namespace binnacle {

std::vector<SimulatedGnssLeg> simulate_gnss_legs(const GnssSwingScenario& s) {
    std::mt19937_64 rng(s.seed);
    std::normal_distribution<double> normal;
    std::uniform_real_distribution<double> phase(0.0, 2.0 * pi);
    const double var = deg_to_rad(s.variation_deg);
    const double set = deg_to_rad(s.current_set_deg);
    const std::size_t legs = s.compass_courses_deg.size();
    const int n = s.samples_per_leg < 1 ? 1 : s.samples_per_leg;
    std::vector<SimulatedGnssLeg> out;
    for (std::size_t i = 0; i < legs; ++i) {
        const double kk = deg_to_rad(s.compass_courses_deg[i]);
        const double frac = legs > 1 ? static_cast<double>(i) / static_cast<double>(legs - 1) : 0.0;
        const double ce = s.current_drift_kn * std::sin(set) + frac * s.current_change_east_kn;
        const double cn = s.current_drift_kn * std::cos(set) + frac * s.current_change_north_kn;
        const double dv = s.speed_sd_kn * normal(rng);
        const double dkk = deg_to_rad(s.compass_sd_deg * normal(rng));
        const double yaw_phase = phase(rng);
        double se = 0, sn = 0, psi_s = 0, psi_c = 0;
        std::vector<double> cog, sog;
        // The ship steadied on the compass course (with the leg's steering error), then yawing about that
        // magnetic heading (the helmsman holds the compass course on average; the yaw is small and symmetric).
        const SimulatedHeading steady = on_compass_course(s.ship, s.field, std::fmod(kk + dkk + 4.0 * pi, 2.0 * pi));
        for (int k = 0; k < n; ++k) {
            const double yaw = deg_to_rad(s.yaw_amplitude_deg) * std::sin(2.0 * pi * k / s.yaw_period_s + yaw_phase);
            const SimulatedHeading h = on_magnetic_course(s.ship, s.field, std::fmod(steady.magnetic_course_rad + yaw + 4.0 * pi, 2.0 * pi));
            const double psi = h.magnetic_course_rad + var;
            const double speed = s.speed_kn + dv + s.speed_harmonic_kn * std::cos(psi - deg_to_rad(s.speed_harmonic_toward_deg));
            const double leeway = deg_to_rad(s.leeway_deg) * std::sin(deg_to_rad(s.wind_from_deg) - psi);
            const double track = psi - leeway;
            const double ge = speed * std::sin(track) + ce + s.velocity_noise_kn * normal(rng);
            const double gn = speed * std::cos(track) + cn + s.velocity_noise_kn * normal(rng);
            se += ge, sn += gn;
            psi_s += std::sin(psi), psi_c += std::cos(psi);
            cog.push_back(std::atan2(ge, gn));
            sog.push_back(std::hypot(ge, gn));
        }
        SimulatedGnssLeg l;
        l.leg.compass_course_deg = s.compass_courses_deg[i];
        const double mean_cog = std::atan2(se, sn);
        l.leg.cog_deg = wrap_360(rad_to_deg(mean_cog));
        l.leg.sog_kn = std::hypot(se, sn) / n;
        l.leg.n = n;
        if (n > 1) {
            double c2 = 0, s2 = 0;
            for (int k = 0; k < n; ++k) {
                c2 += std::pow(wrap_pi(cog[static_cast<std::size_t>(k)] - mean_cog), 2);
                s2 += std::pow(sog[static_cast<std::size_t>(k)] - l.leg.sog_kn, 2);
            }
            // A noise-free leg has no spread: it then gives none (the swing's defaults apply).
            if (c2 > 1e-20) l.leg.cog_sd_deg = rad_to_deg(std::sqrt(c2 / (n - 1)));
            if (s2 > 1e-20) l.leg.sog_sd_kn = std::sqrt(s2 / (n - 1));
        }
        l.true_heading_deg = wrap_360(rad_to_deg(std::atan2(psi_s, psi_c)));
        l.deviation_deg = rad_to_deg(on_compass_course(s.ship, s.field, kk).deviation_rad);
        out.push_back(l);
    }
    return out;
}

}  // namespace binnacle
