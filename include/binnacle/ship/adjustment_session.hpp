// binnacle/ship/adjustment_session.hpp -- the guided adjustment's session file (`binnacle adjust --session`,
// docs/adjustment.md §6): the settings it was started with, then every good reading, one a line, appended
// (system/atomic_file.hpp append_durably) and replayed to resume.
//
//   # binnacle adjust session 1
//   # One reading per line: HEADING READING [after READING] [check], or vfi RATIO (docs/adjustment.md).
//   # option plan N,E,S,W,NE,SE
//   # option lambda 0.9                      only when λ was given
//   # option sigma 0.3                       degrees
//   # option prior 0,0,0,0,0                 A,B,C,D,E, degrees
//   # option limit 3                         degrees
//   # option tolerance 1                     degrees
//   # option hemisphere north                or south
//   # option spheres athwartship             only when given: athwartship or fore-and-aft
//   N 356.5
//   E 3.5W
//
// Blank lines and other # lines are skipped, CR LF line ends accepted. A setting the header leaves out has
// its default (AdjustOptions{}); the plan left out is the default plan.
#pragma once

#include <string>
#include <vector>

#include "binnacle/ship/adjustment.hpp"

namespace binnacle {

/// The first line of every session file.
inline constexpr const char* adjust_session_magic = "# binnacle adjust session 1";

/// Parses a plan "E,N,W,S,NE,SE" (the headings as cardinal_point_from takes them). Throws InputError(REASON,
/// source, 0, "plan") naming the heading that is not one of the eight.
std::vector<CardinalPoint> parse_adjust_plan(const std::string& text, const std::string& source);
/// "N,E,S,W": the plan as the session file and the messages write it.
std::string adjust_plan_text(const std::vector<CardinalPoint>& plan);
/// "A,B,C,D,E" in degrees, the shortest text of each double, as the session file writes the prior.
std::string adjust_coefficients_text(const CoefficientsDeg& c);

/// The session file's header: the magic line, the comment, and an "# option NAME VALUE" line for each
/// setting (newline-terminated); no plan line for an empty plan (the default plan, as the reader takes a
/// file without one).
std::string adjust_session_header(const AdjustOptions& options, const std::vector<CardinalPoint>& plan);

/// What a session file holds.
struct AdjustSessionFile {
    AdjustOptions options;
    std::vector<CardinalPoint> plan;     ///< empty: the default plan
    std::vector<AdjustReading> readings; ///< in the order taken
};

/// Reads a session file's text; `source` names it in messages. Throws InputError: a first line that is not
/// the magic line ("not a binnacle adjust session …", line 1), an option value that is not a number (line,
/// key), an unknown option (line, "option"), a bad prior (source), a bad plan (named "--plan", the option the
/// plan is given with, as before), or a bad reading (parse_adjust_line's message, with its line).
AdjustSessionFile read_adjust_session(const std::string& text, const std::string& source);

}  // namespace binnacle
