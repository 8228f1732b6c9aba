// binnacle/ship/correctors.hpp -- the compass correctors as physics: B and C magnets, quadrantal spheres, the
// Flinders bar and the heeling magnet, each turned into changes of Poisson's parameters so that the
// simulator (simulator.hpp, heel.hpp) runs the corrected ship (docs/correctors.md).
//
// Frame: the ship's (x forward, y starboard, z down), origin at the centre of the compass card.
// Units: lengths in metres (inches only where stated), magnetic moments in A·m², fields in nT, Poisson
// parameters dimensionless, coefficients exact and dimensionless (radians of deviation to first order).
// μ0/4π = 1e−7 T·m/A, so a dipole m (A·m²) at r (m) gives fields of order 100·m/r³ nT.
//
// What each corrector changes (derived in docs/correctors.md):
//   fore-and-aft (B) magnets, n of moment m at depth r below the card, red ends forward:
//       ΔP = −100·n·m/r³ nT (red ends aft: +);  ΔB = ΔP/(λH)
//   athwartship (C) magnets, red ends to starboard: ΔQ = −100·n·m/r³ nT (port: +);  ΔC = ΔQ/(λH)
//   quadrantal spheres, radius ρ at ±d athwartship, u = κρ³/d³, w = u/8 (mutual induction):
//       Δa = −2u/(1 + w),  Δe = +4u/(1 − 2w),  Δk = −2u/(1 + w)     (fore-and-aft pair: a and e swapped)
//       hence first order ΔD = (Δa − Δe)/2λ ≈ −3u/λ and Δλ = (Δa + Δe)/2 ≈ +u: D falls as λ rises
//   Flinders bar, length L, at distance d forward (s = +1) or aft (s = −1), top at the card's level:
//       Δc = s·K·[1/d² − d/(d² + L²)^{3/2}],   Δk = −K·L/(d² + L²)^{3/2}
//   heeling magnet, n of moment m at depth r, red ends up: ΔR = −200·n·m/r³ nT (down: +), applied with
//       with_heeling_magnet (heel.hpp).
#pragma once

#include <array>
#include <optional>

#include "binnacle/core/coefficients.hpp"
#include "binnacle/core/corrector_state.hpp"  // BarSide
#include "binnacle/ship/heel.hpp"
#include "binnacle/ship/simulator.hpp"

namespace binnacle {

/// The way the red (north-seeking) ends of the fore-and-aft (B) magnets point.
enum class ForeAftRedEnds { forward, aft };
/// The way the red ends of the athwartship (C) magnets point.
enum class AthwartshipRedEnds { starboard, port };
/// The way the red ends of the heeling magnet(s) point.
enum class VerticalRedEnds { up, down };
/// Where a pair of quadrantal spheres sits: on the athwartship line (the usual place, removes a positive D)
/// or on the fore-and-aft line (removes a negative D).
enum class SpherePlacement { athwartship, fore_and_aft };

/// A tray of horizontal corrector magnets on the binnacle's vertical axis below the card.
struct MagnetTray {
    int count = 0;          ///< magnets in the tray, 0…100 (0: the tray is empty)
    double depth_m = 0.0;   ///< distance below the card's centre, m, > 0 when count > 0
};
struct ForeAftMagnets {
    MagnetTray tray;
    ForeAftRedEnds red_ends = ForeAftRedEnds::forward;
};
struct AthwartshipMagnets {
    MagnetTray tray;
    AthwartshipRedEnds red_ends = AthwartshipRedEnds::starboard;
};
struct HeelingMagnet {
    MagnetTray tray;  ///< vertical magnets in the heeling-magnet tube, depth below the card
    VerticalRedEnds red_ends = VerticalRedEnds::up;
};

/// A pair of soft-iron spheres, centres at distance d either side of the card, at the card's level.
struct Spheres {
    SpherePlacement placement = SpherePlacement::athwartship;
    double radius_m = 0.0;    ///< ρ, m (0: no spheres fitted)
    double distance_m = 0.0;  ///< d from the card's centre to each sphere's centre, m, > ρ when fitted
    /// Optional permanent moments of the two spheres (a badly annealed sphere), A·m², ship's frame
    /// (x, y, z): [0] the starboard (or forward) sphere, [1] the port (or aft) sphere.
    std::array<std::array<double, 3>, 2> permanent_moment_Am2{};
};

/// The Flinders bar: a vertical soft-iron rod, its top at the card's level.
struct FlindersBar {
    BarSide side = BarSide::none;  ///< forward or aft of the compass; none = no bar fitted
    double length_m = 0.0;         ///< L, m, ≥ 0
};

/// The positions of all correctors (the adjuster's state of the binnacle). The default state is no
/// corrector at all.
struct CorrectorSettings {
    ForeAftMagnets b_magnets;
    AthwartshipMagnets c_magnets;
    Spheres spheres;
    FlindersBar bar;
    HeelingMagnet heeling_magnet;
};

/// The binnacle's constants (the hardware that does not move).
struct CorrectorGeometry {
    double magnet_moment_Am2 = 0.0;          ///< moment of one B/C corrector magnet, A·m², > 0 when used
    double heeling_magnet_moment_Am2 = 0.0;  ///< moment of one heeling magnet, A·m², > 0 when used
    /// κ = (μr − 1)/(μr + 2) of the sphere iron, 0 < κ ≤ 1 (1: the highly permeable limit).
    double sphere_kappa = 1.0;
    double bar_distance_m = 0.0;  ///< d from the card's centre to the bar's axis, m, > 0 when a bar is fitted
    /// K = κ_bar·A/4π, m²: the bar's induced pole strength per unit vertical field, times μ0/4π
    /// (A the rod's cross-section, κ_bar its effective axial susceptibility). Calibrate with
    /// bar_constant_from; ≥ 0, > 0 when a bar is fitted.
    double bar_constant_m2 = 0.0;
};

/// The changes of Poisson's parameters the correctors make (added to the ship's).
struct PoissonChange {
    double a = 0, b = 0, c = 0, d = 0, e = 0, f = 0;  ///< dimensionless
    double g = 0, h = 0, k = 0;                       ///< dimensionless
    double P = 0, Q = 0, R = 0;                       ///< nT
};

/// The parameter changes of the whole state (each corrector's sum). Throws InputError naming the field
/// for any non-finite or impossible value (a count outside 0…100, a depth ≤ 0 with magnets in the tray,
/// a sphere distance ≤ its radius, a negative radius or length, κ outside (0, 1], K < 0, a fitted bar
/// with d ≤ 0 or K = 0, magnets in a tray with no magnet moment given).
PoissonChange corrector_change(const CorrectorSettings& state, const CorrectorGeometry& geometry);

/// The ship with the correctors of `state` fitted: the bare ship's parameters plus corrector_change (the
/// heeling magnet's ΔR through with_heeling_magnet). The zero state returns the ship unchanged.
PoissonShip3D apply(const PoissonShip3D& ship, const CorrectorSettings& state, const CorrectorGeometry& geometry);

/// What a change of the corrector state does to the coefficients.
struct CorrectorEffects {
    Coefficients before, after;  ///< exact coefficients of the bare ship with `from` and with `to`
    Coefficients change;         ///< after − before, exact
    double lambda_before = 1, lambda_after = 1;
    double delta_lambda = 0;          ///< exact
    /// ΔA..ΔE to first order in the parameter changes: ΔB = (ΔP + Δc·Z)/λH − B·Δλ/λ,
    /// ΔC = (ΔQ + Δf·Z)/λH − C·Δλ/λ, ΔD = (Δa − Δe)/2λ − D·Δλ/λ, ΔA = −A·Δλ/λ, ΔE = −E·Δλ/λ (correctors
    /// on the axes change no b, d) — λ and D move together, and every coefficient is rescaled by λ/λ'.
    Coefficients first_order;
    double delta_lambda_first_order = 0;  ///< (Δa + Δe)/2 (exact for λ itself: λ is linear in a, e)
    PoissonChange parameters;         ///< corrector_change(to) − corrector_change(from)
    double delta_J = 0;               ///< exact change of the heeling coefficient J (heel.hpp)
};
/// The effects of moving the correctors from `from` to `to` on the bare ship `ship` in `field` (exact from
/// the modified ships' coefficients; first order beside). First order uses λ of the `from` state.
CorrectorEffects effects(const PoissonShip3D& ship, const EarthField& field, const CorrectorSettings& from,
                         const CorrectorSettings& to, const CorrectorGeometry& geometry);

// --- the single correctors, forward and inverse ---------------------------------------------------------

/// Field along its moment at the compass of `count` horizontal magnets at depth r below it, nT:
/// −100·count·m/r³ (the equatorial field of a dipole points against the moment).
double horizontal_tray_field(int count, double moment_Am2, double depth_m);

/// The field a B or C change wants: λH·ΔB (or λH·ΔC), nT.
double field_change_for(double coefficient_change, double lambda, const EarthField& field);

/// A horizontal tray setting: depth and red-end direction (+1: forward / starboard, −1: aft / port).
struct TraySetting {
    double depth_m = 0;
    int red_end_sign = +1;
};
/// The depth at which `count` magnets of moment m give the field change ΔF (nT) along +x (or +y):
/// r = (100·count·m/|ΔF|)^{1/3}, red ends forward (starboard) when ΔF < 0. Throws InputError for
/// ΔF = 0 or non-finite, count < 1, m ≤ 0.
TraySetting tray_depth_for(double field_change_nT, int count, double moment_Am2);
/// The (real) number of magnets at depth r that gives |ΔF|: 100·count·m/r³ = |ΔF|. Throws InputError for
/// non-finite input, r ≤ 0, m ≤ 0.
double magnet_count_for(double field_change_nT, double depth_m, double moment_Am2);

/// The pair of spheres alone: the parameter changes (exact in the dipole model with mutual induction).
PoissonChange sphere_change(const Spheres& spheres, double kappa);

/// The Flinders bar alone: Δc and Δk (dimensionless).
PoissonChange bar_change(const FlindersBar& bar, const CorrectorGeometry& geometry);
/// g(L) = 1/d² − d/(d² + L²)^{3/2}, m⁻²: the bar's horizontal effect per unit K at length L (0 at L = 0,
/// rising to 1/d²).
double bar_shape(double length_m, double distance_m);

/// The bar that gives the ship's bar effect a change `c_change` (dimensionless, e.g.
/// FlindersBarAdvice::c_change) from the bar fitted now.
struct BarSetting {
    BarSide side = BarSide::none;
    double length_m = 0;
    double length_in = 0;  ///< the same in inches (1 in = 0.0254 m exactly)
};
/// Solves s·K·g(L_new) = s₀·K·g(L_now) + c_change for the side s and length L_new ≥ 0 in closed form,
/// L = √((d/(1/d² − |c|/K))^{2/3} − d²). Throws InputError for bad geometry or input, DomainError when
/// |c_bar wanted| ≥ K/d² (no length of this bar at this distance gives it).
BarSetting bar_length_for(double c_change, const FlindersBar& now, const CorrectorGeometry& geometry);
/// K from an observed Δc between a bar of length L at distance d and no bar: K = |Δc|/g(L).
double bar_constant_from(double observed_c_change, double length_m, double distance_m);

/// The heeling magnet's ΔR, nT: ±200·count·m/r³ (the axial field; red ends up: −, the field points up).
double heeling_magnet_field(const HeelingMagnet& magnet, double moment_Am2);
/// The depth and red-end direction of `count` heeling magnets that give ΔR (nT).
struct HeelingMagnetSetting {
    double depth_m = 0;
    VerticalRedEnds red_ends = VerticalRedEnds::up;
};
HeelingMagnetSetting heeling_magnet_depth_for(double delta_R_nT, int count, double moment_Am2);

/// The magnetic field of a point dipole m (A·m²) at `source` (m), at `point` (m), nT, ship's frame:
/// 100·[3(m·r̂)r̂ − m]/r³. Throws InputError when the points coincide.
std::array<double, 3> dipole_field_nT(const std::array<double, 3>& moment_Am2, const std::array<double, 3>& source_m,
                                      const std::array<double, 3>& point_m);

}  // namespace binnacle
