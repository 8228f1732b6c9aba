// binnacle/sea/known_current.hpp -- a current known from elsewhere, to take the drift out of the course over
// ground on one course (docs/gnss-swing.md §12, "One course without a gyro"): the last velocity-circle fit
// of `binnacle swing gnss`, or a current the navigator gives (a tidal atlas, a current meter).
//
// Degrees true (the direction the current flows towards) and knots at this edge.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "binnacle/core/geo_position.hpp"

namespace binnacle {

struct KnownCurrent {
    double east_kn = 0, north_kn = 0;           ///< the current's velocity, knots
    double east_sd_kn = 0, north_sd_kn = 0;     ///< its standard errors, knots (≥ 0)
    std::optional<double> unix_time_s;          ///< when it was found (UTC, seconds since 1970)
    std::optional<GeoPosition> position;        ///< where it was found
    std::string source;                         ///< "the velocity circle of legs.csv", "--current"
};

/// "070,0.8" or "070,0.8,0.1": where the current sets (a course, degrees true: 070, ENE), its drift in
/// knots (≥ 0, at most 10) and, optionally, the drift's standard error in knots (default 0.2), taken in
/// every direction. Throws InputError naming the text and the part.
KnownCurrent parse_current(std::string_view text);

/// The current of `binnacle swing gnss --json`'s object: its `method` must be "gnss-velocity-circle",
/// `current` gives `east_kn`, `north_kn`, `east_sd_kn`, `north_sd_kn`; `time` (ISO 8601 UTC) and
/// `position` {`lat`, `lon`} when the swing gave them. Throws InputError naming `source`, the key and the
/// reason.
KnownCurrent read_current_fit_json(const std::string& text, const std::string& source);

/// How old and how far a fit may be for its current to be taken as the present one.
struct CurrentLimits {
    double max_age_h = 3.0;          ///< a tidal stream turns in 6 hours: 3 is already generous
    double max_distance_nm = 10.0;
};

/// Refuses (InputError naming the reason and what to do) a fit without a time, older (or later) than
/// max_age_h at `at_unix_s`, or further than max_distance_nm from `at` when both positions are known.
/// Returns the notes to show: how old and how far it is, or that the distance could not be checked.
std::string require_recent_current(const KnownCurrent& current, double at_unix_s,
                                   const std::optional<GeoPosition>& at, const CurrentLimits& limits);

}  // namespace binnacle
