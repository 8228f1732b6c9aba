// Report pieces shared by the subcommands that print a table.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "binnacle/core/table.hpp"

namespace binnacle::cli {

/// [{compass_course, deviation, magnetic_course}, ...] in degrees: the `binnacle table --json` contract.
nlohmann::ordered_json table_json(const std::vector<TableRow>& rows);

/// An angle given in radians as signed degrees with the degree sign, e.g. -0.0567 rad → "-3.25°" (the
/// reports of correct and latitude).
std::string deg(double rad, int decimals = 2);

/// "Largest deviation 4.2°W on compass course 262.0°: within the 3° limit."
std::string largest_text(const LargestDeviation& big);

}  // namespace binnacle::cli
