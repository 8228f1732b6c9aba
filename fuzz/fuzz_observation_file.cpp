// Fuzz target: actualize's observation file (binnacle/single_course/observation_file.hpp), what
// `binnacle observe` prints and `binnacle actualize --observation` reads (docs/fuzzing.md).
//
// The input is read as the JSON form and as the swing-file form. Each reader returns the observation or
// throws InputError; an observation read has its course in [0, 360), |δ| ≤ 180°, m_δ in [0, 30], H_k/H in
// (0, 10], |lat| ≤ 90°, |lon| ≤ 180°, every number finite, and a date of at most 10 characters.
#include <string>
#include <string_view>

#include "binnacle/single_course/observation_file.hpp"
#include "fuzz_target.hpp"

namespace binnacle::fuzz {

namespace observation_file_target {

void check(const ObservationFile& o) {
    BINNACLE_FUZZ_REQUIRE(std::isfinite(o.compass_course_deg) && o.compass_course_deg >= 0 &&
                          o.compass_course_deg < 360);
    BINNACLE_FUZZ_REQUIRE(std::isfinite(o.deviation_deg) && std::fabs(o.deviation_deg) <= 180);
    BINNACLE_FUZZ_REQUIRE(!o.m_deviation_deg || (std::isfinite(*o.m_deviation_deg) &&
                                                 *o.m_deviation_deg >= 0 && *o.m_deviation_deg <= 30));
    BINNACLE_FUZZ_REQUIRE(!o.hk_ratio ||
                          (std::isfinite(*o.hk_ratio) && *o.hk_ratio > 0 && *o.hk_ratio <= 10));
    BINNACLE_FUZZ_REQUIRE(!o.lat_deg || (std::isfinite(*o.lat_deg) && std::fabs(*o.lat_deg) <= 90));
    BINNACLE_FUZZ_REQUIRE(!o.lon_deg || (std::isfinite(*o.lon_deg) && std::fabs(*o.lon_deg) <= 180));
    BINNACLE_FUZZ_REQUIRE(o.date.size() <= 10);
}

}  // namespace observation_file_target

void fuzz_observation_file(std::string_view input) {
    using namespace observation_file_target;
    const std::string text(input);
    ObservationFile o;
    if (accepted([&] { o = read_observation_json(text, "observation.json"); })) check(o);
    if (accepted([&] { o = read_observation_csv(text, "observation.csv"); })) check(o);
}

}  // namespace binnacle::fuzz
