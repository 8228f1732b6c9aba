// Fuzz target: the swing CSV (binnacle/core/swing_csv.hpp), what `binnacle analyze` reads (docs/fuzzing.md).
//
// The input is a swing file. The reader returns observations or throws InputError; what it returns has a
// course in [0, 360), a finite deviation within ±180°, an H_k/H in (0, 10] and a standard error in (0, 30]
// when present, a line number within the file, at most swing_csv_max_rows observations. The written form
// (write_swing_csv) reads back to the same observations (to the last bit: exact_decimal, as the
// writer promises); appending an observation to the file
// (append_to_swing_csv) gives a file that reads with one more, or refuses with an InputError, the very
// text it would be refused with when it is not a swing file.
#include <algorithm>
#include <cstddef>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "binnacle/core/swing_csv.hpp"
#include "fuzz_target.hpp"

namespace binnacle::fuzz {

namespace swing_csv_target {

std::vector<Observation> read(const std::string& text) {
    std::istringstream in(text);
    return read_swing_csv(in, "fuzz.csv");
}

void check(const Observation& o, std::size_t lines) {
    BINNACLE_FUZZ_REQUIRE(std::isfinite(o.compass_course_deg) && o.compass_course_deg >= 0 &&
                          o.compass_course_deg < 360);
    BINNACLE_FUZZ_REQUIRE(std::isfinite(o.deviation_deg) && std::fabs(o.deviation_deg) <= 180);
    BINNACLE_FUZZ_REQUIRE(!o.has_hk_ratio ||
                          (std::isfinite(o.hk_ratio) && o.hk_ratio > 0 && o.hk_ratio <= 10));
    BINNACLE_FUZZ_REQUIRE(!o.has_m_deviation || (std::isfinite(o.m_deviation_deg) && o.m_deviation_deg > 0 &&
                                                 o.m_deviation_deg <= 30));
    BINNACLE_FUZZ_REQUIRE(o.line >= 2 && static_cast<std::size_t>(o.line) <= lines);
}

bool same(double a, double b) { return a == b; }  // the writer promises the last bit (exact_decimal)

bool same(const Observation& a, const Observation& b) {
    return same(a.compass_course_deg, b.compass_course_deg) && same(a.deviation_deg, b.deviation_deg) &&
           a.has_hk_ratio == b.has_hk_ratio && (!a.has_hk_ratio || same(a.hk_ratio, b.hk_ratio)) &&
           a.has_m_deviation == b.has_m_deviation &&
           (!a.has_m_deviation || same(a.m_deviation_deg, b.m_deviation_deg)) && a.source == b.source &&
           a.note == b.note;
}

}  // namespace swing_csv_target

void fuzz_swing_csv(std::string_view input) {
    using namespace swing_csv_target;
    const std::string text(input);
    std::vector<Observation> observations;
    if (!accepted([&] { observations = read(text); })) {
        // A file the reader refuses is never appended to.
        BINNACLE_FUZZ_REQUIRE(!accepted([&] {
            (void)append_to_swing_csv(text, Observation{}, "fuzz.csv");
        }) || text.find_first_not_of(" \t\r\n") == std::string::npos);
        return;
    }
    BINNACLE_FUZZ_REQUIRE(!observations.empty() && observations.size() <= swing_csv_max_rows);
    const std::size_t lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
    for (const Observation& o : observations) check(o, lines);

    // What the writer writes, the reader reads back to the same values.
    std::ostringstream out;
    try {
        write_swing_csv(out, observations);
    } catch (const InputError& e) {
        // Only a line too long to read back is refused (a note's quotes doubled), and nothing is written.
        BINNACLE_FUZZ_REQUIRE(std::string_view(e.what()).find("would be longer than") != std::string_view::npos);
        BINNACLE_FUZZ_REQUIRE(out.str().empty());
        return;
    }
    std::vector<Observation> again;
    BINNACLE_FUZZ_REQUIRE(accepted([&] { again = read(out.str()); }));
    BINNACLE_FUZZ_REQUIRE(again.size() == observations.size());
    for (std::size_t i = 0; i < again.size(); ++i) BINNACLE_FUZZ_REQUIRE(same(again[i], observations[i]));

    // One observation more: the file reads with it, or the observation's line would be too long.
    std::string appended;
    if (accepted([&] { appended = append_to_swing_csv(text, observations.back(), "fuzz.csv"); })) {
        std::vector<Observation> longer;
        BINNACLE_FUZZ_REQUIRE(accepted([&] { longer = read(appended); }));
        BINNACLE_FUZZ_REQUIRE(longer.size() == observations.size() + 1 ||
                              observations.size() == swing_csv_max_rows);
        if (longer.size() == observations.size() + 1)
            BINNACLE_FUZZ_REQUIRE(same(longer.back(), observations.back()));
    }
}

}  // namespace binnacle::fuzz
