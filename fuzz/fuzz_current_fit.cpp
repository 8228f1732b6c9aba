// Fuzz target: a current known from elsewhere (binnacle/sea/known_current.hpp): the velocity-circle fit
// `observe cog --current-from` reads (swing gnss --json), and the texts --current and --reference take
// (docs/fuzzing.md, docs/gnss-swing.md §12).
//
// The input is a fit's JSON. read_current_fit_json returns a current or throws InputError; what it returns
// is finite, its components within ±10 kn, its standard errors ≥ 0, its position on the Earth. The same
// input's first line as --current (parse_current) and as --reference (parse_gnss_reference) gives a current
// within 10 kn with a positive standard error, or a reference on a course in [0, 360) with a deviation
// within ±90° and a standard error in (0, 10], or an InputError.
#include <cmath>
#include <string>
#include <string_view>

#include "binnacle/core/gnss_swing.hpp"
#include "binnacle/sea/known_current.hpp"
#include "fuzz_target.hpp"

namespace binnacle::fuzz {

void fuzz_current_fit(std::string_view input) {
    KnownCurrent c;
    if (accepted([&] { c = read_current_fit_json(std::string(input), "circle.json"); })) {
        BINNACLE_FUZZ_REQUIRE(std::isfinite(c.east_kn) && std::fabs(c.east_kn) <= 10);
        BINNACLE_FUZZ_REQUIRE(std::isfinite(c.north_kn) && std::fabs(c.north_kn) <= 10);
        BINNACLE_FUZZ_REQUIRE(std::isfinite(c.east_sd_kn) && c.east_sd_kn >= 0);
        BINNACLE_FUZZ_REQUIRE(std::isfinite(c.north_sd_kn) && c.north_sd_kn >= 0);
        BINNACLE_FUZZ_REQUIRE(!c.unix_time_s || std::isfinite(*c.unix_time_s));
        BINNACLE_FUZZ_REQUIRE(!c.position || (std::fabs(c.position->lat_deg) <= 90 && std::fabs(c.position->lon_deg) <= 180));
    }
    const std::string_view line = input.substr(0, input.find('\n'));
    KnownCurrent given;
    if (accepted([&] { given = parse_current(line); })) {
        BINNACLE_FUZZ_REQUIRE(std::isfinite(given.east_kn) && std::isfinite(given.north_kn));
        BINNACLE_FUZZ_REQUIRE(std::hypot(given.east_kn, given.north_kn) <= 10 + 1e-9);
        BINNACLE_FUZZ_REQUIRE(given.east_sd_kn > 0 && given.east_sd_kn <= 10);
    }
    GnssReference r;
    if (accepted([&] { r = parse_gnss_reference(std::string(line), "--reference"); })) {
        BINNACLE_FUZZ_REQUIRE(r.compass_course_deg >= 0 && r.compass_course_deg < 360);
        BINNACLE_FUZZ_REQUIRE(std::isfinite(r.deviation_deg) && std::fabs(r.deviation_deg) <= 90);
        BINNACLE_FUZZ_REQUIRE(r.sd_deg > 0 && r.sd_deg <= 10);
    }
}

}  // namespace binnacle::fuzz
