// The Earth's field from the World Magnetic Model through GeographicLib (docs/observations.md).
#include "binnacle/sea/geomagnetism.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <vector>

#include <fmt/format.h>
#include <GeographicLib/MagneticModel.hpp>

#include "binnacle/core/calendar.hpp"
#include "binnacle/core/error.hpp"

namespace binnacle {

struct GeomagneticModel::Impl {
    std::unique_ptr<GeographicLib::MagneticModel> model;
    std::string name, description;
};

namespace {

std::string trim(std::string s) {
    const char* ws = " \t\r\n";
    const auto b = s.find_first_not_of(ws);
    if (b == std::string::npos) return {};
    const auto e = s.find_last_not_of(ws);
    return s.substr(b, e - b + 1);
}

/// A whole string as a finite double ("2027.5", "-18.25"); false when it is not one.
bool parse_plain(const std::string& s, double& out) {
    if (s.empty()) return false;
    const char* first = s.data();
    const char* last = s.data() + s.size();
    if (*first == '+') ++first;
    if (first == last) return false;
    const auto r = std::from_chars(first, last, out, std::chars_format::fixed);
    return r.ec == std::errc() && r.ptr == last && std::isfinite(out);
}

/// "54°30'N" and friends; see parse_latitude.
double parse_coordinate(const std::string& raw, bool latitude) {
    const char* what = latitude ? "latitude" : "longitude";
    const double limit = latitude ? 90.0 : 180.0;
    const std::string expect = latitude ? "expected e.g. 54.5, -33.9, 54°30'N, 33 52 S"
                                        : "expected e.g. 18.67, -70.5, 18°40'E, 70 30 W";
    auto bad = [&](const std::string& why) {
        return InputError(fmt::format("\"{}\" is not a {} ({}; {})", raw, what, why, expect));
    };
    std::string s = trim(raw);
    if (s.empty()) throw bad("empty");
    // The hemisphere letter, first or last.
    int hemisphere = 0;
    auto letter_sign = [&](char c) -> int {
        const char u = static_cast<char>(c >= 'a' && c <= 'z' ? c - 'a' + 'A' : c);
        if (latitude) return u == 'N' ? 1 : u == 'S' ? -1 : 0;
        return u == 'E' ? 1 : u == 'W' ? -1 : 0;
    };
    if (int h = letter_sign(s.back()); h != 0) {
        hemisphere = h;
        s = trim(s.substr(0, s.size() - 1));
    } else if (int h0 = letter_sign(s.front()); h0 != 0) {
        hemisphere = h0;
        s = trim(s.substr(1));
    }
    if (s.empty()) throw bad("no number");
    // Degree, minute, second marks become separators.
    std::string t;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        if (c == '\'' || c == '"' || c == ' ' || c == '\t') {
            t += ' ';
        } else if (c == 0xC2 && i + 1 < s.size() && static_cast<unsigned char>(s[i + 1]) == 0xB0) {  // °
            t += ' ';
            ++i;
        } else if (c == 0xE2 && i + 2 < s.size() && static_cast<unsigned char>(s[i + 1]) == 0x80 &&
                   (static_cast<unsigned char>(s[i + 2]) == 0xB2 || static_cast<unsigned char>(s[i + 2]) == 0xB3)) {
            t += ' ';  // ′ ″
            i += 2;
        } else {
            t += static_cast<char>(c);
        }
    }
    std::vector<std::string> parts;
    for (std::size_t i = 0; i < t.size();) {
        while (i < t.size() && t[i] == ' ') ++i;
        std::size_t j = i;
        while (j < t.size() && t[j] != ' ') ++j;
        if (j > i) parts.push_back(t.substr(i, j - i));
        i = j;
    }
    if (parts.empty() || parts.size() > 3) throw bad("not degrees, minutes, seconds");
    const bool negative = !parts[0].empty() && parts[0][0] == '-';
    if (hemisphere != 0 && (negative || parts[0][0] == '+'))
        throw bad(fmt::format("a sign together with {} is ambiguous", latitude ? "N/S" : "E/W"));
    if (negative) parts[0].erase(0, 1);
    double value[3] = {0, 0, 0};
    for (std::size_t k = 0; k < parts.size(); ++k) {
        if (!parse_plain(parts[k], value[k]) || value[k] < 0 || (k > 0 && parts[k][0] == '+'))
            throw bad(fmt::format("\"{}\" is not a number", parts[k]));
        if (k > 0 && !(value[k] < 60)) throw bad("minutes and seconds must be below 60");
        if (k + 1 < parts.size() && value[k] != std::floor(value[k]))
            throw bad("only the last part may have decimals");
    }
    double deg = value[0] + value[1] / 60.0 + value[2] / 3600.0;
    if (negative) deg = -std::abs(deg);
    if (hemisphere < 0) deg = -deg;
    // A plain east longitude may also be given in 0…360 (as in NOAA's tables: 240 = 120°W).
    const bool east_360 = !latitude && hemisphere == 0 && deg >= 0 && deg <= 360;
    if (!(std::abs(deg) <= limit) && !east_360)
        throw bad(fmt::format("beyond {}°", latitude || hemisphere ? limit : 360.0));
    return deg;
}

}  // namespace

GeomagneticModel::GeomagneticModel(const std::string& name, const std::string& directory) {
    namespace fs = std::filesystem;
    const fs::path meta = fs::path(directory) / (name + ".wmm");
    std::error_code ec;
    if (!fs::is_regular_file(meta, ec))
        throw InputError(fmt::format("the magnetic model file is missing (set BINNACLE_DATA or --data-dir to "
                                     "the directory holding {}.wmm and {}.wmm.cof)",
                                     name, name),
                         meta.string());
    auto impl = std::make_shared<Impl>();
    try {
        impl->model = std::make_unique<GeographicLib::MagneticModel>(name, directory);
    } catch (const std::exception& e) {
        throw InputError(fmt::format("cannot read the magnetic model: {}", e.what()), meta.string());
    }
    impl->name = impl->model->MagneticModelName();
    impl->description = impl->model->Description();
    impl_ = std::move(impl);
}

GeomagneticModel::~GeomagneticModel() = default;
GeomagneticModel::GeomagneticModel(const GeomagneticModel&) = default;
GeomagneticModel& GeomagneticModel::operator=(const GeomagneticModel&) = default;
GeomagneticModel::GeomagneticModel(GeomagneticModel&&) noexcept = default;
GeomagneticModel& GeomagneticModel::operator=(GeomagneticModel&&) noexcept = default;

GeomagneticModel GeomagneticModel::wmm2025() { return GeomagneticModel("wmm2025", default_data_dir()); }

std::string GeomagneticModel::default_data_dir() {
    if (const char* p = std::getenv("BINNACLE_DATA"); p && *p) return p;
    namespace fs = std::filesystem;
    std::error_code ec;
    // An installed tree, wherever it was put (/usr, /opt/binnacle, a package unpacked into a directory):
    // the data beside the program, <prefix>/share/binnacle/wmm, found from <prefix>/bin/binnacle or from
    // <prefix>/libexec/binnacle/binnacle-full.
    if (const fs::path self = fs::read_symlink("/proc/self/exe", ec); !ec && !self.empty()) {
        for (const fs::path& up : {self.parent_path().parent_path(), self.parent_path().parent_path().parent_path()}) {
            const fs::path beside = up / "share" / "binnacle" / "wmm";
            if (fs::is_regular_file(beside / "wmm2025.wmm", ec)) return beside.string();
        }
    }
    const fs::path source = fs::path(BINNACLE_SOURCE_DATA_DIR) / "wmm";  // a build tree
    if (fs::is_directory(source, ec)) return source.string();
    return installed_data_dir();
}

std::string GeomagneticModel::installed_data_dir() {
    return (std::filesystem::path(BINNACLE_INSTALL_DATA_DIR) / "wmm").string();
}

const std::string& GeomagneticModel::name() const { return impl_->name; }
const std::string& GeomagneticModel::description() const { return impl_->description; }
double GeomagneticModel::min_time() const { return impl_->model->MinTime(); }
double GeomagneticModel::max_time() const { return impl_->model->MaxTime(); }
double GeomagneticModel::min_height() const { return impl_->model->MinHeight(); }
double GeomagneticModel::max_height() const { return impl_->model->MaxHeight(); }

bool GeomagneticModel::valid_at(double t) const { return t >= min_time() && t <= max_time(); }

FieldElements GeomagneticModel::field(double lat, double lon, double height_m, double t, bool allow_outside) const {
    if (!std::isfinite(lat) || !(std::abs(lat) <= 90.0))
        throw InputError(fmt::format("latitude {} is not in −90…90°", lat), "", 0, "latitude");
    if (!std::isfinite(lon)) throw InputError("longitude is not a finite number", "", 0, "longitude");
    if (!std::isfinite(height_m) || height_m < min_height() || height_m > max_height())
        throw InputError(fmt::format("height {} m is outside the model's range {} m … {} km", height_m, min_height(),
                                     max_height() / 1000.0),
                         "", 0, "height");
    if (!std::isfinite(t)) throw InputError("the date is not a finite decimal year", "", 0, "date");
    if (!allow_outside && !valid_at(t))
        throw InputError(fmt::format("date {:.4f} is outside {}'s validity {:.1f}–{:.1f}", t, impl_->name, min_time(),
                                     max_time()),
                         "", 0, "date");
    double bx, by, bz, bxt, byt, bzt;  // east, north, up, and their rates
    (*impl_->model)(t, lat, lon, height_m, bx, by, bz, bxt, byt, bzt);
    double H, F, D, I, Ht, Ft, Dt, It;
    GeographicLib::MagneticModel::FieldComponents(bx, by, bz, bxt, byt, bzt, H, F, D, I, Ht, Ft, Dt, It);
    FieldElements e;
    e.X = by;
    e.Y = bx;
    e.Z = -bz;
    e.H = H;
    e.F = F;
    e.declination = D;
    e.inclination = I;
    e.X_per_year = byt;
    e.Y_per_year = bxt;
    e.Z_per_year = -bzt;
    e.H_per_year = Ht;
    e.F_per_year = Ft;
    e.declination_per_year = Dt;
    e.inclination_per_year = It;
    return e;
}

double decimal_year_from_date(const std::string& text) {
    auto bad = [&](const char* why) {
        return InputError(fmt::format("\"{}\" is not a date ({}; expected YYYY-MM-DD, e.g. 2026-03-15)", text, why));
    };
    const std::optional<calendar::CivilDate> date = calendar::parse_iso_date(trim(text));
    if (!date) throw bad("not YYYY-MM-DD");
    switch (calendar::date_problem(date->year, date->month, date->day)) {
        case calendar::DateProblem::month: throw bad("no such month");
        case calendar::DateProblem::day: throw bad("no such day");
        case calendar::DateProblem::none: break;
    }
    return calendar::decimal_year(*date);
}

double parse_decimal_year(const std::string& text) {
    const std::string s = trim(text);
    if (s.size() == 10 && s[4] == '-') return decimal_year_from_date(s);
    double v = 0;
    if (parse_plain(s, v) && v >= 1000 && v < 10000) return v;
    throw InputError(fmt::format("\"{}\" is not a date (expected YYYY-MM-DD, e.g. 2026-03-15, or a decimal year, "
                                 "e.g. 2027.5)",
                                 text));
}

double parse_latitude(const std::string& text) { return parse_coordinate(text, true); }
double parse_longitude(const std::string& text) { return parse_coordinate(text, false); }

}  // namespace binnacle
