// Test support: a simulated voyage as NMEA sentence structs. The compass reading comes from the Poisson
// ship (simulator.hpp, the referee): on true heading T the magnetic course is θ = T − variation, the
// simulator gives the compass course KK(θ); sensor noise is added to what the sentences carry.
#pragma once

#include <cmath>
#include <functional>
#include <optional>
#include <random>
#include <vector>

#include "binnacle/core/angle.hpp"
#include "binnacle/nmea/nmea.hpp"
#include "binnacle/ship/simulator.hpp"

namespace binnacle::testing {

struct Leg {
    double true_course_deg = 0;
    double duration_s = 3600;
    double speed_knots = 12;
    double turn_deg_per_min = 0;  ///< a continuous turn from true_course_deg
    double sentence_interval_s = 1;  ///< > 1 makes a gappy leg
    bool null_speed = false;      ///< RMC with the speed field empty
};

struct VoyageSetup {
    PoissonShip ship;
    EarthField field{17500, 46000};
    double variation_deg = 0;       ///< used when variation_at is empty
    std::function<double(double lat, double lon)> variation_at;
    double lat_deg = 54.5, lon_deg = 18.6;
    double gyro_error_deg = 0;      ///< true = gyro + error: the gyro reads T − error
    double compass_ar_sd_deg = 0.5; ///< AR(1) compass error, correlation time compass_ar_tau_s
    double compass_ar_tau_s = 10;
    double compass_white_sd_deg = 0.1;
    double gyro_sd_deg = 0.05;
    double yaw_amplitude_deg = 1.0;
    double yaw_period_s = 25;
    bool send_rot = true;
    bool hdg_variation = false;     ///< fill HDG's variation field with the true variation
    nmea::Date date{2026, 6, 1};
    std::uint64_t seed = 1;
};

/// Writes sentences leg by leg; call sail() repeatedly (time and noise continue).
class Voyage {
public:
    explicit Voyage(VoyageSetup s, double t0 = 1.78e9) : s_(std::move(s)), t_(t0), rng_(s_.seed) {}

    double time() const { return t_; }
    VoyageSetup& setup() { return s_; }

    /// The variation the voyage uses at its position.
    double variation() const { return s_.variation_at ? s_.variation_at(s_.lat_deg, s_.lon_deg) : s_.variation_deg; }

    /// f(time, const nmea::Sentence&) for every sentence of the legs.
    template <class F>
    void sail(const std::vector<Leg>& legs, F&& f) {
        std::normal_distribution<double> z(0.0, 1.0);
        for (const Leg& leg : legs) {
            const double start = t_;
            while (t_ < start + leg.duration_s) {
                const double dt_leg = t_ - start;
                const double yaw_w = 2 * pi / s_.yaw_period_s;
                const double T = leg.true_course_deg + leg.turn_deg_per_min * dt_leg / 60.0 +
                                 s_.yaw_amplitude_deg * std::sin(yaw_w * t_);
                const double rot = leg.turn_deg_per_min + s_.yaw_amplitude_deg * yaw_w * std::cos(yaw_w * t_) * 60.0;
                const double var = variation();
                const double theta = wrap_360(T - var);
                const SimulatedHeading h = on_magnetic_course(s_.ship, s_.field, deg_to_rad(theta));
                const double rho = std::exp(-leg.sentence_interval_s / s_.compass_ar_tau_s);
                ar_ = rho * ar_ + std::sqrt(1 - rho * rho) * s_.compass_ar_sd_deg * z(rng_);
                const double kk = wrap_360(rad_to_deg(h.compass_course_rad) + ar_ + s_.compass_white_sd_deg * z(rng_));
                const double gyro = wrap_360(T - s_.gyro_error_deg + s_.gyro_sd_deg * z(rng_));

                nmea::Hdt hdt;
                hdt.talker = {{'H', 'E'}};
                hdt.heading_deg = gyro;
                f(t_, nmea::Sentence(hdt));
                nmea::Hdg hdg;
                hdg.talker = {{'H', 'C'}};
                hdg.heading_deg = kk;
                if (s_.hdg_variation) hdg.variation_deg = var;
                f(t_ + 0.05, nmea::Sentence(hdg));
                if (s_.send_rot) {
                    nmea::Rot r;
                    r.talker = {{'H', 'E'}};
                    r.rate_deg_per_min = rot;
                    r.status = nmea::Status::valid;
                    f(t_ + 0.06, nmea::Sentence(r));
                }
                nmea::Rmc rmc;
                rmc.talker = {{'G', 'P'}};
                rmc.status = nmea::Status::valid;
                rmc.latitude_deg = s_.lat_deg;
                rmc.longitude_deg = s_.lon_deg;
                if (!leg.null_speed) rmc.speed_knots = leg.speed_knots;
                rmc.course_true_deg = wrap_360(T);
                rmc.date = s_.date;
                rmc.mode = nmea::Mode::autonomous;
                f(t_ + 0.07, nmea::Sentence(rmc));
                t_ += leg.sentence_interval_s;
            }
        }
    }

private:
    VoyageSetup s_;
    double t_;
    std::mt19937_64 rng_;
    double ar_ = 0;
};

/// The example ship of the single-course study (docs/single-course.md), made from chosen coefficients.
inline PoissonShip ship_with(const Coefficients& c, double lambda, const EarthField& field) {
    return PoissonShip::from_coefficients(c, lambda, field);
}

inline Leg leg(double course_deg, double duration_s, double speed_knots = 12, double turn_deg_per_min = 0,
               double interval_s = 1, bool null_speed = false) {
    Leg l;
    l.true_course_deg = course_deg;
    l.duration_s = duration_s;
    l.speed_knots = speed_knots;
    l.turn_deg_per_min = turn_deg_per_min;
    l.sentence_interval_s = interval_s;
    l.null_speed = null_speed;
    return l;
}

/// Legs on the given true courses, each `duration_s`.
inline std::vector<Leg> legs_on(const std::vector<double>& courses, double duration_s) {
    std::vector<Leg> legs;
    for (const double c : courses) {
        Leg l;
        l.true_course_deg = c;
        l.duration_s = duration_s;
        legs.push_back(l);
    }
    return legs;
}

}  // namespace binnacle::testing
