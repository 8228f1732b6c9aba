// Fuzz target: the analysis file (binnacle/core/analysis_file.hpp), what `binnacle analyze --json` writes
// and `--record FILE.json`, `table` and `convert` read back (docs/fuzzing.md).
//
// The input is an analysis file. read_analysis_json returns the coefficients or throws InputError; the
// coefficients read are finite and within ±90°, λ finite and > 0 when present. read_analysis_std_errors
// returns nothing or standard errors in [0, 90], or throws InputError.
#include <optional>
#include <string>
#include <string_view>

#include "binnacle/core/analysis_file.hpp"
#include "fuzz_target.hpp"

namespace binnacle::fuzz {

namespace analysis_file_target {

void check(const CoefficientsDeg& c, double lo, double hi) {
    for (double v : {c.A, c.B, c.C, c.D, c.E}) BINNACLE_FUZZ_REQUIRE(std::isfinite(v) && v >= lo && v <= hi);
}

}  // namespace analysis_file_target

void fuzz_analysis_file(std::string_view input) {
    using namespace analysis_file_target;
    const std::string text(input);
    AnalysisRecord r;
    if (accepted([&] { r = read_analysis_json(text, "analysis.json"); })) {
        check(r.coefficients, -90, 90);
        BINNACLE_FUZZ_REQUIRE(!r.lambda || (std::isfinite(*r.lambda) && *r.lambda > 0));
    }
    std::optional<CoefficientsDeg> se;
    if (accepted([&] { se = read_analysis_std_errors(text, "analysis.json"); }) && se) check(*se, 0, 90);
}

}  // namespace binnacle::fuzz
