// binnacle/core/table.hpp -- the deviation table a navigator reads (docs/model.md §8).
#pragma once

#include <string>
#include <vector>

#include "binnacle/core/coefficients.hpp"

namespace binnacle {

/// One line of the table. Degrees; deviation easterly positive; magnetic = compass + deviation.
struct TableRow {
    double compass_course_deg = 0;
    double deviation_deg = 0;
    double magnetic_course_deg = 0;
};

/// Which course the table is entered with.
enum class TableEntry { compass, magnetic };

/// The exact residual deviation on every `step_deg` course from 000°: entered with the compass course
/// (δ from eq. (1) in closed form) or with the magnetic course (δ on that magnetic course, and the compass
/// course to steer = magnetic − δ). `step_deg` must be in [0.1, 180] and divide 360 into whole steps within
/// 1e-9 (10 and 15 are usual). Throws InputError for another step, DomainError for an unphysical ship.
std::vector<TableRow> deviation_table(const Coefficients& c, double step_deg, TableEntry entry = TableEntry::compass);

/// The largest |deviation| of the exact curve, found on a 0.1° grid of compass courses and refined by
/// golden-section search, and whether it is within `limit_deg`.
struct LargestDeviation {
    double deviation_deg = 0;       ///< signed
    double compass_course_deg = 0;  ///< where it occurs
    double limit_deg = 3;
    bool within_limit = true;
};
LargestDeviation largest_deviation(const Coefficients& c, double limit_deg = 3.0);

/// The table as the navigator's text: a header and one line per course, E/W notation.
std::string format_table_text(const std::vector<TableRow>& rows, TableEntry entry, int decimals = 1);
/// The table as CSV with a header (compass_course,deviation,magnetic_course), signed decimal degrees.
std::string format_table_csv(const std::vector<TableRow>& rows, int decimals = 2);

}  // namespace binnacle
