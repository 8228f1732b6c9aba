// Fuzz target: the legs of a GNSS swing (binnacle/core/gnss_swing.hpp), what `binnacle swing gnss` and
// `plot gnss` read, and the swing fitted to them (docs/fuzzing.md, docs/gnss-swing.md).
//
// The input is a legs file. read_gnss_legs_csv returns legs or throws InputError; what it returns has
// courses in [0, 360), a SOG in (0, 60], n ≥ 1, standard deviations in their ranges, a finite variation
// within ±180°. The written form (write_gnss_legs_csv) reads back to as many legs, on the same compass
// courses, with the COG within 0.005° and the SOG within 0.0005 kn (what the writer rounds to). The swing
// fitted to them (gnss_swing) returns finite numbers or refuses with InputError: never a crash, a NaN or
// another exception, whatever the legs.
#include <cmath>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/gnss_swing.hpp"
#include "fuzz_target.hpp"

namespace binnacle::fuzz {

namespace gnss_legs_target {

std::vector<GnssLeg> read(const std::string& text) {
    std::istringstream in(text);
    return read_gnss_legs_csv(in, "legs.csv");
}

void check(const GnssLeg& l) {
    BINNACLE_FUZZ_REQUIRE(std::isfinite(l.compass_course_deg) && l.compass_course_deg >= 0 && l.compass_course_deg < 360);
    BINNACLE_FUZZ_REQUIRE(std::isfinite(l.cog_deg) && l.cog_deg >= 0 && l.cog_deg < 360);
    BINNACLE_FUZZ_REQUIRE(std::isfinite(l.sog_kn) && l.sog_kn > 0 && l.sog_kn <= 60);
    BINNACLE_FUZZ_REQUIRE(l.n >= 1);
    BINNACLE_FUZZ_REQUIRE(!l.cog_sd_deg || (*l.cog_sd_deg > 0 && *l.cog_sd_deg <= 90));
    BINNACLE_FUZZ_REQUIRE(!l.sog_sd_kn || (*l.sog_sd_kn > 0 && *l.sog_sd_kn <= 10));
    BINNACLE_FUZZ_REQUIRE(!l.variation_deg || (std::isfinite(*l.variation_deg) && std::fabs(*l.variation_deg) <= 180));
}

void check(const GnssSwing& s) {
    for (double v : as_array(s.swing.coefficients)) BINNACLE_FUZZ_REQUIRE(std::isfinite(v));
    if (s.swing.std_errors)
        for (double v : as_array(*s.swing.std_errors)) BINNACLE_FUZZ_REQUIRE(std::isfinite(v) && v >= 0);
    BINNACLE_FUZZ_REQUIRE(std::isfinite(s.current.east_kn) && std::isfinite(s.current.north_kn));
    BINNACLE_FUZZ_REQUIRE(s.current.set_deg >= 0 && s.current.set_deg < 360);
    BINNACLE_FUZZ_REQUIRE(std::isfinite(s.speed_kn) && s.speed_kn > 0);
    for (const GnssLegResult& l : s.legs)
        BINNACLE_FUZZ_REQUIRE(std::isfinite(l.deviation_deg) && std::fabs(l.deviation_deg) <= 180 &&
                              std::isfinite(l.residual_deg) && l.true_heading_deg >= 0 && l.true_heading_deg < 360);
}

}  // namespace gnss_legs_target

void fuzz_gnss_legs(std::string_view input) {
    using namespace gnss_legs_target;
    std::vector<GnssLeg> legs;
    if (!accepted([&] { legs = read(std::string(input)); })) return;
    BINNACLE_FUZZ_REQUIRE(!legs.empty() && legs.size() <= gnss_legs_csv_max_rows);
    for (const GnssLeg& l : legs) check(l);

    // What the writer writes, the reader reads back (to the writer's rounding), or the writer refuses it.
    std::ostringstream out;
    if (accepted([&] { write_gnss_legs_csv(out, legs); })) {
        std::vector<GnssLeg> again;
        BINNACLE_FUZZ_REQUIRE(accepted([&] { again = read(out.str()); }));
        BINNACLE_FUZZ_REQUIRE(again.size() == legs.size());
        for (std::size_t i = 0; i < legs.size(); ++i) {
            BINNACLE_FUZZ_REQUIRE(again[i].compass_course_deg == legs[i].compass_course_deg);
            BINNACLE_FUZZ_REQUIRE(std::fabs(wrap_180(again[i].cog_deg - legs[i].cog_deg)) <= 0.0051);
            BINNACLE_FUZZ_REQUIRE(std::fabs(again[i].sog_kn - legs[i].sog_kn) <= 0.00051);
            BINNACLE_FUZZ_REQUIRE(again[i].n == legs[i].n);
        }
    }

    // The swing: an answer with finite numbers, or a refusal. Only for a swing's size (the fit is O(legs)).
    if (legs.size() <= 64) {
        GnssSwing s;
        if (accepted([&] { s = gnss_swing(legs); })) check(s);
    }
}

}  // namespace binnacle::fuzz
