// Test support for the latitude suite: the WMM2025 field at real ports, and a Poisson ship.
#pragma once

#include <cmath>

#include "binnacle/sea/geomagnetism.hpp"
#include "binnacle/sea/latitude.hpp"
#include "binnacle/ship/simulator.hpp"

namespace binnacle::lattest {

inline const GeomagneticModel& wmm() {
    static const GeomagneticModel m("wmm2025", BINNACLE_WMM_DATA_DIR);
    return m;
}

inline constexpr double year = 2026.5;

// Ports (degrees, WGS84).
inline constexpr GeoPosition gdansk{54.35, 18.65};
inline constexpr GeoPosition cape_town{-33.92, 18.42};
inline constexpr GeoPosition singapore{1.29, 103.85};
inline constexpr GeoPosition rio{-22.90, -43.20};
inline constexpr GeoPosition halifax{44.65, -63.57};

inline EarthField field_at(const GeoPosition& p) {
    return earth_field_at(wmm(), p, year);
}

/// A typical merchant ship: the bridge forward of most of her iron (c < 0), a little asymmetry (f),
/// λ = 1 + (a + e)/2 ≈ 0.93.
inline PoissonShip typical_ship() {
    PoissonShip s;
    s.a = -0.09;
    s.e = -0.05;
    s.b = 0.004;
    s.d = -0.006;
    s.c = -0.035;
    s.f = 0.006;
    s.P = 420.0;
    s.Q = -150.0;
    return s;
}

/// B and C of the ship at a place, as a swing there would find them (no noise).
inline SemicircularAtPlace observed(const PoissonShip& ship, const EarthField& f) {
    const Coefficients k = ship.coefficients(f);
    SemicircularAtPlace p;
    p.field = f;
    p.B = k.B;
    p.C = k.C;
    return p;
}

inline CompassTable table_at(const PoissonShip& ship, const EarthField& f) {
    return {ship.coefficients(f), ship.lambda()};
}

}  // namespace binnacle::lattest
