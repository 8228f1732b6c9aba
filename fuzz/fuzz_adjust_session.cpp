// Fuzz target: the guided adjustment's session file (binnacle/ship/adjustment_session.hpp), what
// `binnacle adjust --session` appends to and replays (docs/fuzzing.md).
//
// The input is a session file. read_adjust_session returns the settings, the plan and the readings or
// throws InputError. What it returns is finite (σ, λ, the limit, the tolerance, the prior and its spread,
// every reading; their ranges are AirySession's to check), and the file the
// command would write for it (adjust_session_header, then each reading's text a line) reads back to the
// same settings, plan and readings.
#include <string>
#include <string_view>

#include "binnacle/ship/adjustment_session.hpp"
#include "fuzz_target.hpp"

namespace binnacle::fuzz {

namespace adjust_session_target {

void check_finite(const CoefficientsDeg& c) {
    for (double v : {c.A, c.B, c.C, c.D, c.E}) BINNACLE_FUZZ_REQUIRE(std::isfinite(v));
}

bool same(const AdjustReading& a, const AdjustReading& b) {
    return a.kind == b.kind && a.point == b.point && a.deviation_deg == b.deviation_deg &&
           a.after_deviation_deg == b.after_deviation_deg && a.check_only == b.check_only &&
           a.vfi_ratio == b.vfi_ratio && a.text == b.text;
}

bool same(const AdjustOptions& a, const AdjustOptions& b) {
    return a.sigma_deg == b.sigma_deg && a.lambda == b.lambda && a.prior == b.prior &&
           a.prior_sd == b.prior_sd && a.limit_deg == b.limit_deg && a.tolerance_deg == b.tolerance_deg &&
           a.z_sign == b.z_sign && a.spheres == b.spheres;
}

}  // namespace adjust_session_target

void fuzz_adjust_session(std::string_view input) {
    using namespace adjust_session_target;
    AdjustSessionFile s;
    if (!accepted([&] { s = read_adjust_session(std::string(input), "session.txt"); })) return;
    const AdjustOptions& o = s.options;
    // Their ranges are the session's to check (AirySession refuses σ ≤ 0 …); the file gives numbers.
    BINNACLE_FUZZ_REQUIRE(std::isfinite(o.sigma_deg) && std::isfinite(o.limit_deg) && std::isfinite(o.tolerance_deg));
    BINNACLE_FUZZ_REQUIRE(!o.lambda || std::isfinite(*o.lambda));
    BINNACLE_FUZZ_REQUIRE(o.z_sign == 1 || o.z_sign == -1);
    check_finite(o.prior);
    check_finite(o.prior_sd);
    for (const AdjustReading& r : s.readings) {
        BINNACLE_FUZZ_REQUIRE(std::isfinite(r.deviation_deg) && std::isfinite(r.vfi_ratio));
        BINNACLE_FUZZ_REQUIRE(!r.after_deviation_deg || std::isfinite(*r.after_deviation_deg));
        BINNACLE_FUZZ_REQUIRE(!r.text.empty());
    }

    // The file the command writes for this session reads back to it.
    std::string written = adjust_session_header(s.options, s.plan);
    for (const AdjustReading& r : s.readings) written += r.text + "\n";
    AdjustSessionFile again;
    BINNACLE_FUZZ_REQUIRE(accepted([&] { again = read_adjust_session(written, "written.txt"); }));
    BINNACLE_FUZZ_REQUIRE(same(again.options, s.options));
    BINNACLE_FUZZ_REQUIRE(again.plan == s.plan);
    BINNACLE_FUZZ_REQUIRE(again.readings.size() == s.readings.size());
    for (std::size_t i = 0; i < s.readings.size(); ++i)
        BINNACLE_FUZZ_REQUIRE(same(again.readings[i], s.readings[i]));
}

}  // namespace binnacle::fuzz
