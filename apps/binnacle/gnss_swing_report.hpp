// The report of `binnacle swing gnss`: the velocity-circle swing (binnacle/core/gnss_swing.hpp) as text and
// as the JSON of the command-line contract (README, docs/gnss-swing.md), built from the pieces analyze's
// report uses (to_json of the coefficients, table_json, format_table_text).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>
#include <string>

#include <nlohmann/json.hpp>

#include "binnacle/core/geo_position.hpp"
#include "binnacle/core/gnss_swing.hpp"
#include "binnacle/monitor/gnss_log.hpp"
#include "binnacle/sea/observation.hpp"

namespace binnacle::cli {

/// What the report shows besides the swing itself.
struct GnssSwingReport {
    std::string input;                     ///< the legs file's name as the messages give it ("stdin" for -)
    ObservationVariation variation;        ///< the swing's variation (for the legs without their own)
    std::vector<GnssLeg> legs;             ///< the legs as read, in the order of GnssSwing::legs
    GnssSwingOptions options;              ///< what the swing was fitted with
    std::optional<GnssSwingMonteCarlo> monte_carlo;
    std::uint64_t monte_carlo_seed = 1;
    std::optional<double> unix_time_s;     ///< when the swing was (JSON "time")
    std::optional<GeoPosition> position;   ///< where (JSON "position")
    const GnssLogLegs* log = nullptr;      ///< with --log: what the finder found (JSON "log", text)
    int decimals = 2;                      ///< of the text's numbers
    double step_deg = 15;                  ///< of the deviation table
};

/// One JSON object: coefficients, std_errors, exact_coefficients, current, speed_through_water_kn, …,
/// legs, reference, monte_carlo, table, warnings, software, input, method ("gnss-velocity-circle").
nlohmann::ordered_json gnss_swing_json(const GnssSwing& g, const GnssSwingReport& r);

/// The text report: the current, the speed through the water, the coefficients, the legs, the reference
/// check, the Monte Carlo, the deviation table and the warnings.
std::string gnss_swing_text(const GnssSwing& g, const GnssSwingReport& r);

}  // namespace binnacle::cli
