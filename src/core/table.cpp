// The deviation table: docs/model.md §8.
#include "binnacle/core/table.hpp"

#include <cmath>

#include <fmt/format.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/core/model.hpp"
#include "binnacle/core/curve_maximum.hpp"

namespace binnacle {

std::vector<TableRow> deviation_table(const Coefficients& c, double step_deg, TableEntry entry) {
    if (!std::isfinite(step_deg) || step_deg < 0.1 || step_deg > 180.0)
        throw InputError(fmt::format("the table step must be at least 0.1° and at most 180° (got {:g})", step_deg),
                         {}, 0, "step");
    const double count = 360.0 / step_deg;
    if (std::fabs(count - std::round(count)) > 1e-9 * count)
        throw InputError(fmt::format("the table step {:g}° does not divide 360° into whole steps (try 5, 10 or 15)",
                                     step_deg),
                         {}, 0, "step");
    const int n = static_cast<int>(std::round(count));
    std::vector<TableRow> rows;
    rows.reserve(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        const double course = i * (360.0 / n);
        TableRow r;
        if (entry == TableEntry::compass) {
            r.compass_course_deg = course;
            r.deviation_deg = rad_to_deg(deviation_on_compass_course(c, deg_to_rad(course)));
            r.magnetic_course_deg = wrap_360(course + r.deviation_deg);
        } else {
            r.magnetic_course_deg = course;
            r.deviation_deg = rad_to_deg(deviation_on_magnetic_course(c, deg_to_rad(course)));
            r.compass_course_deg = wrap_360(course - r.deviation_deg);
        }
        rows.push_back(r);
    }
    return rows;
}

LargestDeviation largest_deviation(const Coefficients& c, double limit_deg) {
    const double kk = wrap_360(
        detail::course_of_largest([&](double kk_deg) { return deviation_on_compass_course(c, deg_to_rad(kk_deg)); }));
    LargestDeviation out;
    out.compass_course_deg = kk;
    out.deviation_deg = rad_to_deg(deviation_on_compass_course(c, deg_to_rad(kk)));
    out.limit_deg = limit_deg;
    out.within_limit = std::fabs(out.deviation_deg) <= limit_deg;
    return out;
}

std::string format_table_text(const std::vector<TableRow>& rows, TableEntry entry, int decimals) {
    std::string out;
    if (entry == TableEntry::compass)
        out += fmt::format("{:>14}  {:>10}  {:>14}\n", "compass course", "deviation", "magnetic course");
    else
        out += fmt::format("{:>15}  {:>10}  {:>17}\n", "magnetic course", "deviation", "compass to steer");
    for (const auto& r : rows) {
        const std::string kk = format_course(Course::from_degrees(r.compass_course_deg), decimals);
        const std::string mk = format_course(Course::from_degrees(r.magnetic_course_deg), decimals);
        const std::string dv = format_correction(Correction::from_degrees(r.deviation_deg), decimals);
        // The degree sign is two bytes in UTF-8 but one column: pad by display width.
        auto pad = [](const std::string& s, std::size_t width) {
            std::size_t cols = 0;
            for (unsigned char ch : s) cols += (ch & 0xC0) != 0x80;
            return std::string(width > cols ? width - cols : 0, ' ') + s;
        };
        if (entry == TableEntry::compass) out += pad(kk, 14) + "  " + pad(dv, 10) + "  " + pad(mk, 15) + "\n";
        else out += pad(mk, 15) + "  " + pad(dv, 10) + "  " + pad(kk, 17) + "\n";
    }
    return out;
}

std::string format_table_csv(const std::vector<TableRow>& rows, int decimals) {
    std::string out = "compass_course,deviation,magnetic_course\n";
    for (const auto& r : rows)
        out += fmt::format("{},{},{}\n", format_number(r.compass_course_deg, decimals),
                           format_number(r.deviation_deg, decimals), format_number(r.magnetic_course_deg, decimals));
    return out;
}

}  // namespace binnacle
