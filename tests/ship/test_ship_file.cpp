// The ship file (binnacle/ship/ship_file.hpp), in-process: a valid file gives the ship it describes (the
// numbers written here by hand, or the simulator's own coefficients for the coefficient form), and every
// hostile file is an InputError naming the file, the key and the reason.
#include <cmath>
#include <limits>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/ship/ship_file.hpp"

namespace {

using namespace binnacle;

/// The message of the InputError that parsing `text` as "ship.json" throws ("" when none is thrown).
std::string error_of(const std::string& text, const ShipFieldDefaults& defaults = {}) {
    try {
        (void)parse_ship_file(text, "ship.json", defaults);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(ShipFile, PoissonParametersAndTheFieldAreReadAsWritten) {
    // examples/ship.json, with the vertical equation added.
    const ShipDescription d = parse_ship_file(R"({"name": "Example", "note": "n", "H": 17500, "Z": 46000,
        "a": -0.055, "b": 0.004, "c": 0.010, "d": 0.012, "e": -0.095, "f": -0.006, "P": -200, "Q": -100,
        "g": 0.02, "h": -0.01, "k": 0.3, "R": 150})",
                                              "ship.json");
    const PoissonShip& s = d.ship.horizontal;
    EXPECT_EQ(s.a, -0.055);
    EXPECT_EQ(s.b, 0.004);
    EXPECT_EQ(s.c, 0.010);
    EXPECT_EQ(s.d, 0.012);
    EXPECT_EQ(s.e, -0.095);
    EXPECT_EQ(s.f, -0.006);
    EXPECT_EQ(s.P, -200.0);
    EXPECT_EQ(s.Q, -100.0);
    EXPECT_EQ(d.ship.g, 0.02);
    EXPECT_EQ(d.ship.h, -0.01);
    EXPECT_EQ(d.ship.k, 0.3);
    EXPECT_EQ(d.ship.R, 150.0);
    EXPECT_EQ(d.field.H, 17500.0);
    EXPECT_EQ(d.field.Z, 46000.0);
    // λ = 1 + (a + e)/2 = 1 − 0.075 (docs/model.md §2).
    EXPECT_NEAR(s.lambda(), 0.925, 1e-15);
}

TEST(ShipFile, AbsentKeysAreZeroAndTheCallersFieldIsUsedOrWins) {
    const ShipDescription empty = parse_ship_file("{}", "ship.json");
    EXPECT_EQ(empty.ship.horizontal.a, 0.0);
    EXPECT_EQ(empty.ship.horizontal.P, 0.0);
    EXPECT_EQ(empty.ship.k, 0.0);
    EXPECT_EQ(empty.field.H, 18000.0);  // EarthField's defaults
    EXPECT_EQ(empty.field.Z, 45000.0);

    const ShipDescription fallback = parse_ship_file(R"({"Z": 40000})", "ship.json", {EarthField{15000, 50000}});
    EXPECT_EQ(fallback.field.H, 15000.0);
    EXPECT_EQ(fallback.field.Z, 40000.0);

    // The command line's H and Z win over the file's.
    const ShipDescription given =
        parse_ship_file(R"({"H": 17500, "Z": 46000})", "ship.json", {EarthField{15000, 50000}, true, true});
    EXPECT_EQ(given.field.H, 15000.0);
    EXPECT_EQ(given.field.Z, 50000.0);
}

TEST(ShipFile, CoefficientsAndLambdaGiveAShipWithThoseCoefficients) {
    // The simulator is the referee: the ship built from A..E (degrees) and λ has those exact coefficients
    // in the description's field.
    const ShipDescription d = parse_ship_file(
        R"({"H": 16000, "Z": 48000, "coefficients": {"A": 0.5, "B": 6, "C": -4, "D": 2, "E": 0.3}, "lambda": 0.92})",
        "ship.json");
    const Coefficients c = d.ship.horizontal.coefficients(d.field);
    EXPECT_NEAR(c.A, deg_to_rad(0.5), 1e-12);
    EXPECT_NEAR(c.B, deg_to_rad(6.0), 1e-12);
    EXPECT_NEAR(c.C, deg_to_rad(-4.0), 1e-12);
    EXPECT_NEAR(c.D, deg_to_rad(2.0), 1e-12);
    EXPECT_NEAR(c.E, deg_to_rad(0.3), 1e-12);
    EXPECT_NEAR(d.ship.horizontal.lambda(), 0.92, 1e-12);
    // Coefficients absent are 0, λ absent is 1.
    const ShipDescription z = parse_ship_file(R"({"coefficients": {"B": 3}})", "ship.json");
    const Coefficients cz = z.ship.horizontal.coefficients(z.field);
    EXPECT_NEAR(cz.A, 0.0, 1e-15);
    EXPECT_NEAR(cz.B, deg_to_rad(3.0), 1e-12);
    EXPECT_NEAR(z.ship.horizontal.lambda(), 1.0, 1e-15);
}

TEST(ShipFile, HostileFilesNameTheFileTheKeyAndTheReason) {
    EXPECT_EQ(error_of(R"({"a": "0.1"})"), "ship.json: field 'a': must be a number");
    EXPECT_EQ(error_of(R"({"P": null})"), "ship.json: field 'P': must be a number");
    EXPECT_EQ(error_of(R"({"P": true})"), "ship.json: field 'P': must be a number");
    // A number beyond a double is not JSON to the parser; an infinity in a JSON value is not finite.
    EXPECT_EQ(error_of(R"({"P": 1e999})"),
              "ship.json: not valid JSON (number overflow parsing '1e999')");
    EXPECT_EQ(error_of(R"({"Z": -1e400})"),
              "ship.json: not valid JSON (number overflow parsing '-1e400')");
    for (const char* key : {"P", "Z", "k"}) {
        nlohmann::ordered_json j;
        j[key] = std::numeric_limits<double>::infinity();
        try {
            (void)ship_from_json(j, "ship.json", "", ShipJsonForm::file);
            ADD_FAILURE() << key;
        } catch (const InputError& e) {
            EXPECT_EQ(std::string(e.what()), fmt::format("ship.json: field '{}': must be a finite number", key));
        }
    }
    EXPECT_EQ(error_of(R"({"wind": 3})"),
              "ship.json: field 'wind': unknown key (known: name, note, H, Z, a, b, c, d, e, f, P, Q, g, h, k, R, "
              "coefficients, lambda)");
    EXPECT_EQ(error_of(R"({"H": 0})"), "ship.json: field 'H': the Earth's horizontal intensity must be positive (nT)");
    EXPECT_EQ(error_of(R"({"H": -5})"), "ship.json: field 'H': the Earth's horizontal intensity must be positive (nT)");
    EXPECT_EQ(error_of(R"({"a": -1.2, "e": -1})"),
              "ship.json: field 'a': these a and e give a shielding factor λ = 1 + (a+e)/2 ≤ 0");
    EXPECT_EQ(error_of(R"({"k": -1})"), "ship.json: field 'k': k must be > −1 (1 + k is the vertical induced factor)");
    EXPECT_EQ(error_of(R"({"coefficients": {"B": 1}, "P": 5})"),
              "ship.json: field 'P': give either Poisson parameters or coefficients, not both");
    EXPECT_EQ(error_of(R"({"coefficients": [1, 2, 3]})"),
              "ship.json: field 'coefficients': must be an object {A, B, C, D, E} in degrees");
    EXPECT_EQ(error_of(R"({"coefficients": {"F": 1}})"),
              "ship.json: field 'coefficients.F': unknown key (known: A, B, C, D, E)");
    EXPECT_EQ(error_of(R"({"coefficients": {"AB": 1}})"),
              "ship.json: field 'coefficients.AB': unknown key (known: A, B, C, D, E)");
    EXPECT_EQ(error_of(R"({"coefficients": {"C": "x"}})"), "ship.json: field 'coefficients.C': must be a number");
    EXPECT_EQ(error_of(R"({"coefficients": {"C": 1}, "lambda": 7})"),
              "ship.json: field 'lambda': must be a shielding factor between 0.05 and 5 (usually 0.7–1.0)");
    EXPECT_EQ(error_of(R"({"coefficients": {}, "lambda": -0.5})"),
              "ship.json: field 'lambda': must be a shielding factor between 0.05 and 5 (usually 0.7–1.0)");
    EXPECT_EQ(error_of("[1, 2]"), "ship.json: expected a JSON object with the ship's Poisson parameters");
    EXPECT_EQ(error_of("42"), "ship.json: expected a JSON object with the ship's Poisson parameters");
    // The caller's field is checked too: a ship file cannot be read in a field of no horizontal intensity.
    EXPECT_EQ(error_of("{}", {EarthField{0, 45000}}),
              "ship.json: field 'H': the Earth's horizontal intensity must be positive (nT)");
    // Not JSON at all: truncated, NaN (not JSON), binary bytes, empty.
    for (const std::string& text : {std::string(R"({"a": 0.1, "b")"), std::string(R"({"a": NaN})"),
                                    std::string("\x7f" "ELF\x01\x02\x00\xff", 8), std::string()}) {
        SCOPED_TRACE(text);
        EXPECT_EQ(error_of(text).rfind("ship.json: not valid JSON (", 0), 0u) << error_of(text);
    }
}

TEST(ShipFile, TheVoyageInlineFormNamesItsKeysUnderItsPathAndRefusesLambdaWithoutCoefficients) {
    auto inline_error = [](const std::string& text) {
        try {
            (void)ship_from_json(nlohmann::ordered_json::parse(text), "v.json", "ship", ShipJsonForm::voyage_inline);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_EQ(inline_error(R"({"P": "300"})"), "v.json: field 'ship.P': must be a number");
    EXPECT_EQ(inline_error(R"({"lambda": 0.9})"),
              "v.json: field 'ship.lambda': only with coefficients (Poisson parameters give λ = 1 + (a+e)/2)");
    EXPECT_EQ(inline_error(R"({"coefficients": 5})"), "v.json: field 'ship.coefficients': must be a JSON object");
    EXPECT_EQ(inline_error(R"({"coefficients": {"Q": 1}})"),
              "v.json: field 'ship.coefficients.Q': unknown key (known: A, B, C, D, E)");
    EXPECT_EQ(inline_error(R"({"k": -2})"), "v.json: field 'ship.k': k must be > −1 (1 + k is the vertical induced factor)");
    // The ship file ignores a λ beside Poisson parameters (λ is then 1 + (a+e)/2), as it always has.
    EXPECT_EQ(error_of(R"({"a": -0.1, "lambda": 0.5})"), "");
    const ShipDescription d =
        ship_from_json(nlohmann::ordered_json::parse(R"({"a": -0.1, "e": -0.1, "P": 300, "R": -20})"), "v.json", "ship",
                       ShipJsonForm::voyage_inline);
    EXPECT_EQ(d.ship.horizontal.P, 300.0);
    EXPECT_EQ(d.ship.R, -20.0);
    EXPECT_NEAR(d.ship.horizontal.lambda(), 0.9, 1e-15);
}

}  // namespace
