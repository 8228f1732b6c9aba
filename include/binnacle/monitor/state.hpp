// binnacle/monitor/state.hpp -- the live monitor's state file (`binnacle nmea … --state FILE`,
// docs/monitor.md §As a service): what a restart needs to resume the estimate after a kill -9, a crash or
// a reboot, without losing the observations of the last hours.
//
// JSON Lines. The first line is the header: the format, and the identity the observations belong to —
// the vessel, the compass and the adjustment of the record (null for a plain table), the table's exact
// coefficients (radians) and λ, the gyro error and the variation setting the observations were made
// with. Then one steady observation (MonitorObservation) a line, in the order they closed:
//
//   {"format":"binnacle-monitor-state","format_version":1,"vessel":{"id":1,"name":"Example","imo":"9074729"},
//    "compass":{"id":1,"name":"standard"},"adjustment":{"uid":"5f…","date":"2026-05-30"},
//    "table":{"A":0.0052…,"B":…,"C":…,"D":…,"E":…,"lambda":0.92},"gyro_error":0.5,"variation":"model",
//    "fixed_variation":0,"created":"2026-06-01T04:00:00.000Z"}
//   {"time":1780286430.05,"duration":59.9,"samples":600,"compass_course":44.93…,…}
//
// Every number is written by exact_decimal (core/angle.hpp): it reads back to the same double, so a
// restored monitor is the monitor that was killed. Each observation is appended and forced to disk
// (system::append_durably) as it closes; a kill -9 can only tear the last line, which the reader drops and
// reports. On start (resume_monitor_state) the observations whose forgetting weight has become negligible
// (below monitor_state_min_weight against the newest) are dropped, the rest fed back through
// DeviationMonitor::restore(), and the file rewritten compacted (system::write_file_atomically).
//
// A state whose identity is not the monitor's (a new adjustment was recorded, another vessel, compass,
// table, gyro error or variation) is neither mixed in nor lost: it is renamed FILE.superseded-YYYYMMDDTHHMMSSZ
// beside the file, and the monitor starts fresh.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "binnacle/core/compass_table.hpp"
#include "binnacle/monitor/monitor.hpp"
#include "binnacle/record/record.hpp"

namespace binnacle {

/// The "format" of the header line.
inline constexpr const char* monitor_state_format = "binnacle-monitor-state";
inline constexpr int monitor_state_format_version = 1;
/// An observation whose forgetting weight against the newest observation of the file is below this (older
/// than about 20 half-lives) is dropped when the state is resumed: the estimate it left out moves by less
/// than this fraction of the difference it could make. With no forgetting (half_life_s ≤ 0) none is dropped.
inline constexpr double monitor_state_min_weight = 1e-6;

/// What the observations of a state belong to. Two identities are the same when every member is equal
/// (the coefficients and λ compared as doubles, exactly).
struct MonitorStateIdentity {
    /// From the compass record; all empty/zero for a plain table (--coefficients, an analysis file).
    std::optional<std::int64_t> vessel_id;
    std::string vessel_name, vessel_imo;
    std::optional<std::int64_t> compass_id;
    std::string compass_name;
    std::string adjustment_uid, adjustment_date;
    /// The table the estimate is made against: exact coefficients (radians) and λ.
    CompassTable table;
    /// What the observations' δ was made with.
    double gyro_error_deg = 0;
    VariationSource variation_source = VariationSource::model;
    double fixed_variation_deg = 0;  ///< VariationSource::fixed only (else 0)

    bool same_as(const MonitorStateIdentity& other) const noexcept;
    /// "vessel Example (IMO 9074729), compass standard, adjustment 5f… of 2026-05-30" or "the table
    /// A … E, λ 0.92" — for messages.
    std::string describe() const;
};

/// The identity of a monitor run on `table` with `options` (gyro error, variation); the record's members
/// are the caller's to fill.
MonitorStateIdentity monitor_state_identity(const CompassTable& table, const MonitorOptions& options);
/// The same for a table from the compass record: the vessel, the compass and the adjustment it came from.
MonitorStateIdentity monitor_state_identity(const CompassTable& table, const MonitorOptions& options, const Vessel& vessel,
                                            const Compass& compass, const Adjustment& adjustment);

/// The header line (no newline) and one observation line (no newline), every number exact.
std::string monitor_state_header(const MonitorStateIdentity& identity, double created_unix_s);
std::string monitor_state_line(const MonitorObservation& observation);

/// A state file read.
struct MonitorStateFile {
    MonitorStateIdentity identity;
    std::vector<MonitorObservation> observations;
    /// The last line, when it was torn (no newline at its end and not a complete observation: what a kill
    /// during a write leaves): its line number; it was dropped.
    std::optional<long> torn_line;
};

/// Reads a state file's text; `source` names it in messages. Strict: a header that is not a monitor state
/// (line 1), an unknown or missing key, a wrong type, a number that is not finite, an observation out of
/// its range (line, key): InputError naming source, line and field. Only a torn last line is forgiven.
MonitorStateFile read_monitor_state(const std::string& text, const std::string& source);

/// What resume_monitor_state() did, for the report.
struct MonitorStateResume {
    std::string path;
    bool existed = false;          ///< the file was there (and not empty)
    std::uint64_t resumed = 0;     ///< observations fed back into the monitor
    std::uint64_t faded = 0;       ///< dropped: weight below monitor_state_min_weight
    std::optional<double> first_time_s, last_time_s;  ///< of the resumed observations
    std::optional<long> torn_line; ///< a torn last line dropped
    /// A state of another identity renamed here (and why), or empty.
    std::string moved_aside, moved_aside_because;
};

/// Resumes `monitor` (fresh: nothing fed yet) from the state file at `path` and leaves the file holding
/// the header of `identity` and the resumed observations (written atomically), ready for
/// append_monitor_state(). No file, or an empty one: a new file with the header. A file of another
/// identity: renamed aside (MonitorStateResume::moved_aside), a new file begun. A file that cannot be
/// read as a state (read_monitor_state's InputError): thrown, the file left as it was.
/// `now_unix_s` dates the header and the name of a file moved aside.
MonitorStateResume resume_monitor_state(const std::string& path, const MonitorStateIdentity& identity,
                                        DeviationMonitor& monitor, double now_unix_s);

/// Appends one observation to the state file and forces it to disk before returning.
void append_monitor_state(const std::string& path, const MonitorObservation& observation);

/// Lines for standard error at start: what was resumed, a torn line dropped, a state moved aside (each
/// newline-terminated; empty when there is nothing to say beyond a fresh start).
std::string monitor_state_notice(const MonitorStateResume& resume);
/// One line for the text report ("state: 41 observations resumed from FILE, 2026-06-01T04:01:00Z to …").
std::string monitor_state_text(const MonitorStateResume& resume);
/// The report's "state" object as JSON text: file, resumed, faded, from, to (ISO 8601 UTC, null when
/// none), torn_line, moved_aside.
std::string monitor_state_json(const MonitorStateResume& resume);

}  // namespace binnacle
