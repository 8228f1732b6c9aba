#include "report.hpp"

#include <fmt/format.h>

#include "binnacle/core/angle.hpp"

namespace binnacle::cli {

nlohmann::ordered_json table_json(const std::vector<TableRow>& rows) {
    nlohmann::ordered_json a = nlohmann::ordered_json::array();
    for (const auto& r : rows)
        a.push_back({{"compass_course", r.compass_course_deg},
                     {"deviation", r.deviation_deg},
                     {"magnetic_course", r.magnetic_course_deg}});
    return a;
}

std::string deg(double rad, int decimals) { return format_number(rad_to_deg(rad), decimals, true) + "\u00b0"; }

std::string largest_text(const LargestDeviation& big) {
    return fmt::format("Largest deviation {} on compass course {}: {} the {:g}\u00b0 limit.",
                       format_correction(Correction::from_degrees(big.deviation_deg), 2),
                       format_course(Course::from_degrees(big.compass_course_deg)),
                       big.within_limit ? "within" : "BEYOND", big.limit_deg);
}

}  // namespace binnacle::cli
