#include "variation_input.hpp"

#include "binnacle/core/angle.hpp"
#include "binnacle/core/calendar.hpp"
#include "binnacle/sea/bearing.hpp"
#include "binnacle/sea/geomagnetism.hpp"
#include "cli_common.hpp"

namespace binnacle::cli {

ObservationVariation resolve_variation(const std::string& text, std::optional<double> m_deg,
                                       const std::optional<GeoPosition>& where, double decimal_year,
                                       const std::string& data_dir, const std::string& position_options) {
    if (names_wmm(text)) {
        if (!where)
            throw InputError("--variation WMM needs the position of the observation (" + position_options + ")",
                             "--variation");
        const std::string dir = data_dir.empty() ? GeomagneticModel::default_data_dir() : data_dir;
        const GeomagneticModel model("wmm2025", dir);
        return with_option("--variation", [&] { return model_variation(model, *where, decimal_year, m_deg); });
    }
    const double deg = with_option("--variation", [&] { return Correction::parse(text).degrees(); });
    return with_option("--variation", [&] { return given_variation(deg, m_deg); });
}

std::optional<GeoPosition> optional_position(const std::string& lat, const std::string& lon) {
    if (lat.empty() != lon.empty())
        throw InputError("give both --lat and --lon, or neither", lat.empty() ? "--lon" : "--lat");
    if (lat.empty()) return std::nullopt;
    GeoPosition p{with_option("--lat", [&] { return parse_latitude(lat); }), 0};
    p.lon_deg = wrap_180(with_option("--lon", [&] { return parse_longitude(lon); }));
    return p;
}

double decimal_year_option(const std::string& date) {
    return date.empty() ? today_decimal_year() : with_option("--date", [&] { return parse_decimal_year(date); });
}

}  // namespace binnacle::cli
