// The GNSS swing on the command line: `binnacle swing gnss` and `binnacle swing record --gnss` share its
// options and its one use case (the legs file read, the variation resolved, gnss_swing called).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "binnacle/core/geo_position.hpp"
#include "binnacle/core/gnss_swing.hpp"
#include "binnacle/monitor/gnss_log.hpp"
#include "binnacle/sea/observation.hpp"
#include "cli_common.hpp"

namespace binnacle::cli {

/// The options of a GNSS swing, as given.
struct GnssSwingInputs {
    std::string variation, reference, data_dir;
    /// An NMEA log to find the legs in (monitor/gnss_log.hpp) instead of a legs file, and how.
    std::string log;
    GnssLogOptions log_options;
    double m_variation = -1;  // < 0: not given
    GnssSwingOptions fit;     // cog_sd_deg, sog_sd_kn, speed_sd_kn, compass_sd_deg as the options set them
};

/// Adds --variation, --data-dir, --reference, --cog-sd, --sog-sd, --speed-sd, --compass-sd to
/// `cmd`. `variation_required`: --variation is required (swing gnss); else the command checks (swing record).
/// Returns the --variation option.
CLI::Option* add_gnss_swing_options(CLI::App* cmd, GnssSwingInputs& in, bool variation_required);
/// --m-variation (swing gnss: the variation's standard error, reported in the JSON).
void add_m_variation_option(CLI::App* cmd, GnssSwingInputs& in);

/// What one GNSS swing gives the commands.
struct GnssSwingRun {
    std::string input;                 ///< display name of the legs file
    std::vector<GnssLeg> legs;         ///< as read
    ObservationVariation variation;    ///< resolved
    GnssSwingOptions options;          ///< as fitted
    GnssSwing swing;
    std::optional<GnssLogLegs> log;    ///< with --log: the legs' spans and what the finder saw
    /// When and where the swing was (for the fit's age and distance, sea/known_current.hpp): --time, else the
    /// log's last leg; --lat/--lon, else the log legs' mean position.
    std::optional<double> unix_time_s;
    std::optional<GeoPosition> position;
};

/// Reads the legs file `input` ("-" for stdin), or finds the legs in the log `in.log`, resolves the variation
/// (WMM at `where` and `decimal_year`; with a log and no `where`, at the log's position and time), fits the
/// swing. `time_text` (ISO 8601 UTC) is when the swing was, or empty. Errors name the file, its line and
/// column, or the option.
GnssSwingRun run_gnss_swing(const std::string& input, const GnssSwingInputs& in,
                            const std::optional<GeoPosition>& where, std::optional<double> decimal_year,
                            const std::string& time_text = {});

/// The swing's legs as the record's observations (δ of each leg, the source "GNSS velocity circle", the
/// leg's COG, SOG and m in the note) and the adjustment's note on the current and the speed.
std::vector<Observation> gnss_swing_observations(const GnssSwingRun& run);
std::string gnss_swing_note(const GnssSwingRun& run);

/// `binnacle swing gnss`, a subcommand of `swing`.
Runner add_swing_gnss(CLI::App* swing);

}  // namespace binnacle::cli
