// binnacle/simulation/voyage.hpp -- a simulated voyage written as a bridge's NMEA 0183 log (docs/voyage.md).
//
// A Poisson ship (heel.hpp's PoissonShip3D: soft iron a..k dimensionless, permanent P, Q, R in nT) sails
// a route -- course legs or waypoints -- from a start position and UTC time, turning at a set rate of turn.
// Along the track the Earth's field (declination, H, Z) comes from WMM2025 at the ship's position and time
// (geomagnetism.hpp), so the exact coefficients A..E change as H and Z change (docs/model.md §2). At every
// instant the compass reading is the simulator's exact forward physics (heel.hpp `on_magnetic_course`,
// Poisson's three equations with the roll as heel), never the coefficient model:
//
//     true heading ψ = course over ground χ + yaw          (the bow yaws; the track does not;
//                                                          with a Current, χ is the course through the
//                                                          water and the current is added over the ground)
//     magnetic heading θ = ψ − variation                    (variation = WMM declination, east positive)
//     deviation δ = θ − KK(θ, field, heel)                  (east positive)
//     compass heading KK = θ − δ,  so  KK + δ + variation = ψ.
//
// The sensors add their noise to these exact values and the log is written as NMEA 0183 sentences with
// correct checksums and CR LF, each line optionally prefixed by a UTC timestamp. A per-second truth record
// carries every exact quantity. Everything is deterministic from the seed (std::mt19937_64 with the
// project's own normal deviates, so the same seed gives the same log with any standard library).
//
// Conventions: angles in degrees at this edge, headings and courses clockwise from north in [0, 360),
// deviation, variation and heel east/starboard positive; fields in nT; speeds in knots unless the name
// says m/s; times in seconds from the start (t_s) or Unix milliseconds UTC (unix_ms, no leap seconds).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "binnacle/sea/bearing.hpp"
#include "binnacle/core/coefficients.hpp"
#include "binnacle/sea/geomagnetism.hpp"
#include "binnacle/ship/heel.hpp"

namespace binnacle::voyage {

// ---------------------------------------------------------------------------------------------------
// The route

/// Which way a course leg's turn goes: the shorter way round (exactly 180° goes to starboard), or forced.
enum class TurnDirection { shortest, port, starboard };

/// How the ship sails between waypoints: on the geodesic (great circle; track control), or on the rhumb
/// line (constant true course).
enum class Track { geodesic, rhumb };

/// A course leg: steer a constant true course (a rhumb line) at a speed for a time.
struct Leg {
    double course_deg = 0;     ///< true course, [0, 360)
    double speed_kn = 12;      ///< speed over the ground (no current, no leeway), knots, (0, 60]
    double duration_s = 3600;  ///< seconds, counted from the start of the turn onto this course (> the turn)
    TurnDirection turn = TurnDirection::shortest;  ///< the turn from the previous leg's course
};

/// A waypoint of a route that starts at Spec::start.
struct Waypoint {
    GeoPosition position;  ///< degrees
    double speed_kn = 12;  ///< speed on the leg towards this waypoint, knots, (0, 60]
};

/// Exactly one of `legs` and `waypoints` is non-empty.
struct Route {
    std::vector<Leg> legs;
    std::vector<Waypoint> waypoints;
    Track track = Track::geodesic;  ///< for waypoints only (legs are rhumb lines by definition)
};

/// How the ship moves about her track.
struct Motion {
    /// The autopilot's rate of turn in a course change, degrees per second, (0, 5]. Merchant ships turn at
    /// 10–30°/min (0.17–0.5°/s) in open water.
    double rate_of_turn_deg_per_s = 0.4;
    /// Time to build up the rate of turn at the start of a turn and to take it off at the end, s, [0, 120]:
    /// a constant angular acceleration rate/ramp, so the rate of turn is a trapezoid (a triangle for small
    /// course changes) and never exceeds `rate_of_turn_deg_per_s`.
    double turn_ramp_s = 10;
    /// Steering noise (yaw about the course): standard deviation, degrees, [0, 10]. A sum of 4 sinusoids
    /// with periods drawn in [0.7, 1.4] × yaw_period_s and random phases, each of amplitude
    /// yaw_sd_deg·√(2/4) — a smooth narrow-band yaw whose rate adds to the rate of turn.
    double yaw_sd_deg = 0;
    double yaw_period_s = 60;  ///< [2, 600]
    /// Roll: the amplitude of a regular roll of the same energy (the rms × √2), degrees, [0, 20]; a sum of
    /// 3 sinusoids of periods roll_period_s × (0.93, 1, 1.07), random phases, each of amplitude
    /// roll_amplitude_deg/√3. The roll is the heel of heel.hpp (starboard down positive): the compass
    /// shows the exact heeling error.
    double roll_amplitude_deg = 0;
    double roll_period_s = 12;  ///< [2, 60]
    double trim_deg = 0;        ///< a constant trim, bow down positive, degrees, [−5, 5]
};

// ---------------------------------------------------------------------------------------------------
// The sensors. A rate gives the sentences per second; 1000/rate_hz must be a whole number of
// milliseconds (0.01 … 50 Hz: 1, 2, 4, 5, 10, 20, 25, 50; 0.5, 0.2 …). Talkers are two characters,
// upper-case letters or digits.

/// The transmitting magnetic compass or fluxgate: HDG (heading = the compass heading; deviation field null).
struct CompassSensor {
    bool enabled = true;
    std::string talker = "HC";
    double rate_hz = 10;
    double noise_sd_deg = 0.2;    ///< white Gaussian noise on the compass heading, degrees, [0, 10]
    double resolution_deg = 0.1;  ///< the reading is rounded to a multiple of this, degrees, [0.001, 1]
    bool variation_field = true;  ///< fill HDG's variation field (WMM at the true position, 0.1°)
};

/// The gyro compass: HDT and/or THS (mode A).
struct GyroSensor {
    bool enabled = true;
    std::string talker = "HE";
    double rate_hz = 1;
    double error_deg = 0;  ///< constant gyro error, degrees, reading − true (0.5 = "0.5° high"), [−10, 10]
    double noise_sd_deg = 0.05;   ///< white Gaussian noise, degrees, [0, 5]
    double resolution_deg = 0.1;  ///< [0.001, 1]
    bool hdt = true;
    bool ths = false;
};

/// The rate-of-turn indicator: ROT, degrees per minute, negative to port, status A.
struct RotSensor {
    bool enabled = true;
    std::string talker = "TI";
    double rate_hz = 1;
    double noise_sd_deg_per_min = 0.5;  ///< white Gaussian noise, degrees per minute, [0, 60]
};

/// The GNSS receiver: RMC, GGA, VTG, ZDA.
struct GnssSensor {
    bool enabled = true;
    std::string talker = "GP";
    double rate_hz = 1;
    /// Position error, per axis (north, east): a first-order Gauss–Markov process of this standard
    /// deviation, metres, [0, 100] ...
    double position_sd_m = 2.5;
    /// ... and this correlation time, s, [0, 3600] (0 = white noise).
    double position_correlation_s = 60;
    double velocity_sd_mps = 0.05;  ///< white noise on each velocity component (SOG/COG), m/s, [0, 5]
    bool rmc = true, gga = true, vtg = true, zda = true;
    bool variation_field = true;  ///< fill RMC's variation (WMM, 0.1°); VTG's magnetic course always uses it
    double antenna_height_m = 20;  ///< GGA altitude above mean sea level, metres, [−100, 1000]
    int satellites = 10;           ///< GGA satellites in use, [0, 99]
    double hdop = 0.9;             ///< GGA HDOP, [0.1, 99]
};

/// A three-axis magnetometer at the compass: XDR with ROLL (degrees) and the field at the compass in the
/// level frame (MAGX forward, MAGY starboard, MAGZ down; tilt-compensated), nT, null unit field (the
/// HMR3000 convention of nmea.hpp), whole nT.
struct MagnetometerSensor {
    bool enabled = false;
    std::string talker = "HC";
    double rate_hz = 1;
    double noise_sd_nT = 20;  ///< white Gaussian noise on each axis, nT, [0, 5000]
};

struct Sensors {
    CompassSensor compass;
    GyroSensor gyro;
    RotSensor rot;
    GnssSensor gnss;
    MagnetometerSensor magnetometer;
};

/// A step change of the ship's permanent magnetism (a slipped corrector magnet, a new cargo): from
/// `after_s` seconds after the start on, P, Q and R are the ship's plus these, nT.
struct Drift {
    double after_s = 0;                      ///< [0, the voyage's duration]
    double dP_nT = 0, dQ_nT = 0, dR_nT = 0;  ///< each |…| ≤ 50000
};

/// A tidal or ocean current, constant over the voyage. With one (drift_kn > 0) the route's legs are sailed
/// through the water: a leg's course_deg is the ship's course through the water (her true heading, about
/// which she yaws) and its speed_kn her speed through the water, and the current is added over the
/// ground: ground velocity = V·u(course) + c, u(x) = (sin x, cos x). So the GNSS's COG and SOG (and the
/// truth's cog_deg, sog_kn) are over the ground and differ from the heading by the drift angle: the
/// situation of a GNSS swing (docs/gnss-swing.md). A current needs course legs (waypoints would need the
/// ship to crab onto her track): Voyage refuses it with waypoints.
struct Current {
    double set_deg = 0;   ///< the direction the current flows towards, degrees true, [0, 360]
    double drift_kn = 0;  ///< its speed, knots, [0, 10]; 0: no current (the route is over the ground)
};

/// The prefix of each line: none, ISO 8601 UTC with milliseconds ("2026-06-01T12:00:00.100Z "), or Unix
/// seconds with milliseconds ("1780315200.100 ").
enum class Timestamps { none, iso, unix_seconds };

/// Everything that defines a voyage. A value type.
struct Spec {
    PoissonShip3D ship;              ///< a..f, g, h, k dimensionless; P, Q, R nT
    GeoPosition start;               ///< degrees, |lat| ≤ 80
    std::int64_t start_unix_ms = 0;  ///< UTC, ms since 1970-01-01T00:00:00Z
    Route route;
    Motion motion;
    Sensors sensors;
    std::vector<Drift> drifts;
    Current current;                 ///< none by default
    std::uint64_t seed = 1;
    Timestamps timestamps = Timestamps::iso;
    bool allow_outside_model = false;  ///< evaluate WMM2025 outside 2025.0–2030.0 (extrapolated)
};

// ---------------------------------------------------------------------------------------------------
// What happened

/// The ship's motion at one instant, noise-free.
struct Kinematics {
    double t_s = 0;                       ///< seconds from the start
    GeoPosition position;                 ///< degrees
    double course_over_ground_deg = 0;    ///< χ, the track's direction, [0, 360) (with a Current: over the ground)
    double speed_kn = 0;                  ///< over the ground (with a Current: of the ground velocity)
    double true_heading_deg = 0;          ///< ψ = χ + yaw, [0, 360)
    double rate_of_turn_deg_per_min = 0;  ///< dψ/dt, negative to port
    double heel_deg = 0;                  ///< the roll, starboard down positive
    double trim_deg = 0;                  ///< bow down positive
    int leg = 0;                          ///< 0-based: the leg being sailed (or turned onto)
    bool turning = false;                 ///< in a course change
};

/// The exact state at one instant: the truth record (one a second in `Voyage::run`).
struct Truth {
    Kinematics kinematics;
    std::int64_t unix_ms = 0;
    double variation_deg = 0;         ///< WMM2025 declination at the position and time, east positive
    double magnetic_heading_deg = 0;  ///< θ = ψ − variation, [0, 360)
    double deviation_deg = 0;         ///< δ, exact (Poisson, with the heel), east positive, (−180, 180]
    double compass_heading_deg = 0;   ///< KK = θ − δ, noise-free, [0, 360)
    double hk_ratio = 1;              ///< horizontal field at the compass / H
    double H_nT = 0, Z_nT = 0;        ///< WMM2025 horizontal and vertical (down) intensity
    CoefficientsDeg
        coefficients;   ///< the ship's exact A..E at this place (PoissonShip::coefficients), degrees
    double lambda = 1;  ///< 1 + (a + e)/2
    double P_nT = 0, Q_nT = 0, R_nT = 0;  ///< the permanent magnetism in force (drifts applied)
};

/// Receives each NMEA line: the optional timestamp prefix, the sentence, CR LF. The view is valid only
/// during the call.
using LineSink = std::function<void(std::string_view line)>;
/// Receives the truth once a second (t = 0, 1, 2 … s).
using TruthSink = std::function<void(const Truth&)>;

struct RunStats {
    std::uint64_t lines = 0;       ///< NMEA lines written
    std::uint64_t truth_rows = 0;  ///< truth records
    std::uint64_t bytes = 0;       ///< bytes of NMEA lines, CR LF and prefixes included
};

/// The voyage: validates the spec, lays out the track (straight legs and turns) and draws the yaw and roll
/// from the seed. Immutable and cheap to copy (the track is shared).
class Voyage {
  public:
    /// Throws InputError whose field names the spec member as VOYAGE.json spells it ("legs[2].speed_kn",
    /// "sensors.compass.rate_hz", "waypoints[1]" …) for anything out of range, a route that cannot be
    /// sailed at this rate of turn, a track beyond 80° of latitude or where H < 2000 nT (NOAA's blackout
    /// zone: no compass works), a time outside the model's validity (unless allowed), a voyage longer
    /// than 8 days or of more than 200 million lines.
    Voyage(Spec spec, GeomagneticModel model);

    const Spec& spec() const noexcept;
    /// The voyage's length, seconds (the log covers [0, floor(duration) whole ms]).
    double duration_s() const noexcept;
    /// The NMEA lines `run` writes (for progress and for the tests).
    std::uint64_t expected_lines() const noexcept;

    /// The noise-free motion at t seconds (clamped to [0, duration]).
    Kinematics kinematics_at(double t_s) const;
    /// The exact state at t seconds: the field at the exact position and time (run uses the same at whole
    /// seconds, and interpolates the field linearly between whole seconds for the samples in between).
    Truth truth_at(double t_s) const;

    /// Writes the log: every sensor's sentences in time order (at one instant: RMC, GGA, VTG, ZDA, HDT,
    /// THS, ROT, HDG, XDR), and the truth once a second. Deterministic from the seed; calling it again
    /// gives the same lines. Exceptions from the sinks propagate.
    RunStats run(const LineSink& lines, const TruthSink& truth = {}) const;

  private:
    struct Impl;
    std::shared_ptr<const Impl> impl_;
};

// ---------------------------------------------------------------------------------------------------
// Helpers (also for the CLI and the tests)

/// Unix milliseconds of a UTC calendar time (proleptic Gregorian, no leap seconds). Throws InputError for
/// an impossible date or a second outside [0, 60).
std::int64_t unix_ms_from_utc(int year, int month, int day, int hour, int minute, double second);
/// "2026-06-01T12:00:00.100Z" (Timestamps::iso) or "1780315200.100" (unix_seconds); "" for none.
std::string format_timestamp(std::int64_t unix_ms, Timestamps format);
/// The decimal year of an instant, continuous: year + (time since 1 January 00:00 UTC) / (length of the
/// year); at midnight it is geomagnetism.hpp's decimal_year_from_date (NOAA's convention).
double decimal_year(std::int64_t unix_ms);
/// "$" + body + "*hh" + CR LF, hh the XOR checksum in upper-case hex.
std::string nmea_sentence(std::string_view body);

/// The truth CSV: the header line and one row (each ends with "\n"); columns in docs/voyage.md.
std::string truth_csv_header();
std::string truth_csv_row(const Truth& t);

}  // namespace binnacle::voyage
