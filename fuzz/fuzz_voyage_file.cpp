// Fuzz target: the voyage file (binnacle/simulation/voyage_file.hpp), `simulate --nmea VOYAGE.json`
// (docs/fuzzing.md).
//
// The input is a voyage file. parse_voyage_file returns a voyage spec or throws InputError, whatever the
// text; a "ship" that names a file gets examples/ship.json's text when the name ends in ".json" and an
// InputError ("no such file") otherwise, as the command's reader would. Reading is deterministic (the
// same text gives the same seed, start and flags); its start is finite (the ranges are voyage::Voyage's).
#include <string>
#include <string_view>

#include "binnacle/simulation/voyage_file.hpp"
#include "fuzz_target.hpp"

namespace binnacle::fuzz {

namespace voyage_file_target {

// examples/ship.json, as a voyage's ship file.
constexpr const char* ship_file = R"({"name": "Example general cargo ship", "H": 17500, "Z": 46000,
  "a": -0.055, "b": 0.004, "c": 0.010, "d": 0.012, "e": -0.095, "f": -0.006, "P": -200, "Q": -100})";

std::string read_ship(const std::string& path) {
    if (path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0) return ship_file;
    throw InputError("no such file", path);
}

}  // namespace voyage_file_target

void fuzz_voyage_file(std::string_view input) {
    using namespace voyage_file_target;
    const std::string text(input);
    voyage::VoyageFile v, again;
    if (!accepted([&] { v = voyage::parse_voyage_file(text, "voyage.json", "/fuzz", read_ship); })) return;
    BINNACLE_FUZZ_REQUIRE(
        accepted([&] { again = voyage::parse_voyage_file(text, "voyage.json", "/fuzz", read_ship); }));
    BINNACLE_FUZZ_REQUIRE(v.seed_given == again.seed_given && v.timestamps_given == again.timestamps_given);
    BINNACLE_FUZZ_REQUIRE(v.spec.seed == again.spec.seed && v.spec.start_unix_ms == again.spec.start_unix_ms);
    BINNACLE_FUZZ_REQUIRE(std::isfinite(v.spec.start.lat_deg));
    BINNACLE_FUZZ_REQUIRE(std::isfinite(v.spec.start.lon_deg));
}

}  // namespace binnacle::fuzz
