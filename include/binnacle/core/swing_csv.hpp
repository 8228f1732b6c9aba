// binnacle/core/swing_csv.hpp -- the swing file: what `binnacle simulate` writes and `binnacle analyze` reads.
//
//   # comment lines and blank lines are skipped
//   compass_course,deviation,hk_ratio
//   000,1.5E,0.962
//   045,-0.75,0.985
//
// Columns by header name, in any order: compass_course and deviation are required, hk_ratio (H_k/H,
// dimensionless) and m_deviation (the standard error of δ, degrees, > 0; when every line has one the
// analysis weights by it) are optional and may be empty on some lines; source (how δ was found) and note
// (free text) are optional and kept with the observation.
// Fields may be quoted as in RFC 4180 ("a, b" holds a comma; "" is a quote). Courses accept 045, 45.5,
// 45°30', NE; deviations 3.5, -2, 3.5E, 2W, 3°30'E. A UTF-8 byte-order mark
// and CR LF line ends are accepted. Anything else is refused with an InputError naming the line and field:
// a missing or unknown column, a wrong number of fields, text where a number belongs, NaN or infinity,
// a line longer than 4096 bytes, more than 100 000 observations, an empty file.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "binnacle/core/observation.hpp"

namespace binnacle {

inline constexpr std::size_t swing_csv_max_line = 4096;
inline constexpr std::size_t swing_csv_max_rows = 100000;

/// Reads a swing; `source` names the input in messages ("swing.csv", "stdin").
std::vector<Observation> read_swing_csv(std::istream& in, const std::string& source);

/// Writes a swing in the same format, each value in the shortest text that reads back to the same double
/// (exact_decimal: so a simulated swing round-trips exactly), never in exponent notation. hk_ratio is written when any
/// observation has it, source and note when any observation has them (quoted where needed). Throws
/// InputError, writing nothing, when a line would be longer than swing_csv_max_line (the reader's limit):
/// a note the reader took can grow past it when its quotes are doubled.
void write_swing_csv(std::ostream& out, const std::vector<Observation>& observations);

/// The header and the data line write_swing_csv would write for this one observation (no newline).
std::string swing_csv_header(const Observation& observation);
std::string swing_csv_row(const Observation& observation);

/// The text of a swing file with `observation` appended. `existing` is the file's whole text (empty or
/// blank: a new file, header and line). The file is first read with read_swing_csv (an InputError naming
/// `source` if it is not a valid swing file, so nothing is changed); its lines, comments and line ends
/// are kept as they are; a column the observation needs and the file lacks (m_deviation, source, …) is
/// added to the header, with an empty field on every earlier line.
std::string append_to_swing_csv(const std::string& existing, const Observation& observation,
                                const std::string& source);

}  // namespace binnacle
