// The single-setting correction from a swing (docs/correctors.md §8): the equivalent bare ship from the
// swing's coefficients and the present correctors, then spheres, bar, heeling magnet and the B and C magnets
// solved in that order on the exact corrected ship (correctors.hpp), and the table predicted.
#include "binnacle/ship/correction.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>

#include <fmt/format.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/ship/heel.hpp"
#include "ship_checks.hpp"

namespace binnacle {

namespace {

using detail::bad;
using detail::check_finite;
using detail::max_magnets;
using detail::metres_per_inch;
// A field change below this is no change (nT): far below what any compass shows (1 nT at H = 18000 nT is
// 0.003° of deviation), far above the rounding of the sums (~1e-12 of the tray fields).
constexpr double negligible_field_nT = 1e-6;
// A coefficient change below this needs no corrector to move (radians of deviation, 6e-11 degrees).
constexpr double negligible_coefficient = 1e-12;

std::string deg(double rad, int decimals = 2) { return format_number(rad_to_deg(rad), decimals, true) + "°"; }
std::string cm(double m) { return format_number(100.0 * m, 1) + " cm"; }
std::string metres_inches(double m) {
    return fmt::format("{} m ({} in)", format_number(m, 3), format_number(m / metres_per_inch, 1));
}
std::string magnets(int n) { return fmt::format("{} magnet{}", n, n == 1 ? "" : "s"); }

void check_request(const CorrectionRequest& r) {
    const char* keys[] = {"coefficients.A", "coefficients.B", "coefficients.C", "coefficients.D", "coefficients.E"};
    const auto v = as_array(r.coefficients);
    for (std::size_t i = 0; i < v.size(); ++i) {
        check_finite(v[i], keys[i], "a coefficient");
        if (std::fabs(v[i]) > 1.0)
            throw bad(keys[i], fmt::format("a coefficient of {:.1f}° is not a compass's: |coefficient| must be ≤ "
                                           "1 (57.3°)",
                                           rad_to_deg(v[i])));
    }
    check_finite(r.lambda, "lambda", "λ");
    if (!(r.lambda > 0.0 && r.lambda <= 3.0))
        throw bad("lambda", fmt::format("λ must be a shielding factor in (0, 3], not {}", r.lambda));
    check_finite(r.field.H, "field.H", "H");
    check_finite(r.field.Z, "field.Z", "Z");
    if (!(r.field.H > 0.0)) throw bad("field.H", fmt::format("H must be a positive number of nT, not {}", r.field.H));
    if (r.field.H > 1e5 || std::fabs(r.field.Z) > 1e5)
        throw bad(r.field.H > 1e5 ? "field.H" : "field.Z", "the Earth's field is below 100000 nT everywhere");
    const double max_target = deg_to_rad(10.0);
    const std::pair<double, const char*> targets[] = {
        {r.target_B, "target_B"}, {r.target_C, "target_C"}, {r.target_D, "target_D"}};
    for (const auto& [t, name] : targets) {
        check_finite(t, name, "a target");
        if (std::fabs(t) > max_target)
            throw bad(name, fmt::format("a target of {:.2f}° is not a correction: a target must be within ±10°",
                                        rad_to_deg(t)));
    }
    check_finite(r.target_J, "target_J", "the target J");
    if (std::fabs(r.target_J) > 1.0) throw bad("target_J", "the target J must be within ±1 degree per degree of heel");
    if (r.bar_c_change && r.bar)
        throw bad("bar_c_change", "give either the bar's change of c or the bar wanted, not both");
    if (r.bar_c_change) {
        check_finite(*r.bar_c_change, "bar_c_change", "the bar's change of c");
        if (std::fabs(*r.bar_c_change) > 1.0) throw bad("bar_c_change", "a change of c must be within ±1");
    }
    if (r.bar) {
        check_finite(r.bar->length_m, "bar_wanted.length_m", "the bar length wanted");
        if (r.bar->length_m < 0.0 || r.bar->length_m > 3.0)
            throw bad("bar_wanted.length_m",
                      fmt::format("the bar length wanted must be from 0 to 3 m, not {} m", r.bar->length_m));
        if (r.bar->length_m > 0.0 && r.bar->side == BarSide::none)
            throw bad("bar_wanted.side", "a bar of non-zero length must be forward or aft");
    }
    if (r.vertical_force_ratio && r.heeling_J)
        throw bad("vertical_force_ratio", "give either the vertical force ratio or J, not both");
    if (r.vertical_force_ratio) {
        check_finite(*r.vertical_force_ratio, "vertical_force_ratio", "the vertical force ratio");
        if (!(*r.vertical_force_ratio > 0.0 && *r.vertical_force_ratio <= 3.0))
            throw bad("vertical_force_ratio",
                      fmt::format("the vertical force ratio aboard/ashore must be in (0, 3], not {}",
                                  *r.vertical_force_ratio));
        if (std::fabs(r.field.Z) < 0.01 * r.field.H)
            throw bad("vertical_force_ratio",
                      "at the magnetic equator (Z ≈ 0) the vertical force ratio says nothing: give J instead");
    }
    if (r.heeling_J) {
        check_finite(*r.heeling_J, "heeling_J", "J");
        if (std::fabs(*r.heeling_J) > 5.0)
            throw bad("heeling_J", "J must be within ±5 degrees per degree of heel");
    }
}

void check_tray_limits(const TrayLimits& t, const std::string& name) {
    check_finite(t.min_depth_m, name + ".min_depth_m", "the highest tray setting");
    check_finite(t.max_depth_m, name + ".max_depth_m", "the lowest tray setting");
    if (!(t.min_depth_m > 0.0))
        throw bad(name + ".min_depth_m", fmt::format("the highest setting must be below the card (> 0 m), not {} m",
                                                     t.min_depth_m));
    if (!(t.max_depth_m > t.min_depth_m) || t.max_depth_m > 5.0)
        throw bad(name + ".max_depth_m",
                  fmt::format("the lowest setting must be below the highest ({} m) and within 5 m, not {} m",
                              t.min_depth_m, t.max_depth_m));
    if (t.max_count < 1 || t.max_count > max_magnets)
        throw bad(name + ".max_count",
                  fmt::format("a tray holds 1…{} magnets, not {}", max_magnets, t.max_count));
}

void check_sphere_limits(const SphereLimits& s) {
    check_finite(s.min_clearance_m, "limits.spheres.min_clearance_m", "the spheres' clearance");
    check_finite(s.max_distance_m, "limits.spheres.max_distance_m", "the spheres' farthest distance");
    if (!(s.min_clearance_m > 0.0))
        throw bad("limits.spheres.min_clearance_m", "the clearance between the card's centre and a sphere must be > 0 m");
    if (!(s.max_distance_m > s.min_clearance_m) || s.max_distance_m > 5.0)
        throw bad("limits.spheres.max_distance_m",
                  fmt::format("the farthest sphere distance must exceed the clearance ({} m) and be within 5 m, not "
                              "{} m",
                              s.min_clearance_m, s.max_distance_m));
    for (double r : s.radii_m) {
        check_finite(r, "limits.spheres.radii_m", "a sphere radius");
        if (!(r > 0.0 && r <= 0.5))
            throw bad("limits.spheres.radii_m", fmt::format("a sphere radius must be in (0, 0.5] m, not {} m", r));
    }
}

void check_limits(const BinnacleLimits& l) {
    if (l.b_tray) check_tray_limits(*l.b_tray, "limits.b_tray");
    if (l.c_tray) check_tray_limits(*l.c_tray, "limits.c_tray");
    if (l.heeling_tray) check_tray_limits(*l.heeling_tray, "limits.heeling_tray");
    if (l.spheres) check_sphere_limits(*l.spheres);
    if (l.bar_max_length_m) {
        check_finite(*l.bar_max_length_m, "limits.bar_max_length_m", "the longest bar");
        if (!(*l.bar_max_length_m > 0.0 && *l.bar_max_length_m <= 3.0))
            throw bad("limits.bar_max_length_m",
                      fmt::format("the longest bar the holder takes must be in (0, 3] m, not {} m", *l.bar_max_length_m));
    }
}

PoissonShip3D minus(const PoissonShip3D& ship, const PoissonChange& c) {
    PoissonShip3D s = ship;
    PoissonShip& p = s.horizontal;
    p.a -= c.a; p.b -= c.b; p.c -= c.c; p.d -= c.d; p.e -= c.e; p.f -= c.f;
    p.P -= c.P; p.Q -= c.Q;
    s.g -= c.g; s.h -= c.h; s.k -= c.k;
    return with_heeling_magnet(s, -c.R);
}

const char* line_name(SpherePlacement p) { return p == SpherePlacement::athwartship ? "athwartship" : "fore-and-aft"; }
const char* bar_side_name(BarSide s) {
    return s == BarSide::forward ? "forward" : (s == BarSide::aft ? "aft" : "none");
}

// The signed tray fields the present correctors make (nT, along +x, +y, +z).
double b_tray_field(const ForeAftMagnets& m, double moment) {
    const double f = horizontal_tray_field(m.tray.count, moment, m.tray.depth_m);
    return m.red_ends == ForeAftRedEnds::forward ? f : -f;
}
double c_tray_field(const AthwartshipMagnets& m, double moment) {
    const double f = horizontal_tray_field(m.tray.count, moment, m.tray.depth_m);
    return m.red_ends == AthwartshipRedEnds::starboard ? f : -f;
}

/// "3 magnets, red ends forward, 31.2 cm below the card" or "empty".
std::string tray_text(const MagnetTray& t, const std::string& direction) {
    if (t.count == 0) return "empty";
    return fmt::format("{}, red ends {}, {} below the card", magnets(t.count), direction, cm(t.depth_m));
}

/// The instruction for a tray (B, C or heeling magnet) from `before` to `after`.
CorrectorInstruction tray_instruction(const std::string& name, const MagnetTray& before, const std::string& dir0,
                                      const MagnetTray& after, const std::string& dir1, const std::string& holder) {
    CorrectorInstruction in;
    in.corrector = name;
    in.before = tray_text(before, dir0);
    in.after = tray_text(after, dir1);
    in.count = after.count;
    in.direction = after.count > 0 ? dir1 : std::string();
    if (after.count > 0) {
        in.depth_m = after.depth_m;
        in.depth_cm = 100.0 * after.depth_m;
    }
    const bool same_dir = dir0 == dir1 || before.count == 0 || after.count == 0;
    in.changed = before.count != after.count || (after.count > 0 && (!same_dir || after.depth_m != before.depth_m));
    in.reversed = before.count > 0 && after.count > 0 && dir0 != dir1;
    in.emptied = before.count > 0 && after.count == 0;
    if (!in.changed) {
        in.action = before.count == 0 ? fmt::format("leave the {} empty", holder)
                                      : fmt::format("leave the {} as it is ({})", holder, in.before);
        return in;
    }
    if (in.emptied) {
        in.action = fmt::format("empty the {}: take out the {}", holder, magnets(before.count));
        return in;
    }
    if (before.count == 0) {
        in.action = fmt::format("put {} in the {}, red ends {}, at {} below the card", magnets(after.count), holder,
                                dir1, cm(after.depth_m));
        return in;
    }
    std::vector<std::string> parts;
    if (in.reversed) parts.push_back(fmt::format("turn the magnets over, red ends {}", dir1));
    if (after.count > before.count)
        parts.push_back(fmt::format("add {} ({} in all)", magnets(after.count - before.count), after.count));
    else if (after.count < before.count)
        parts.push_back(fmt::format("take out {} ({} left)", magnets(before.count - after.count), after.count));
    const double dz = after.depth_m - before.depth_m;
    if (dz != 0.0) {
        const char* verb = dz > 0.0 ? "lower" : "raise";
        if (std::fabs(dz) < 5e-4)
            parts.push_back(fmt::format("{} the {} by {} mm, to {}", verb, holder, format_number(1000.0 * std::fabs(dz), 1),
                                        cm(after.depth_m)));
        else
            parts.push_back(fmt::format("{} the {} from {} to {} below the card", verb, holder, cm(before.depth_m),
                                        cm(after.depth_m)));
    } else {
        parts.push_back(fmt::format("keep the {} at {}", holder, cm(after.depth_m)));
    }
    std::string s;
    for (std::size_t i = 0; i < parts.size(); ++i) s += (i ? ", " : "") + parts[i];
    in.action = s;
    return in;
}

std::string spheres_text(const Spheres& s) {
    if (s.radius_m == 0.0) return "none";
    return fmt::format("radius {} ({} in diameter), {}, centres {} from the card's centre",
                       format_number(100.0 * s.radius_m, 2) + " cm",
                       format_number(2.0 * s.radius_m / metres_per_inch, 1), line_name(s.placement), cm(s.distance_m));
}

CorrectorInstruction sphere_instruction(const Spheres& before, const Spheres& after, bool corrected) {
    CorrectorInstruction in;
    in.corrector = "D spheres";
    in.before = spheres_text(before);
    in.after = spheres_text(after);
    in.count = after.radius_m > 0.0 ? 2 : 0;
    in.direction = after.radius_m > 0.0 ? line_name(after.placement) : "none";
    if (after.radius_m > 0.0) {
        in.radius_m = after.radius_m;
        in.distance_m = after.distance_m;
        in.distance_cm = 100.0 * after.distance_m;
    }
    const bool fitted0 = before.radius_m > 0.0, fitted1 = after.radius_m > 0.0;
    in.changed = fitted0 != fitted1 ||
                 (fitted1 && (before.radius_m != after.radius_m || before.distance_m != after.distance_m ||
                              before.placement != after.placement));
    in.reversed = fitted0 && fitted1 && before.placement != after.placement;
    in.emptied = fitted0 && !fitted1;
    if (!in.changed) {
        in.action = !corrected ? (fitted0 ? "leave the spheres as they are (not asked to correct D): " + in.before
                                          : "no spheres (not asked to correct D)")
                               : (fitted0 ? "leave the spheres as they are: " + in.before : "no spheres needed");
    } else if (in.emptied) {
        in.action = "take the spheres off";
    } else if (!fitted0) {
        in.action = fmt::format("fit spheres of radius {} ({} in diameter) on the {} line, centres {} from the "
                                "card's centre",
                                format_number(100.0 * after.radius_m, 2) + " cm",
                                format_number(2.0 * after.radius_m / metres_per_inch, 1), line_name(after.placement),
                                cm(after.distance_m));
    } else if (before.radius_m != after.radius_m) {
        in.action = fmt::format("replace the spheres (radius {}) by spheres of radius {} ({} in diameter) on the {} "
                                "line, centres {} from the card's centre",
                                format_number(100.0 * before.radius_m, 2) + " cm",
                                format_number(100.0 * after.radius_m, 2) + " cm",
                                format_number(2.0 * after.radius_m / metres_per_inch, 1), line_name(after.placement),
                                cm(after.distance_m));
    } else if (in.reversed) {
        in.action = fmt::format("move the spheres to the {} line, centres {} from the card's centre",
                                line_name(after.placement), cm(after.distance_m));
    } else {
        in.action = fmt::format("move the spheres {} from {} to {} (centres from the card's centre)",
                                after.distance_m < before.distance_m ? "in" : "out", cm(before.distance_m),
                                cm(after.distance_m));
    }
    return in;
}

std::string bar_text(const FlindersBar& b) {
    if (b.side == BarSide::none || b.length_m == 0.0) return "none";
    return fmt::format("{}, length {}", bar_side_name(b.side), metres_inches(b.length_m));
}

CorrectorInstruction bar_instruction(const FlindersBar& before, const FlindersBar& after) {
    CorrectorInstruction in;
    in.corrector = "Flinders bar";
    in.before = bar_text(before);
    in.after = bar_text(after);
    const bool fitted0 = before.side != BarSide::none && before.length_m > 0.0;
    const bool fitted1 = after.side != BarSide::none && after.length_m > 0.0;
    in.direction = fitted1 ? bar_side_name(after.side) : "none";
    in.length_m = fitted1 ? after.length_m : 0.0;
    in.length_in = *in.length_m / metres_per_inch;
    in.changed = fitted0 != fitted1 || (fitted1 && (before.side != after.side || before.length_m != after.length_m));
    in.reversed = fitted0 && fitted1 && before.side != after.side;
    in.emptied = fitted0 && !fitted1;
    if (!in.changed)
        in.action = fitted0 ? "leave the bar as it is: " + in.before : "no bar";
    else if (in.emptied)
        in.action = "take the bar out";
    else if (!fitted0)
        in.action = fmt::format("fit a bar {} of the compass, length {} (top at the card's level)",
                                bar_side_name(after.side), metres_inches(after.length_m));
    else if (in.reversed)
        in.action = fmt::format("move the bar from {} to {} of the compass, length {}", bar_side_name(before.side),
                                bar_side_name(after.side), metres_inches(after.length_m));
    else
        in.action = fmt::format("{} the bar from {} to {}", after.length_m > before.length_m ? "lengthen" : "shorten",
                                metres_inches(before.length_m), metres_inches(after.length_m));
    return in;
}

}  // namespace

// --- the pieces ---------------------------------------------------------------------------------------------

BarSetting bar_for_c_change(double c_change, const FlindersBar& now, const CorrectorGeometry& geometry,
                            const BinnacleLimits& limits) {
    check_finite(c_change, "bar_c_change", "the bar's change of c");
    check_limits(limits);
    BarSetting b;
    try {
        b = bar_length_for(c_change, now, geometry);
    } catch (const DomainError& e) {
        throw DomainError(std::string("Flinders bar: ") + e.what());
    }
    if (limits.bar_max_length_m && b.length_m > *limits.bar_max_length_m)
        throw DomainError(fmt::format(
            "Flinders bar: the bar wanted is {} long, longer than the {} its holder takes: fit the bar closer to "
            "the compass, or a bar of more iron (a larger bar constant)",
            metres_inches(b.length_m), metres_inches(*limits.bar_max_length_m)));
    return b;
}

PoissonShip3D bare_ship_from_swing(const CorrectionRequest& r, const CorrectorGeometry& geometry) {
    check_request(r);
    PoissonShip3D s;
    s.horizontal = PoissonShip::from_coefficients(r.coefficients, r.lambda, r.field);
    // The vertical equation, as far as the swing's heeling data fix it (heel.hpp): μ = 1 + k + R/Z and
    // J = [(e − k)Z − R]/λH. Only these combinations enter J and μ; g and h (which the heeling magnet does
    // not correct) are unknown and left 0.
    if (r.vertical_force_ratio) {
        s.k = *r.vertical_force_ratio - 1.0;
    } else if (r.heeling_J) {
        s.R = s.horizontal.e * r.field.Z - *r.heeling_J * r.lambda * r.field.H;
    }
    const PoissonShip3D bare = minus(s, corrector_change(r.present, geometry));
    if (!(bare.horizontal.lambda() > 0.0))
        throw bad("lambda", fmt::format("λ = {} and the present spheres leave the ship without spheres a λ of {:.4f}: "
                                        "the two do not fit together",
                                        r.lambda, bare.horizontal.lambda()));
    return bare;
}

double D_with_spheres(const PoissonShip& ship, const Spheres& spheres, double kappa) {
    const PoissonChange c = sphere_change(spheres, kappa);
    const double a = ship.a + c.a, e = ship.e + c.e;
    const double lam = 1.0 + 0.5 * (a + e);
    if (!(lam > 0.0)) throw DomainError(fmt::format("the shielding factor λ = {:.6f} must be positive", lam));
    return (a - e) / (2.0 * lam);  // D = (a − e)/2λ, docs/model.md §2
}

double sphere_distance_for_D(const PoissonShip& ship, double radius, SpherePlacement placement, double kappa,
                             double target, double d_min, double d_max) {
    check_finite(radius, "radius_m", "the sphere radius");
    check_finite(target, "target_D", "the target D");
    check_finite(d_min, "d_min", "the closest distance");
    check_finite(d_max, "d_max", "the farthest distance");
    if (!(radius > 0.0)) throw bad("radius_m", "the sphere radius must be > 0 m");
    if (!(d_min > radius))
        throw bad("d_min", fmt::format("the closest distance {} m must exceed the radius {} m", d_min, radius));
    if (!(d_max > d_min)) throw bad("d_max", fmt::format("the farthest distance must exceed {} m", d_min));
    Spheres s;
    s.placement = placement;
    s.radius_m = radius;
    auto D_at = [&](double d) {
        s.distance_m = d;
        return D_with_spheres(ship, s, kappa);
    };
    const double near = D_at(d_min), far = D_at(d_max);
    const double f_near = near - target, f_far = far - target;
    if (f_near == 0.0) return d_min;
    if (f_far == 0.0) return d_max;
    if ((f_near > 0.0) == (f_far > 0.0)) {
        // Both ends on the same side. Moving the spheres in moves D from `far` toward `near`.
        if (std::fabs(f_near) < std::fabs(f_far))  // the target lies beyond the near end
            throw DomainError(fmt::format(
                "spheres of radius {} cm on the {} line at their closest ({}) give D = {}, short of the target {}: "
                "larger spheres are needed",
                format_number(100.0 * radius, 2), line_name(placement), cm(d_min), deg(near), deg(target)));
        throw DomainError(fmt::format(
            "spheres of radius {} cm on the {} line at their farthest ({}) already give D = {}, beyond the target "
            "{}: smaller spheres are needed",
            format_number(100.0 * radius, 2), line_name(placement), cm(d_max), deg(far), deg(target)));
    }
    // Bisection: f changes sign on [lo, hi]; D is monotonic in d there (docs/correctors.md §8).
    double lo = d_min, hi = d_max, f_lo = f_near;
    for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
        const double mid = 0.5 * (lo + hi);
        const double f_mid = D_at(mid) - target;
        if (f_mid == 0.0) return mid;
        if ((f_mid > 0.0) == (f_lo > 0.0)) {
            lo = mid;
            f_lo = f_mid;
        } else {
            hi = mid;
        }
    }
    return std::fabs(D_at(lo) - target) <= std::fabs(D_at(hi) - target) ? lo : hi;
}

Spheres spheres_for_D(const PoissonShip& ship, double target, const Spheres& present, double kappa,
                      const SphereLimits& limits) {
    check_finite(target, "target_D", "the target D");
    check_sphere_limits(limits);
    const double D_bare = D_with_spheres(ship, Spheres{}, kappa);
    if (std::fabs(D_bare - target) <= negligible_coefficient) return Spheres{};
    // Athwartship spheres lower D, fore-and-aft spheres raise it (docs/correctors.md §3).
    const SpherePlacement placement = D_bare > target ? SpherePlacement::athwartship : SpherePlacement::fore_and_aft;
    if (placement == SpherePlacement::fore_and_aft && !limits.fore_and_aft_allowed)
        throw DomainError(fmt::format(
            "without spheres D would be {} and the target is {}: D must be raised, which takes the spheres on the "
            "fore-and-aft line, and this binnacle has no fore-and-aft sphere brackets (allow them in the limits)",
            deg(D_bare), deg(target)));
    // The present spheres, on the line wanted, if they reach (already there: keep them exactly).
    if (present.radius_m > 0.0 && present.placement == placement &&
        std::fabs(D_with_spheres(ship, present, kappa) - target) <= negligible_coefficient)
        return present;
    std::vector<double> sizes;
    if (present.radius_m > 0.0) sizes.push_back(present.radius_m);
    std::vector<double> listed = limits.radii_m;
    std::sort(listed.begin(), listed.end(), std::greater<>());  // the largest first: the farthest placing
    for (double r : listed)
        if (std::find(sizes.begin(), sizes.end(), r) == sizes.end()) sizes.push_back(r);
    if (sizes.empty())
        throw bad("limits.spheres.radii_m", "no spheres are fitted and no sphere sizes are listed");
    std::vector<std::string> reasons;
    for (double r : sizes) {
        const double d_min = limits.min_clearance_m + r;
        if (!(d_min < limits.max_distance_m)) {
            reasons.push_back(fmt::format("radius {} cm does not fit between {} and {}", format_number(100.0 * r, 2),
                                          cm(limits.min_clearance_m), cm(limits.max_distance_m)));
            continue;
        }
        try {
            Spheres s;
            s.placement = placement;
            s.radius_m = r;
            s.distance_m = sphere_distance_for_D(ship, r, placement, kappa, target, d_min, limits.max_distance_m);
            if (r == present.radius_m) s.permanent_moment_Am2 = present.permanent_moment_Am2;  // the same spheres
            return s;
        } catch (const DomainError& e) {
            reasons.push_back(e.what());
        }
    }
    std::string all;
    for (std::size_t i = 0; i < reasons.size(); ++i) all += (i ? "; " : "") + reasons[i];
    throw DomainError(fmt::format("no sphere to hand brings D from {} (without spheres) to {}: {}", deg(D_bare),
                                  deg(target), all));
}

TrayChoice tray_for_field(double F, const MagnetTray& present, int present_sign, double moment,
                          const TrayLimits& limits, double factor) {
    check_finite(F, "field_nT", "the field wanted");
    check_tray_limits(limits, "limits");
    if (!(factor > 0.0) || !std::isfinite(factor)) throw bad("per_magnet_factor", "must be a positive number");
    TrayChoice out;
    out.red_end_sign = present_sign >= 0 ? +1 : -1;
    if (std::fabs(F) <= negligible_field_nT) {
        out.tray = MagnetTray{0, 0.0};
        out.field_nT = 0.0;
        return out;
    }
    check_finite(moment, "magnet_moment_Am2", "the magnet moment");
    if (!(moment > 0.0)) throw bad("magnet_moment_Am2", "magnets are needed, so the moment of one must be > 0 A·m²");
    const double A = std::fabs(F);
    out.red_end_sign = F < 0.0 ? +1 : -1;
    // n magnets at depth r give factor·n·m/r³ (docs/correctors.md §2, §5): the exact depth for n.
    auto depth_for = [&](int n) { return std::cbrt(factor * n * moment / A); };
    auto field_of = [&](int n, double r) { return n == 0 ? 0.0 : -out.red_end_sign * factor * n * moment / (r * r * r); };
    const double tol = 1e-12;
    auto in_range = [&](double r) {
        return r >= limits.min_depth_m * (1.0 - tol) && r <= limits.max_depth_m * (1.0 + tol);
    };
    auto clamp = [&](double r) { return std::clamp(r, limits.min_depth_m, limits.max_depth_m); };
    const int n0 = present.count;
    if (n0 >= 1 && n0 <= limits.max_count && in_range(depth_for(n0))) {
        out.tray = {n0, clamp(depth_for(n0))};
        out.field_nT = field_of(n0, out.tray.depth_m);
        return out;
    }
    int preferred = n0;
    if (n0 < 1) {
        const double mid = 0.5 * (limits.min_depth_m + limits.max_depth_m);
        preferred = static_cast<int>(std::lround(std::clamp(A * mid * mid * mid / (factor * moment), 1.0,
                                                            static_cast<double>(limits.max_count))));
    }
    int best = 0;
    for (int n = 1; n <= limits.max_count; ++n) {
        if (!in_range(depth_for(n))) continue;
        if (best == 0 || std::abs(n - preferred) < std::abs(best - preferred)) best = n;
    }
    if (best > 0) {
        out.tray = {best, clamp(depth_for(best))};
        out.field_nT = field_of(best, out.tray.depth_m);
        return out;
    }
    const double r_min = limits.min_depth_m;
    const double F_max = factor * limits.max_count * moment / (r_min * r_min * r_min);
    if (A > F_max * (1.0 + tol))
        throw DomainError(fmt::format("{} nT is wanted, but a full tray ({}) at its highest setting ({}) gives only "
                                      "{} nT",
                                      format_number(A, 0), magnets(limits.max_count), cm(r_min),
                                      format_number(F_max, 0)));
    // Whole magnets cannot give it within the depth limits (one magnet at the lowest setting is too strong, or
    // the range between two counts is missed): the least residual, an empty tray included.
    out.exact = false;
    out.tray = MagnetTray{0, 0.0};
    out.field_nT = 0.0;
    double best_residual = A;
    for (int n = 1; n <= limits.max_count; ++n) {
        const double r = clamp(depth_for(n));
        const double f = field_of(n, r);
        if (std::fabs(F - f) < best_residual) {
            best_residual = std::fabs(F - f);
            out.tray = {n, r};
            out.field_nT = f;
        }
    }
    if (best_residual <= negligible_field_nT) out.exact = true;
    return out;
}

std::vector<CorrectorState> corrector_states(const CorrectorSettings& s) {
    std::vector<CorrectorState> out;
    auto tray = [&](const char* kind, const MagnetTray& t, const std::string& red) {
        CorrectorState c;
        c.kind = kind;
        c.count = t.count;
        c.side = t.count > 0 ? "red " + red : std::string();
        c.position = t.count > 0 ? "depth " + cm(t.depth_m) : std::string("empty");
        out.push_back(c);
    };
    tray("B magnets", s.b_magnets.tray, s.b_magnets.red_ends == ForeAftRedEnds::forward ? "forward" : "aft");
    tray("C magnets", s.c_magnets.tray, s.c_magnets.red_ends == AthwartshipRedEnds::starboard ? "starboard" : "port");
    {
        CorrectorState c;
        c.kind = "D spheres";
        const bool fitted = s.spheres.radius_m > 0.0;
        c.count = fitted ? 2 : 0;
        c.side = fitted ? line_name(s.spheres.placement) : "";
        c.position = fitted ? fmt::format("radius {} at {}", format_number(100.0 * s.spheres.radius_m, 2) + " cm",
                                          cm(s.spheres.distance_m))
                            : std::string("none");
        out.push_back(c);
    }
    {
        CorrectorState c;
        c.kind = "Flinders bar";
        const bool fitted = s.bar.side != BarSide::none && s.bar.length_m > 0.0;
        c.side = fitted ? bar_side_name(s.bar.side) : "none";
        c.position = fitted ? "length " + metres_inches(s.bar.length_m) : std::string("none");
        out.push_back(c);
    }
    tray("heeling magnet", s.heeling_magnet.tray, s.heeling_magnet.red_ends == VerticalRedEnds::up ? "up" : "down");
    return out;
}

// --- the correction ----------------------------------------------------------------------------------------

CorrectionResult correct_from_swing(const CorrectionRequest& r, const CorrectorGeometry& geometry,
                                    const BinnacleLimits& limits, double table_step_deg, double limit_deg) {
    check_request(r);
    check_limits(limits);
    check_finite(table_step_deg, "table_step", "the table step");
    check_finite(limit_deg, "limit", "the deviation limit");
    if (!(limit_deg > 0.0)) throw bad("limit", "the deviation limit must be > 0°");
    const PoissonShip3D bare = bare_ship_from_swing(r, geometry);
    const EarthField& field = r.field;
    const bool heeling = r.vertical_force_ratio || r.heeling_J;

    CorrectionResult res;
    res.before = r.coefficients;
    res.lambda_before = r.lambda;
    if (heeling) res.J_before = heeling_coefficients(apply(bare, r.present, geometry), field).J;
    CorrectorSettings s1 = r.present;

    // 1. The spheres, for D. D depends on a and e alone, which nothing else here changes.
    if (r.correct_spheres) {
        const double D_now = D_with_spheres(bare.horizontal, r.present.spheres, geometry.sphere_kappa);
        if (std::fabs(D_now - r.target_D) > negligible_coefficient) {
            if (!limits.spheres)
                throw bad("limits.spheres", "D must be corrected, but the geometry gives no sphere limits");
            try {
                s1.spheres = spheres_for_D(bare.horizontal, r.target_D, r.present.spheres, geometry.sphere_kappa,
                                           *limits.spheres);
            } catch (const DomainError& e) {
                throw DomainError(std::string("D spheres: ") + e.what());
            }
        }
    }
    // 2. The Flinders bar, when asked: bar_length_for from the bar fitted now (correctors.hpp).
    if (r.bar_c_change) {
        const BarSetting b = bar_for_c_change(*r.bar_c_change, r.present.bar, geometry, limits);
        s1.bar = FlindersBar{b.side, b.length_m};
    } else if (r.bar) {
        s1.bar = *r.bar;
        if (s1.bar.length_m == 0.0) s1.bar.side = BarSide::none;
        if (limits.bar_max_length_m && s1.bar.length_m > *limits.bar_max_length_m)
            throw bad("bar_wanted.length_m", fmt::format("the bar wanted ({}) is longer than the {} its holder takes",
                                                         metres_inches(s1.bar.length_m),
                                                         metres_inches(*limits.bar_max_length_m)));
    }
    // 3. The heeling magnet: J = [(e − k)Z − R]/λH (heel.hpp) with the new spheres and bar; the magnet adds ΔR.
    if (heeling) {
        const PoissonShip3D mid = apply(bare, s1, geometry);
        const double lam1 = mid.horizontal.lambda();
        const double dR = heeling_magnet_for_J(mid, field) - r.target_J * lam1 * field.H;
        if (std::fabs(dR) > negligible_field_nT) {
            if (!limits.heeling_tray)
                throw bad("limits.heeling_tray", "J must be corrected, but the geometry gives no heeling-magnet limits");
            const double R0 = heeling_magnet_field(r.present.heeling_magnet, geometry.heeling_magnet_moment_Am2);
            const int sign0 = r.present.heeling_magnet.red_ends == VerticalRedEnds::up ? +1 : -1;
            TrayChoice c;
            try {
                c = tray_for_field(R0 + dR, r.present.heeling_magnet.tray, sign0, geometry.heeling_magnet_moment_Am2,
                                   *limits.heeling_tray, 200.0);
            } catch (const InputError& e) {
                throw e.field() == "magnet_moment_Am2" ? bad("geometry.heeling_magnet_moment_Am2", e.reason()) : e;
            } catch (const DomainError& e) {
                throw DomainError(std::string("heeling magnet: ") + e.what());
            }
            s1.heeling_magnet = {c.tray, c.red_end_sign > 0 ? VerticalRedEnds::up : VerticalRedEnds::down};
        }
    }
    // 4. The B and C magnets at the new λ: B = (P + cZ)/λ′H, so ΔP = λ′H·(B_target − B) (field_change_for).
    {
        const PoissonShip3D mid = apply(bare, s1, geometry);
        const Coefficients k = mid.horizontal.coefficients(field);
        const double lam1 = mid.horizontal.lambda();
        const double m = geometry.magnet_moment_Am2;
        auto solve = [&](const char* name, const char* limits_field, const std::optional<TrayLimits>& lim,
                         double now, double target, const MagnetTray& tray, int sign0, double F0) -> TrayChoice {
            TrayChoice keep;
            keep.tray = tray;
            keep.red_end_sign = sign0;
            keep.field_nT = F0;
            if (std::fabs(target - now) <= negligible_coefficient) return keep;
            if (!lim)
                throw bad(limits_field, fmt::format("{} must move, but the geometry gives no limits for its tray", name));
            try {
                return tray_for_field(F0 + field_change_for(target - now, lam1, field), tray, sign0, m, *lim, 100.0);
            } catch (const InputError& e) {
                throw e.field() == "magnet_moment_Am2" ? bad("geometry.magnet_moment_Am2", e.reason()) : e;
            } catch (const DomainError& e) {
                throw DomainError(fmt::format("{}: {} (to change {} by {})", name, e.what(), name[0] == 'B' ? "B" : "C",
                                              deg(target - now)));
            }
        };
        const TrayChoice b = solve("B magnets", "limits.b_tray", limits.b_tray, k.B, r.target_B, r.present.b_magnets.tray,
                                   r.present.b_magnets.red_ends == ForeAftRedEnds::forward ? +1 : -1,
                                   b_tray_field(r.present.b_magnets, m));
        const TrayChoice c = solve("C magnets", "limits.c_tray", limits.c_tray, k.C, r.target_C, r.present.c_magnets.tray,
                                   r.present.c_magnets.red_ends == AthwartshipRedEnds::starboard ? +1 : -1,
                                   c_tray_field(r.present.c_magnets, m));
        s1.b_magnets = {b.tray, b.red_end_sign > 0 ? ForeAftRedEnds::forward : ForeAftRedEnds::aft};
        s1.c_magnets = {c.tray, c.red_end_sign > 0 ? AthwartshipRedEnds::starboard : AthwartshipRedEnds::port};
    }

    // 5. The corrected ship, exact.
    const PoissonShip3D after = apply(bare, s1, geometry);
    res.settings = s1;
    res.after = after.horizontal.coefficients(field);
    res.lambda_after = after.horizontal.lambda();
    res.target_vertical_force_ratio = target_vertical_force_ratio(res.lambda_after, res.after.D);
    if (heeling) {
        res.J_after = heeling_coefficients(after, field).J;
        if (std::fabs(field.Z) >= 0.01 * field.H) res.vertical_force_ratio_after = mean_vertical_force_ratio(after, field);
    }
    auto missed = [&](const char* what, double got, double want, const char* why) {
        if (std::fabs(got - want) > 1e-9)
            res.warnings.push_back(fmt::format("{} will be {} instead of the target {}: {}", what, deg(got, 3),
                                               deg(want, 3), why));
    };
    const char* whole = "whole magnets within the tray's depth limits cannot give the change exactly";
    missed("B", res.after.B, r.target_B, whole);
    missed("C", res.after.C, r.target_C, whole);
    if (r.correct_spheres) missed("D", res.after.D, r.target_D, "the spheres could not reach it");
    if (res.J_after && std::fabs(*res.J_after - r.target_J) > 1e-9)
        res.warnings.push_back(fmt::format("J will be {} instead of the target {}: {}", format_number(*res.J_after, 4, true),
                                           format_number(r.target_J, 4, true),
                                           "whole heeling magnets within the tube's limits cannot give it exactly"));

    res.instructions.push_back(sphere_instruction(r.present.spheres, s1.spheres, r.correct_spheres));
    res.instructions.push_back(bar_instruction(r.present.bar, s1.bar));
    res.instructions.push_back(tray_instruction(
        "heeling magnet", r.present.heeling_magnet.tray,
        r.present.heeling_magnet.red_ends == VerticalRedEnds::up ? "up" : "down", s1.heeling_magnet.tray,
        s1.heeling_magnet.red_ends == VerticalRedEnds::up ? "up" : "down", "heeling-magnet bucket"));
    res.instructions.push_back(tray_instruction(
        "B magnets", r.present.b_magnets.tray, r.present.b_magnets.red_ends == ForeAftRedEnds::forward ? "forward" : "aft",
        s1.b_magnets.tray, s1.b_magnets.red_ends == ForeAftRedEnds::forward ? "forward" : "aft", "fore-and-aft tray"));
    res.instructions.push_back(tray_instruction(
        "C magnets", r.present.c_magnets.tray,
        r.present.c_magnets.red_ends == AthwartshipRedEnds::starboard ? "starboard" : "port", s1.c_magnets.tray,
        s1.c_magnets.red_ends == AthwartshipRedEnds::starboard ? "starboard" : "port", "athwartship tray"));

    try {
        res.table = deviation_table(res.after, table_step_deg);
        res.largest = largest_deviation(res.after, limit_deg);
    } catch (const DomainError& e) {
        throw DomainError(std::string("after the correction the compass could not show every course: ") + e.what());
    }
    return res;
}

FlindersBar wanted_bar(double length_m, std::optional<BarSide> side, const FlindersBar& present) {
    FlindersBar b;
    b.length_m = length_m;
    b.side = side ? *side : present.side != BarSide::none ? present.side : BarSide::forward;
    if (length_m == 0.0) b.side = BarSide::none;
    return b;
}

}  // namespace binnacle
