// The ship file: ship_input.hpp.
#include "ship_input.hpp"

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "binnacle/core/error.hpp"
#include "cli_common.hpp"

namespace binnacle::cli {

namespace {

double number_field(const nlohmann::ordered_json& j, const char* key, const std::string& source, double fallback) {
    if (!j.contains(key)) return fallback;
    if (!j[key].is_number()) throw InputError("must be a number", source, 0, key);
    const double v = j[key].get<double>();
    if (!std::isfinite(v)) throw InputError("must be a finite number", source, 0, key);
    return v;
}

/// The vertical equation's g, h, k (dimensionless) and R (nT), each 0 when absent.
void read_vertical(const nlohmann::ordered_json& j, const std::string& src, PoissonShip3D& out) {
    out.g = number_field(j, "g", src, 0);
    out.h = number_field(j, "h", src, 0);
    out.k = number_field(j, "k", src, 0);
    out.R = number_field(j, "R", src, 0);
    if (!(1.0 + out.k > 0)) throw InputError("k must be > −1 (1 + k is the vertical induced factor)", src, 0, "k");
}

}  // namespace

/// The ship file: Poisson parameters {a..f (dimensionless), P, Q (nT)} or {coefficients {A..E} (degrees),
/// lambda}, with optional H, Z (nT).
PoissonShip3D read_ship(const std::string& name, EarthField& field, bool H_given, bool Z_given) {
    const std::string text = read_input(name);
    const std::string src = display_name(name);
    nlohmann::ordered_json j;
    try {
        j = nlohmann::ordered_json::parse(text);
    } catch (const nlohmann::json::exception& e) {
        throw InputError(fmt::format("not valid JSON ({})", e.what()), src);
    }
    if (!j.is_object()) throw InputError("expected a JSON object with the ship's Poisson parameters", src);
    static const char* known[] = {"name", "note", "H", "Z", "a", "b", "c", "d", "e", "f", "P", "Q", "g", "h", "k", "R", "coefficients", "lambda"};
    for (auto it = j.begin(); it != j.end(); ++it) {
        bool ok = false;
        for (const char* k : known) ok = ok || it.key() == k;
        if (!ok)
            throw InputError("unknown key (known: name, note, H, Z, a, b, c, d, e, f, P, Q, g, h, k, R, coefficients, lambda)", src,
                             0, it.key());
    }
    if (!H_given) field.H = number_field(j, "H", src, field.H);
    if (!Z_given) field.Z = number_field(j, "Z", src, field.Z);
    if (!(field.H > 0)) throw InputError("the Earth's horizontal intensity must be positive (nT)", src, 0, "H");
    if (j.contains("coefficients")) {
        for (const char* k : {"a", "b", "c", "d", "e", "f", "P", "Q"})
            if (j.contains(k)) throw InputError("give either Poisson parameters or coefficients, not both", src, 0, k);
        const auto& c = j["coefficients"];
        if (!c.is_object()) throw InputError("must be an object {A, B, C, D, E} in degrees", src, 0, "coefficients");
        for (auto it = c.begin(); it != c.end(); ++it)
            if (it.key().size() != 1 || std::string("ABCDE").find(it.key()) == std::string::npos)
                throw InputError("unknown key (known: A, B, C, D, E)", src, 0, "coefficients." + it.key());
        CoefficientsDeg d;
        d.A = number_field(c, "A", src, 0);
        d.B = number_field(c, "B", src, 0);
        d.C = number_field(c, "C", src, 0);
        d.D = number_field(c, "D", src, 0);
        d.E = number_field(c, "E", src, 0);
        const double lambda = number_field(j, "lambda", src, 1.0);
        if (!(lambda >= 0.05 && lambda <= 5.0))
            throw InputError("must be a shielding factor between 0.05 and 5 (usually 0.7–1.0)", src, 0, "lambda");
        PoissonShip3D out;
        out.horizontal = PoissonShip::from_coefficients(from_degrees(d), lambda, field);
        read_vertical(j, src, out);
        return out;
    }
    PoissonShip3D out;
    PoissonShip& s = out.horizontal;
    s.a = number_field(j, "a", src, 0);
    s.b = number_field(j, "b", src, 0);
    s.c = number_field(j, "c", src, 0);
    s.d = number_field(j, "d", src, 0);
    s.e = number_field(j, "e", src, 0);
    s.f = number_field(j, "f", src, 0);
    s.P = number_field(j, "P", src, 0);
    s.Q = number_field(j, "Q", src, 0);
    if (!(s.lambda() > 0)) throw InputError("these a and e give a shielding factor λ = 1 + (a+e)/2 ≤ 0", src, 0, "a");
    read_vertical(j, src, out);
    return out;
}


}  // namespace binnacle::cli
