// The --variation option of the commands that reduce a true direction to a magnetic one: the navigator's
// notation (3W, 2.5E, -1.2) or WMM (WMM2025 at a position and date), resolved by binnacle/sea/observation.hpp.
#pragma once

#include <optional>
#include <string>

#include "binnacle/core/geo_position.hpp"
#include "binnacle/sea/observation.hpp"

namespace binnacle::cli {

/// The variation of `text` (the --variation option): given, with its standard error `m_deg` (default 0), or
/// from WMM2025 (the files in `data_dir`, default GeomagneticModel::default_data_dir()) at `where` and
/// `decimal_year`, with NOAA's declination uncertainty unless `m_deg`. Throws InputError naming --variation
/// (WMM without a position: "--variation WMM needs the position …", naming `position_options`).
ObservationVariation resolve_variation(const std::string& text, std::optional<double> m_deg,
                                       const std::optional<GeoPosition>& where, double decimal_year,
                                       const std::string& data_dir,
                                       const std::string& position_options = "--lat/--lon");

/// A position from --lat and --lon given as text (both or neither): nullopt when neither. Throws
/// InputError naming the option.
std::optional<GeoPosition> optional_position(const std::string& lat, const std::string& lon);

/// The decimal year of a --date text (YYYY-MM-DD or a decimal year); empty: today.
double decimal_year_option(const std::string& date);

}  // namespace binnacle::cli
