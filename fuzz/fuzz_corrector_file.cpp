// Fuzz target: the corrector files (binnacle/ship/corrector_file.hpp), the corrector state and the
// binnacle's geometry that `binnacle correct` reads and writes (docs/fuzzing.md).
//
// The input is read as both files. Each reader returns a value or throws InputError; a value read is
// written back (corrector_settings_json, binnacle_geometry_json) in a form the reader takes again, to the
// same JSON: what `correct` writes is the next run's input.
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "binnacle/ship/corrector_file.hpp"
#include "fuzz_target.hpp"

namespace binnacle::fuzz {

void fuzz_corrector_file(std::string_view input) {
    const std::string text(input);
    CorrectorSettings settings;
    if (accepted([&] { settings = parse_corrector_settings(text, "correctors.json"); })) {
        const nlohmann::ordered_json written = corrector_settings_json(settings);
        CorrectorSettings again;
        BINNACLE_FUZZ_REQUIRE(
            accepted([&] { again = parse_corrector_settings(written.dump(), "written.json"); }));
        BINNACLE_FUZZ_REQUIRE(corrector_settings_json(again) == written);
    }
    BinnacleGeometry geometry;
    if (accepted([&] { geometry = parse_binnacle_geometry(text, "geometry.json"); })) {
        const nlohmann::ordered_json written = binnacle_geometry_json(geometry);
        BinnacleGeometry again;
        BINNACLE_FUZZ_REQUIRE(
            accepted([&] { again = parse_binnacle_geometry(written.dump(), "written.json"); }));
        BINNACLE_FUZZ_REQUIRE(binnacle_geometry_json(again) == written);
    }
}

}  // namespace binnacle::fuzz
