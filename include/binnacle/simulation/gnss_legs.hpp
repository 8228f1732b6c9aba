// binnacle/simulation/gnss_legs.hpp -- a simulated GNSS swing: a Poisson ship steered on compass courses
// in a current, its GNSS receiver sampled once a second, each leg reduced to its means as an adjuster
// would (docs/gnss-swing.md). The referee of gnss_swing's tests, and what `binnacle simulate gnss` prints.
//
// On each leg the ship is steadied on its compass course KKᵢ (plus the leg's steering error) by the Poisson
// simulator (on_compass_course: magnetic heading θᵢ), then yaws about it; on each 1-s sample it heads
// ψ = θᵢ + yaw(t) + var and moves over the ground at
//     g = Vᵢ(ψ)·u(ψ − α(ψ)) + cᵢ + noise,
// Vᵢ(ψ) = V + ΔVᵢ + a·cos(ψ − toward) (the speed through the water: a leg's own offset, a change with the
// heading), α(ψ) = α₀·sin(wind_from − ψ) the leeway (to port with the wind on the starboard side), cᵢ the
// current (changing linearly from the first leg to the last), the noise white in each component.
// Degrees and knots at this edge.
#pragma once

#include <cstdint>
#include <vector>

#include "binnacle/core/earth_field.hpp"
#include "binnacle/core/gnss_swing.hpp"
#include "binnacle/ship/simulator.hpp"

namespace binnacle {

struct GnssSwingScenario {
    PoissonShip ship;
    EarthField field;
    double variation_deg = 0;
    std::vector<double> compass_courses_deg{0, 45, 90, 135, 180, 225, 270, 315};
    double speed_kn = 6.0;                 ///< V, through the water
    double current_set_deg = 0;            ///< where the current flows to, degrees true
    double current_drift_kn = 0;
    double current_change_east_kn = 0;     ///< the current's change from the first leg to the last
    double current_change_north_kn = 0;
    int samples_per_leg = 120;             ///< 1-s samples of each leg's steady run
    double velocity_noise_kn = 0.08;       ///< GNSS velocity noise, each component of each sample
    double yaw_amplitude_deg = 2.0;        ///< the helmsman's sinusoidal yaw about the course
    double yaw_period_s = 20.0;
    /// Each leg's own speed offset ΔVᵢ and compass course error as steered (normal, these sds): by default
    /// what GnssSwingOptions states (0.05 kn, 0.3°), so that a default swing's errors are the ones it states.
    double speed_sd_kn = 0.05;
    double compass_sd_deg = 0.3;
    double speed_harmonic_kn = 0;          ///< a: the speed through the water faster by a heading `toward`
    double speed_harmonic_toward_deg = 0;
    double leeway_deg = 0;                 ///< α₀, the leeway with the wind on the beam
    double wind_from_deg = 0;
    std::uint64_t seed = 1;
};

/// One simulated leg: what the adjuster writes down, and the truth.
struct SimulatedGnssLeg {
    GnssLeg leg;                   ///< compass course steered, COG/SOG of the mean velocity, n, sample sds
    double true_heading_deg = 0;   ///< the mean true heading over the leg
    double deviation_deg = 0;      ///< δ of the ship on the leg's compass course (Poisson simulator)
};

/// The swing's legs. Throws DomainError when the ship shows no heading on a course (its field too strong).
std::vector<SimulatedGnssLeg> simulate_gnss_legs(const GnssSwingScenario& scenario);

}  // namespace binnacle
