// binnacle/monitor/gnss_log.hpp -- the legs of a GNSS swing found in an NMEA 0183 log of a ship without a
// gyro (docs/gnss-swing.md, "Legs from a log"): the steady runs on one compass course, each reduced to the means
// gnss_swing (core/gnss_swing.hpp) takes.
//
// What is taken from the log:
//   compass heading  HDG's heading (the magnetic sensor heading: the compass course KK; HDG's deviation
//                    field is ignored, its variation field kept as the sender's variation); HDM only when
//                    declared uncorrected (hdm_is_uncorrected) and the log has no HDG. One talker: the
//                    one asked for, else the one with the most headings;
//   ground velocity  RMC's COG and SOG (status A, a usable mode), or VTG's true course and knots when the
//                    log has no RMC velocity;
//   position         RMC (status A) and GGA (a fix);
//   a gyro           HDT/THS are not used; the summary says the log had one.
// Time is the logger's time stamp, else the GNSS clock (nmea_io's LogClock), as `binnacle nmea`.
//
// A leg: a stretch of compass headings each within heading_tolerance_deg of the stretch's mean, with no
// gap longer than max_gap_s between headings; its first settle_s dropped (the end of the turn, the ship
// gathering her new track) and, when a heading out of the tolerance ended it, its last before_turn_s (the
// start of the next turn); then the GNSS velocity samples inside it, split where they have a gap longer
// than max_gap_s; each part lasting at least min_duration_s, with at least min_samples GNSS samples and a
// mean speed over the ground of at least min_sog_kn, is a leg. Degrees, knots, seconds at this edge.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "binnacle/core/gnss_swing.hpp"
#include "binnacle/nmea/nmea.hpp"

namespace binnacle {

struct GnssLogOptions {
    double heading_tolerance_deg = 3;  ///< every compass heading of a leg within this of the leg's mean, (0, 45]
    double min_duration_s = 60;        ///< a leg's least duration (first to last GNSS sample), > 0
    double settle_s = 20;              ///< dropped at the start of every steady stretch, ≥ 0
    /// Dropped at the end of a stretch that a heading out of the tolerance ended (the next turn: a turn
    /// builds up its rate, so its first degrees are still within the tolerance), ≥ 0.
    double before_turn_s = 10;
    double min_sog_kn = 1.0;           ///< a leg's least mean speed over the ground, ≥ 0
    double max_gap_s = 10;             ///< a longer gap in the compass headings or the GNSS ends (splits) a leg, > 0
    int min_samples = 10;              ///< GNSS samples a leg needs, ≥ 2
    bool hdm_is_uncorrected = false;   ///< take HDM as the compass heading when the log has no HDG
    std::string compass_talker;        ///< only this talker's HDG/HDM ("" = the most frequent)
    /// Put the sender's variation (the mean of HDG's variation field over the leg, else of RMC's) in
    /// GnssLeg::variation_deg. Off: the swing's own variation is used for every leg.
    bool sender_variation = false;
};

/// Where one leg came from.
struct GnssLogLegSpan {
    double start_s = 0, end_s = 0;   ///< first and last GNSS sample, seconds (Unix seconds with a timed log)
    long first_line = 0, last_line = 0;  ///< the log lines of the first and last sample used (1-based)
    int compass_samples = 0;         ///< compass headings averaged
    double heading_sd_deg = 0;       ///< their standard deviation about the mean
    std::optional<double> latitude_deg, longitude_deg;  ///< mean position over the leg (RMC/GGA)
    std::optional<double> sender_variation_deg;         ///< mean HDG (else RMC) variation field, east positive
};

/// A steady stretch not made a leg, and why.
struct GnssLogRejection {
    enum class Reason { too_short, slow, no_gnss };
    Reason reason = Reason::too_short;
    double start_s = 0, end_s = 0;
    long first_line = 0, last_line = 0;
    double compass_course_deg = 0;  ///< mean compass heading of the stretch
    std::optional<double> sog_kn;   ///< its mean speed over the ground (slow)
};
std::string to_string(GnssLogRejection::Reason r);

struct GnssLogSummary {
    std::uint64_t lines = 0;             ///< lines read
    std::uint64_t sentences = 0;         ///< parsed
    std::uint64_t untimed = 0;           ///< sentences without a time (before the log's first time)
    std::uint64_t out_of_order = 0;      ///< earlier than the previous one: dropped
    std::uint64_t compass_headings = 0;  ///< of the compass used
    std::uint64_t gnss_samples = 0;      ///< COG/SOG samples of the source used
    std::uint64_t positions = 0;
    std::uint64_t invalid = 0;           ///< null headings, status V, no fix, unusable modes, no COG
    std::string compass_source;          ///< e.g. "HCHDG"
    std::string gnss_source;             ///< "GPRMC" or "GPVTG"
    bool gyro_present = false;           ///< the log has HDT or THS (not used)
    std::string gyro_source;             ///< e.g. "HEHDT"
    int stretches = 0;                   ///< steady stretches of at least settle_s
    int turn_fragments = 0;              ///< shorter stretches (turns, yaw outliers): no time left after settling
    int gnss_splits = 0;                 ///< legs split by a GNSS gap
    std::vector<GnssLogRejection> rejected;
    int rejected_count(GnssLogRejection::Reason r) const noexcept;
};

struct GnssLogLegs {
    std::vector<GnssLeg> legs;         ///< in time order; note "log lines A–B", line = A
    std::vector<GnssLogLegSpan> spans;  ///< one per leg
    GnssLogSummary summary;
};

/// The finder, fed sentence by sentence (for a caller that already reads the log, and the tests).
class GnssLegFinder {
public:
    /// Throws InputError ("GNSS log options") for an option out of range.
    explicit GnssLegFinder(GnssLogOptions options = {});
    /// One parsed sentence at `time_s` from log line `line`. Never throws.
    void feed(double time_s, const nmea::Sentence& sentence, long line);
    /// Counts a line read (sentence or not) and a sentence that had no time.
    void count_line() noexcept { ++summary_.lines; }
    void count_untimed() noexcept { ++summary_.sentences, ++summary_.untimed; }
    /// The legs. Throws InputError naming `source` when the log has no compass heading, no GNSS COG/SOG,
    /// or no leg (the message gives the stretches rejected and why).
    GnssLogLegs finish(const std::string& source) const;

    // --- Streaming: the legs as they end (the deviation monitor without a gyro, monitor.hpp) ----------
    /// Turns streaming on (before the first feed): each steady stretch is closed as soon as the heading
    /// that ends it (out of the tolerance, or after a gap) is fed, by the same rules as finish(); its legs
    /// and rejections are kept for take_legs(), and every sample before the open stretch is dropped, so
    /// the memory held is the open stretch's. Only one compass is kept: the talker asked for, else the
    /// first heard (HDG; HDM only when declared uncorrected and heard before any HDG).
    void stream() noexcept { streaming_ = true; }
    /// Streaming: closes the open stretch as the end of the feed closes it (not as a turn: nothing dropped
    /// before its end).
    void close_stretch();
    /// Streaming: whether take_legs() has legs or rejections to give.
    bool has_legs() const noexcept { return !streamed_.legs.empty() || !streamed_.summary.rejected.empty(); }
    /// Streaming: the legs (with their spans) and the rejected stretches found since the last call, in time
    /// order, and the counts of stretches, turn fragments and GNSS splits since the start.
    GnssLogLegs take_legs();

    struct Compass {
        double t = 0, deg = 0;
        long line = 0;
        std::optional<double> variation_deg;
        std::uint16_t talker = 0;
        bool hdm = false;
    };
    struct Velocity {
        double t = 0, cog_deg = 0, sog_kn = 0;
        long line = 0;
        std::optional<double> variation_deg;
    };
    struct Fix {
        double t = 0, lat = 0, lon = 0;
    };

private:
    /// A steady stretch: compass indices, inclusive; `turned` when a heading out of the tolerance ended it.
    struct Stretch {
        std::size_t first = 0, last = 0;
        bool turned = false;
    };
    /// The stretch rule, one heading at a time: every heading within the tolerance of the stretch's mean,
    /// no gap longer than max_gap_s. Used by finish() and by streaming alike.
    class StretchTracker {
    public:
        /// The heading at compass index i: the stretch it ended (the one before it), if it ended one.
        std::optional<Stretch> add(const GnssLogOptions& o, std::size_t i, double t, double deg);
        std::size_t first() const noexcept { return first_; }
        bool started() const noexcept { return started_; }
        /// The samples before the open stretch were dropped: `by` indices fewer.
        void shift(std::size_t by) noexcept { first_ -= by; }

    private:
        void start(std::size_t i, double t, double deg);
        std::size_t first_ = 0;
        double ref_ = 0, su_ = 0, lo_ = 0, hi_ = 0, last_t_ = 0;
        bool started_ = false;
    };
    /// The legs of one stretch into `out` (its legs, spans, rejections and counts).
    void legs_of_stretch(const std::vector<Compass>& compass, const Stretch& st, const std::vector<Velocity>& gnss,
                         GnssLogLegs& out) const;
    /// Streaming: a compass heading of the compass kept.
    void stream_compass(const Compass& c);

    GnssLogOptions options_;
    GnssLogSummary summary_;
    std::vector<Compass> compass_;
    std::vector<Velocity> rmc_, vtg_;
    std::vector<Fix> fixes_;
    std::string rmc_label_, vtg_label_;
    double last_t_ = 0;
    bool have_t_ = false;
    // Streaming
    bool streaming_ = false;
    bool locked_ = false, locked_hdm_ = false;
    std::uint16_t locked_talker_ = 0;
    StretchTracker tracker_;
    GnssLogLegs streamed_;
};

/// Reads the log at `path` (plain or gzip, any time-stamp prefix `binnacle nmea` reads; "-" standard
/// input) and finds the legs. Throws InputError naming the path when it cannot be read, and as
/// GnssLegFinder::finish.
GnssLogLegs find_gnss_legs(const std::string& path, const GnssLogOptions& options = {});

}  // namespace binnacle
