// binnacle/monitor/monitor.hpp -- live deviation monitoring from the bridge's NMEA 0183 feed (docs/monitor.md).
//
// The pipeline, one DeviationMonitor (a plain value: copy it, keep one per compass):
//
//   feed(time, sentence)  compass heading (HDG; HDM when told it is uncorrected) paired with the true
//                         heading (HDT/THS, gyro error applied) within max_pair_gap_s;
//                         ROT, speed over ground (RMC/VTG), position (RMC/GGA), date (RMC/ZDA) kept;
//   steady windows        pairs grouped into windows of window_s; a window is kept only when the ship
//                         steadied (|rate of turn|, heading spread and speed tests) and is complete
//                         (no gap, enough samples, a variation); every rejection counted by reason;
//   observation           one per kept window: mean compass course, mean δ = true − variation − compass
//                         (east positive, wrapped to ±180°), its standard error from the scatter;
//   bins                  observations binned by compass course (bin_width_deg, default 10°);
//   estimation            two recursive exact-model least-squares estimates with exponential forgetting:
//                         B and C with A, D, E from the table ("single course"), and all of A…E ("full",
//                         used once the courses cover the circle);
//   alarms                deviation drift from the table, the Register's 3°, B or C moved: raised once,
//                         with hysteresis, with their evidence in standard errors;
//   report                MonitorReport, as text or JSON; actualization_candidate for the record;
//   without a gyro        no HDT/THS: the steady legs (gnss_log.hpp, streamed) of a rolling window fitted by
//                         the velocity circle (gnss_swing) each time a leg ends; the alarms use its A…E;
//                         COG is never the heading (MonitorReport::circle, docs/monitor.md §6).
//
// Radians inside; degrees in every public member (names say so); time in seconds of the feed's clock.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "binnacle/core/coefficients.hpp"
#include "binnacle/sea/geomagnetism.hpp"
#include "binnacle/nmea/nmea.hpp"
#include "binnacle/record/record.hpp"
#include "binnacle/core/compass_table.hpp"
#include "binnacle/core/gnss_swing.hpp"
#include "binnacle/monitor/gnss_log.hpp"

namespace binnacle {

/// Where the variation (declination) subtracted from the true heading comes from.
enum class VariationSource {
    model,      ///< the World Magnetic Model (or the caller's function) at the GNSS position and date
    hdg_field,  ///< the variation field of the HDG sentences (the sender's value)
    fixed,      ///< MonitorOptions::fixed_variation_deg
};

/// Variation (degrees, east positive) at latitude, longitude (degrees) and decimal year; empty when unknown.
using VariationFunction = std::function<std::optional<double>(double lat_deg, double lon_deg, double decimal_year)>;

struct MonitorOptions {
    // --- Observations -----------------------------------------------------------------------------
    /// A compass heading is paired with the true heading nearest in time within this gap, s.
    double max_pair_gap_s = 1.0;
    /// Take HDM as the compass heading (a fluxgate that sends its uncorrected heading as HDM). Off: HDM
    /// has deviation applied by the sender and is ignored.
    bool hdm_is_uncorrected = false;
    /// Only these talkers ("" = any): e.g. "HC" for the compass, "HE" for the gyro.
    std::string compass_talker, true_heading_talker;
    /// The known gyro error, degrees, true = gyro + error (low/E positive, high/W negative, as
    /// heading_reference.hpp). Applied to every HDT/THS heading.
    double gyro_error_deg = 0;

    VariationSource variation_source = VariationSource::model;
    double fixed_variation_deg = 0;       ///< for VariationSource::fixed, east positive
    /// For VariationSource::model: this function if set, else `model`, else WMM2025 from its default
    /// data directory (loaded by the constructor; InputError when the files are missing).
    VariationFunction variation_function;
    std::optional<GeomagneticModel> model;
    /// A position or a speed older than this (s, at the window's end) is not used.
    double max_fix_age_s = 30;

    // --- Steady windows -----------------------------------------------------------------------------
    double window_s = 60;                     ///< length of one averaging window, s
    double max_sample_gap_s = 5;              ///< a longer gap between pairs breaks the window
    int min_samples = 10;                     ///< heading pairs a window needs
    double max_rate_of_turn_deg_per_min = 5;  ///< |mean ROT| (or the fitted heading slope when no ROT)
    double max_heading_sd_deg = 1.5;          ///< standard deviation of the true heading in the window
    double min_speed_knots = 4;               ///< least speed over ground in the window; ≤ 0: not tested
    int batches = 6;                          ///< batch means for the window's standard error

    // --- Bins and estimation ------------------------------------------------------------------------
    double bin_width_deg = 10;       ///< compass-course bins; must divide 360
    double half_life_s = 30 * 86400.0;  ///< exponential forgetting, seconds of feed time; ≤ 0: none
    /// The table's coefficients as a prior, worth this many observations per coefficient (ridge): keeps
    /// the estimate defined (at the table) in directions the courses do not determine yet.
    double prior_observations = 0.01;
    /// The observation scatter assumed before data (degrees), worth one observation in σ̂².
    double sigma0_deg = 0.5;
    /// Coverage for the full (A…E) estimate: occupied bins (forgetting weight ≥ 0.5), no empty arc of
    /// 180° or more between them, and the information matrix's eigenvalue ratio at least this.
    int full_min_bins = 5;
    double full_min_eigen_ratio = 0.01;
    /// B and C are "separable" (both determined) when the 2 × 2 information's eigenvalue ratio is at
    /// least this (two courses ≳ 26° apart, not opposite).
    double bc_min_eigen_ratio = 0.05;

    // --- Alarms ------------------------------------------------------------------------------------
    double drift_limit_deg = 1;       ///< |δ_estimate − δ_table| on any compass course
    double deviation_limit_deg = 3;   ///< |δ_estimate| on any compass course (the Register's 3°)
    double coefficient_limit_deg = 1; ///< |B − B_T|, |C − C_T|, and (full mode) |A|, |D|, |E| changes
    /// Raised when value − limit ≥ alarm_sigma × SE (the excess is significant); cleared when the value
    /// falls below limit − hysteresis_deg.
    double alarm_sigma = 2;
    double hysteresis_deg = 0.25;
    /// Evidence must be this good: an alarm is raised only from a value whose SE is at most this (degrees);
    /// deviation alarms look only at the courses where the curve's SE is at most this.
    double max_alarm_se_deg = 0.5;
    /// Observations needed before any alarm or recommendation (a fresh monitor says "insufficient data").
    int min_observations = 10;

    // --- The directive force: the seed's second equation ---------------------------------------------
    /// H_k/H from a magnetometer at the compass (XDR MAGX forward, MAGY starboard, in the level frame, as
    /// nmea.hpp's XdrMagnetometer): the horizontal field there, averaged over the window, over the
    /// Earth's H from the model at the GNSS position. With it, one course fixes both B and C — the seed's
    /// eqs. (3) and (6) with the table's λ — instead of the λ-free eq. (3) alone. Off, or without XDR
    /// MAGX/MAGY, or with a VariationFunction (it gives no H): λ-free only.
    bool use_magnetometer = true;
    double magnetometer_unit_nT = 1.0;  ///< nT per unit of the XDR values (1: nT; 100: milligauss, the HMR3000's)
    /// Relative standard error of one window's H_k/H (the magnetometer's calibration and siting, the model's
    /// H): the eq. (6) row is weighted σ₀/hk_ratio_sd against the eq. (3) rows.
    double hk_ratio_sd = 0.01;
    int min_magnetometer_samples = 3;   ///< readings a window needs for its H_k/H

    /// Observations kept in memory for observations() (the oldest dropped first); counts are kept in full.
    std::size_t kept_observations = 10000;

    // --- Without a gyro: the velocity circle (docs/monitor.md §Without a gyro) -----------------------
    /// When the feed gives no true heading (no HDT/THS used), the same sentences go to a GnssLegFinder
    /// (gnss_log.hpp, these rules; its compass talker and HDM declaration are the monitor's), and each time
    /// a steady leg ends the legs that ended within this many seconds of it are fitted by the velocity
    /// circle (gnss_swing, core/gnss_swing.hpp): the current, the speed and A…E, which the alarms then use
    /// in place of the pair-based estimate. COG is never taken as the heading. > 0; default 3 h.
    double circle_window_s = 3 * 3600.0;
    GnssLogOptions circle_legs;
    GnssSwingOptions circle_swing;  ///< the circle's error model (each leg's variation is the monitor's)
};

/// One steady window, averaged. Degrees, east positive.
struct MonitorObservation {
    double time_s = 0;               ///< mean time of the window's samples
    double duration_s = 0;           ///< last − first sample time
    int samples = 0;                 ///< heading pairs averaged
    double compass_course_deg = 0;   ///< circular mean of the compass heading, [0, 360)
    double true_heading_deg = 0;     ///< circular mean of the true heading (gyro error applied), [0, 360)
    double deviation_deg = 0;        ///< mean δ
    double std_error_deg = 0;        ///< of the mean δ, from the scatter of batch means
    double sd_deg = 0;               ///< scatter of the samples' δ
    double rate_of_turn_deg_per_min = 0;
    double heading_sd_deg = 0;
    std::optional<double> speed_knots;  ///< least speed over ground in the window
    std::optional<double> latitude_deg, longitude_deg;
    double variation_deg = 0;
    VariationSource variation_source = VariationSource::model;
    std::string source;              ///< e.g. "HCHDG/HEHDT, variation WMM"
    /// H_k/H over the window: the magnetometer's mean horizontal field over the model's H (dimensionless),
    /// when MonitorOptions::use_magnetometer and the window had the readings; the single-course estimate
    /// then also uses the seed's eq. (6) with the table's λ.
    std::optional<double> hk_ratio;
};

/// Why a window was not made into an observation.
enum class RejectReason : std::uint8_t {
    gap,              ///< a gap longer than max_sample_gap_s between heading pairs
    too_few_samples,  ///< fewer than min_samples pairs
    turning,          ///< |rate of turn| above the limit
    spread,           ///< heading standard deviation above the limit
    slow,             ///< speed over ground below the limit
    no_speed,         ///< no speed over ground within max_fix_age_s (absent, not zero)
    no_position,      ///< VariationSource::model without a position within max_fix_age_s
    no_variation,     ///< no date, no HDG variation field, or the model refused the place/time
    incomplete,       ///< the last, unfinished window at flush()
};
inline constexpr std::size_t reject_reason_count = 9;
std::string to_string(RejectReason r);
std::string to_string(VariationSource s);

/// What happened to the input.
struct MonitorCounts {
    std::uint64_t sentences = 0;      ///< fed
    std::uint64_t used = 0;           ///< contributed (a heading, rate, speed, position or date)
    std::uint64_t ignored = 0;        ///< other sentences, other talkers, HDM not declared uncorrected
    std::uint64_t invalid = 0;        ///< status V, mode N/V/E/M, no fix, null heading
    std::uint64_t out_of_order = 0;   ///< time earlier than the last one: dropped
    std::uint64_t bad_time = 0;       ///< time not finite: dropped
    std::uint64_t pairs = 0;          ///< compass/true heading pairs formed
    std::uint64_t unpaired = 0;       ///< compass headings with no true heading within max_pair_gap_s
    std::uint64_t windows = 0;        ///< windows closed (observations + rejected)
    std::uint64_t observations = 0;
    std::uint64_t hk_observations = 0;  ///< observations with H_k/H (the magnetometer)
    /// Windows whose H_k/H came out outside [0.2, 3] — no compass works there, so the magnetometer's unit
    /// (magnetometer_unit_nT) or siting is wrong: the ratio is not used.
    std::uint64_t hk_implausible = 0;
    std::array<std::uint64_t, reject_reason_count> rejected{};
    std::uint64_t rejected_count(RejectReason r) const noexcept { return rejected[static_cast<std::size_t>(r)]; }
};

/// One compass-course bin: the deviation curve from data. Means and SE use the forgetting weights.
struct CourseBin {
    double from_deg = 0, to_deg = 0;     ///< [from, to)
    std::uint64_t count = 0;             ///< observations ever
    double weight = 0;                   ///< their forgetting weights now (one fresh observation = 1)
    double compass_course_deg = 0;       ///< weighted circular mean course in the bin
    double deviation_deg = 0;            ///< weighted mean δ
    std::optional<double> std_error_deg; ///< from the weighted scatter (≥ 2 observations)
    double table_deg = 0;                ///< the table's δ on compass_course_deg
    double estimate_deg = 0;             ///< the current estimate's δ there
};

enum class EstimateMode { single_course, full };
std::string to_string(EstimateMode m);

/// A least-squares estimate. Coefficients in degrees (exact × 180/π).
struct MonitorEstimate {
    CoefficientsDeg coefficients;        ///< B, C estimated; A, D, E the table's in single-course mode
    CoefficientsDeg std_errors;          ///< A, D, E zero in single-course mode
    double sigma_deg = 0;                ///< σ̂: scatter of one observation about the fit
    double effective_observations = 0;   ///< Σ forgetting weights
    double eigen_ratio = 0;              ///< smallest / largest eigenvalue of the data information
    bool determined = false;             ///< single: B and C separable; full: coverage met
};

enum class AlarmKind : std::uint8_t { deviation_drift, deviation_limit, b_moved, c_moved, ade_moved };
std::string to_string(AlarmKind k);

/// An alarm's state and evidence at its last evaluation.
struct Alarm {
    AlarmKind kind = AlarmKind::deviation_drift;
    bool active = false;
    double value_deg = 0;          ///< the quantity tested (|drift|, |δ|, |ΔB| …) at its worst
    double limit_deg = 0;
    double std_error_deg = 0;      ///< its standard error
    double sigmas = 0;             ///< (value − limit)/SE: how many SE beyond the limit
    std::optional<double> compass_course_deg;  ///< where (deviation alarms)
    double raised_time_s = 0;      ///< when last raised (when active)
    std::string message;
};

/// A raise or a clear, in order.
struct AlarmEvent {
    double time_s = 0;
    AlarmKind kind = AlarmKind::deviation_drift;
    bool raised = true;  ///< false: cleared
    double value_deg = 0, std_error_deg = 0;
    std::optional<double> compass_course_deg;
};

enum class Recommendation { insufficient_data, table_holds, actualize_now, full_adjustment_due };
std::string to_string(Recommendation r);

/// A course where data and table disagree most.
struct WorstCourse {
    double compass_course_deg = 0;
    double observed_deg = 0;   ///< data (bin mean) or estimate
    double table_deg = 0;
    double difference_deg = 0; ///< observed − table
    std::optional<double> std_error_deg;
    std::string basis;         ///< "bin" (data) or "estimate" (the curve's worst course)
};

/// The velocity-circle fit of a feed without a gyro: the legs of the window, the current, A…E.
struct MonitorCircle {
    double time_s = 0;              ///< when fitted: the end of its newest leg
    double window_s = 0;            ///< the window it looked back over
    double first_leg_start_s = 0;   ///< the start of its oldest leg
    int legs = 0;
    int distinct_courses = 0;
    GnssCurrent current;
    double speed_kn = 0;            ///< through the water
    std::optional<double> speed_sd_kn;
    CoefficientsDeg coefficients;   ///< exact × 180/π
    CoefficientsDeg std_errors;     ///< zero when nothing is left over (5 legs)
    std::array<double, 25> covariance{};  ///< of the exact A…E (GnssSwing::coefficient_covariance)
    std::optional<double> scatter_ratio;
    std::vector<std::string> warnings;  ///< the circle's (gnss_swing's)
    std::optional<double> latitude_deg, longitude_deg;  ///< the mean of the legs' positions
    double variation_deg = 0;       ///< the mean of the legs' variations
    std::vector<GnssLegResult> leg_results;  ///< each leg against the fit, oldest first
    std::vector<GnssLogLegSpan> spans;       ///< where each leg was in the feed (lines: sentence numbers)
};

/// The monitor's heading reference without a gyro: the legs it has, the fit, or why there is none.
struct MonitorCircleStatus {
    double window_s = 0;
    int legs_found = 0;             ///< steady legs found since the start
    int legs_in_window = 0;         ///< of them, ended within window_s of the report's time
    int legs_without_variation = 0; ///< found but not used: no variation (no position or date, no HDG field)
    std::array<int, 3> rejected{};  ///< steady stretches not made legs: too_short, slow, no_gnss (GnssLogRejection)
    std::optional<MonitorCircle> fit;  ///< the latest fit (kept until the next one)
    /// Empty when the latest legs gave the fit; else why the window's legs gave none (fewer than 5 courses,
    /// a half circle, no leg yet …).
    std::string why_no_fit;
};

struct MonitorReport {
    double time_s = 0;                 ///< last feed time
    std::string date;                  ///< last GNSS date YYYY-MM-DD, or empty
    CompassTable table;
    EstimateMode mode = EstimateMode::single_course;
    MonitorEstimate estimate;          ///< the one in force (mode)
    MonitorEstimate single_course;     ///< B, C with A, D, E from the table (λ-free)
    MonitorEstimate full;              ///< A…E (determined = coverage met)
    std::vector<CourseBin> bins;       ///< all bins, 0° upwards
    int occupied_bins = 0;
    double largest_gap_deg = 360;      ///< the largest arc without an occupied bin
    std::vector<WorstCourse> worst_courses;  ///< the estimate's worst course, then the worst bins
    double max_drift_deg = 0;          ///< max |δ_estimate − δ_table| over the circle (1° scan)
    double max_drift_course_deg = 0;
    double max_deviation_deg = 0;      ///< max |δ_estimate| over the circle
    double max_deviation_course_deg = 0;
    std::vector<Alarm> alarms;         ///< every kind, active or not
    std::vector<AlarmEvent> events;    ///< raises and clears, oldest first
    Recommendation recommendation = Recommendation::insufficient_data;
    std::optional<double> recommended_course_deg;  ///< actualize_now: the course the ship is steering
    std::string recommendation_text;
    MonitorCounts counts;
    std::optional<MonitorObservation> last_observation;
    /// Present only when the feed gave no true heading (no HDT/THS used): the velocity circle. With a fit,
    /// `mode` is full, `estimate` is the circle's and the alarms, the drift and the recommendation rest on it.
    std::optional<MonitorCircleStatus> circle;
};

/// The monitor. A value type: copyable, no hidden globals; not thread-safe (one feeder).
class DeviationMonitor {
public:
    /// `table`: the record's coefficients (exact) and λ. Throws InputError for bad options (a bin width
    /// that does not divide 360, non-positive window, …) or when WMM is needed and cannot be loaded.
    explicit DeviationMonitor(const CompassTable& table, MonitorOptions options = {});

    /// One sentence at `time_s` (seconds, UTC since the epoch or any monotone clock). Never throws for
    /// what is in the sentence: everything unusable is counted.
    void feed(double time_s, const nmea::Sentence& sentence);
    /// Resolves the last pending pair and drops the unfinished window (counted as incomplete).
    void flush();
    /// An observation from elsewhere (a sun azimuth, a leading line): binned and estimated like a window's.
    void add_observation(const MonitorObservation& observation);
    /// The observations of an earlier run of this monitor (its state file, state.hpp), oldest first, into a
    /// fresh monitor (nothing fed or added yet; std::logic_error otherwise): each added as when its window
    /// closed, so the estimates, bins, alarms and events are what the earlier run had after them (the
    /// counts' `observations` includes them). The feed is then taken as having a true heading (observations
    /// come from pairs: no velocity circle), and its clock as standing at the newest observation's time (a
    /// sentence before it is out of order). InputError as add_observation.
    void restore(const std::vector<MonitorObservation>& observations);

    MonitorReport report() const;
    const MonitorCounts& counts() const noexcept { return counts_; }
    const std::deque<MonitorObservation>& observations() const noexcept { return observations_; }
    const MonitorOptions& options() const noexcept { return options_; }
    const CompassTable& table() const noexcept { return table_; }

    /// The recursive state of one estimator (information form), public for tests and persistence.
    template <int N>
    struct Information {
        std::array<double, N * N> lambda{};  ///< Σ w J Jᵀ (row-major)
        std::array<double, N> eta{};         ///< Σ w J y
        double yy = 0;                       ///< Σ w y²
        double weight = 0;                   ///< Σ w
        void decay(double factor) noexcept;
        void add(const std::array<double, N>& j, double y) noexcept;
    };

private:
    struct Sample {
        double t = 0, compass_deg = 0, true_deg = 0;
        std::optional<double> hdg_variation_deg;
    };
    struct Timed {
        double t = 0, value = 0;
    };
    struct Window {
        std::vector<Sample> samples;
        std::vector<Timed> rot;
        std::vector<Timed> speed;
        std::vector<Timed> hk;  ///< the magnetometer's horizontal field, nT
        bool active = false;
    };
    struct Position {
        double t = 0, lat = 0, lon = 0;
    };
    struct BinState {
        std::uint64_t count = 0;
        double w = 0, w2 = 0, wd = 0, wdd = 0, ws = 0, wc = 0;
        /// The forgetting of the estimators (MonitorOptions::half_life_s): every weighted sum by `factor`,
        /// the sum of squared weights by its square.
        void decay(double factor) noexcept {
            w *= factor, w2 *= factor * factor, wd *= factor, wdd *= factor, ws *= factor, wc *= factor;
        }
    };

    void on_compass(double t, double heading_deg, std::optional<double> variation_deg, const nmea::Talker& talker);
    void on_true(double t, double heading_deg, const nmea::Talker& talker);
    void resolve_pending(std::optional<double> next_true_t, double next_true_deg);
    void add_pair(const Sample& s);
    void close_window();
    void reject(RejectReason r);
    void decay_to(double t);
    /// sin KK and cos KK of the observation's compass course, computed once by add_observation().
    void update_estimates(const MonitorObservation& o, double sin_kk, double cos_kk);
    void evaluate_alarms(double t);
    /// Without a gyro: the sentence to the leg finder; its new legs into the window, fitted.
    void feed_circle(double t, const nmea::Sentence& sentence);
    void take_circle_legs();
    void fit_circle(double t);

    CompassTable table_;
    MonitorOptions options_;
    MonitorCounts counts_;

    double last_time_ = 0;
    bool have_time_ = false;
    std::optional<Sample> pending_;
    std::optional<Timed> last_true_;
    std::string compass_label_, true_label_;
    std::optional<Timed> last_speed_;
    std::optional<Position> last_position_;
    std::optional<nmea::Date> last_date_;
    Window window_;

    double est_time_ = 0;
    bool est_started_ = false;
    Information<2> bc_;
    Information<5> full_;
    Coefficients bc_estimate_, full_estimate_;
    std::vector<BinState> bins_;
    std::deque<MonitorObservation> observations_;
    std::optional<MonitorObservation> last_observation_;
    std::vector<Alarm> alarms_;
    std::vector<AlarmEvent> events_;

    // Without a gyro
    struct CircleLeg {
        GnssLeg leg;
        GnssLogLegSpan span;
    };
    bool true_heading_used_ = false;
    std::optional<GnssLegFinder> circle_finder_;
    std::deque<CircleLeg> circle_legs_;
    MonitorCircleStatus circle_;
};

/// The report in a navigator's words (several lines, ending with a newline).
std::string monitor_report_text(const MonitorReport& report);
/// The report as JSON (docs/monitor.md §JSON): degrees, east positive, null where absent.
std::string monitor_report_json(const MonitorReport& report, int indent = 2);
/// One observation as a JSON object (one line), for streams.
std::string monitor_observation_json(const MonitorObservation& observation);

/// The single-course estimate as an actualization for the record: on the course of the last
/// observation (the course being steered), δ of the estimated curve (the table's A, D, E with the
/// estimated B, C), H_k/H not measured (hk_method "none": the ratio eq. (4) predicts with the record's λ,
/// m_hk = 0), B, C, ΔB, ΔC, the small-angle solution and the target reading from actualize(), m_ΔB and
/// m_ΔC the estimate's standard errors. `date` is the report's (empty when the feed had none: the caller
/// sets it); uid, compass_id, software_version and recorded_utc are left for the record. Throws
/// InputError when the report has no observation.
Actualization actualization_candidate(const MonitorReport& report, const std::string& adjustment_uid);

}  // namespace binnacle
