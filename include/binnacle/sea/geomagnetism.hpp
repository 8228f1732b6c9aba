// binnacle/sea/geomagnetism.hpp -- the Earth's field from the World Magnetic Model (WMM2025) through
// GeographicLib's MagneticModel (docs/observations.md). The declination is the navigator's variation.
//
// The model files (data/wmm/wmm2025.wmm and .wmm.cof, converted once from NOAA's public-domain
// coefficients) are read from an explicit directory: nothing is downloaded. Times outside the model's
// validity (2025.0 to 2030.0 for WMM2025) are refused unless the caller asks to extrapolate.
#pragma once

#include <memory>
#include <string>

namespace binnacle {

/// The geomagnetic elements at a place and time. Angles in degrees (declination east positive,
/// inclination down positive), intensities in nT (Z down positive); the *_per_year members are the
/// secular variation per year in the same units.
struct FieldElements {
    double declination = 0, inclination = 0;
    double H = 0, X = 0, Y = 0, Z = 0, F = 0;
    double declination_per_year = 0, inclination_per_year = 0;
    double H_per_year = 0, X_per_year = 0, Y_per_year = 0, Z_per_year = 0, F_per_year = 0;
};

/// A geomagnetic model (WMM format) read from `directory`/`name`.wmm and .wmm.cof. Immutable; cheap to
/// move; copies share the loaded coefficients.
class GeomagneticModel {
public:
    /// Reads the model. Throws InputError naming the file when it is missing or malformed.
    GeomagneticModel(const std::string& name, const std::string& directory);
    ~GeomagneticModel();
    GeomagneticModel(const GeomagneticModel&);
    GeomagneticModel& operator=(const GeomagneticModel&);
    GeomagneticModel(GeomagneticModel&&) noexcept;
    GeomagneticModel& operator=(GeomagneticModel&&) noexcept;

    /// WMM2025 from default_data_dir().
    static GeomagneticModel wmm2025();
    /// $BINNACLE_DATA if set (the directory holding the .wmm files); else share/binnacle/wmm of the
    /// installed tree the running program belongs to (<prefix>/bin/… or <prefix>/libexec/binnacle/…, so an
    /// install moved as a whole or unpacked into another root still finds its data); else
    /// <source>/data/wmm when it exists (a build tree); else <configured prefix>/share/binnacle/wmm.
    static std::string default_data_dir();
    /// <prefix>/share/binnacle/wmm: where an installed program finds the WMM files (the man pages name it).
    static std::string installed_data_dir();

    /// The elements at geodetic latitude/longitude (degrees, WGS84), height above the ellipsoid (m) and a
    /// decimal year. Throws InputError for |lat| > 90, non-finite input, a height outside the model's
    /// range (−1 km … 850 km for WMM) or, unless `allow_outside`, a time outside [min_time, max_time].
    FieldElements field(double lat_deg, double lon_deg, double height_m, double decimal_year,
                        bool allow_outside = false) const;

    /// True when the time lies in the model's validity interval.
    bool valid_at(double decimal_year) const;

    const std::string& name() const;         ///< e.g. "wmm2025"
    const std::string& description() const; ///< e.g. "World Magnetic Model 2025"
    double min_time() const;
    double max_time() const;
    double min_height() const;
    double max_height() const;

private:
    struct Impl;
    std::shared_ptr<const Impl> impl_;
};

/// The decimal year of a calendar date "YYYY-MM-DD" (Gregorian, 00:00 UTC), NOAA's convention:
/// year + (day of year − 1) / days in year, so 2025-01-01 is 2025.0 and 2024-07-02 is 2024.5.
/// Throws InputError naming the text for a malformed or impossible date.
double decimal_year_from_date(const std::string& yyyy_mm_dd);

/// A date "YYYY-MM-DD" or a plain decimal year ("2027.5") as a decimal year. Throws InputError.
double parse_decimal_year(const std::string& text);

/// Parses a latitude or longitude: a signed decimal ("54.5", "-18.25") or the navigator's notation
/// with a hemisphere letter and optional minutes and seconds: "54°30'N", "54 30 N", "54°30.5'S", "N54 30",
/// "18°40'E", "5W". Latitudes take N/S (limit 90°), longitudes E/W (limit 180°; a plain number may
/// also be an east longitude in 0…360, as NOAA's tables give it). Throws InputError naming the text.
double parse_latitude(const std::string& text);
double parse_longitude(const std::string& text);

}  // namespace binnacle
