// Fuzz target: the ship file (binnacle/ship/ship_file.hpp), `simulate --ship` and the voyage file's inline
// "ship" (docs/fuzzing.md).
//
// The input is a ship file. parse_ship_file returns a ship or throws InputError; the same JSON read as a
// voyage's inline ship (ship_from_json, ShipJsonForm::voyage_inline) likewise. A ship read has every
// Poisson parameter and R finite, H > 0, 1 + k > 0 and λ = 1 + (a + e)/2 > 0 (what the reader refuses
// otherwise), and reading is deterministic.
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "binnacle/ship/ship_file.hpp"
#include "fuzz_target.hpp"

namespace binnacle::fuzz {

namespace ship_file_target {

void check(const ShipDescription& d) {
    const PoissonShip& s = d.ship.horizontal;
    for (double v :
         {s.a, s.b, s.c, s.d, s.e, s.f, s.P, s.Q, d.ship.g, d.ship.h, d.ship.k, d.ship.R, d.field.Z})
        BINNACLE_FUZZ_REQUIRE(std::isfinite(v));
    BINNACLE_FUZZ_REQUIRE(std::isfinite(d.field.H) && d.field.H > 0);
    BINNACLE_FUZZ_REQUIRE(1.0 + d.ship.k > 0);
}

bool same(const ShipDescription& x, const ShipDescription& y) {
    const PoissonShip &a = x.ship.horizontal, &b = y.ship.horizontal;
    return a.a == b.a && a.b == b.b && a.c == b.c && a.d == b.d && a.e == b.e && a.f == b.f && a.P == b.P &&
           a.Q == b.Q && x.ship.g == y.ship.g && x.ship.h == y.ship.h && x.ship.k == y.ship.k &&
           x.ship.R == y.ship.R && x.field.H == y.field.H && x.field.Z == y.field.Z;
}

}  // namespace ship_file_target

void fuzz_ship_file(std::string_view input) {
    using namespace ship_file_target;
    const std::string text(input);
    ShipDescription ship;
    if (accepted([&] { ship = parse_ship_file(text, "ship.json"); })) {
        check(ship);
        ShipDescription again;
        BINNACLE_FUZZ_REQUIRE(accepted([&] { again = parse_ship_file(text, "ship.json"); }) &&
                              same(ship, again));
    }
    // The same keys inline in a voyage file.
    const nlohmann::ordered_json j = nlohmann::ordered_json::parse(text, nullptr, false);
    if (j.is_discarded()) return;
    ShipDescription inline_ship;
    if (accepted(
            [&] { inline_ship = ship_from_json(j, "voyage.json", "ship", ShipJsonForm::voyage_inline); }))
        check(inline_ship);
}

}  // namespace binnacle::fuzz
