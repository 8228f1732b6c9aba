// Heel, trim, the vertical force and the heeling magnet (docs/heel.md): the exact rotations and Poisson's
// three equations, and the closed-form derivatives and classical coefficients checked against them.
#include "binnacle/ship/heel.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"

namespace binnacle {

namespace {

constexpr double max_heel_deg = 60.0;
constexpr double max_trim_deg = 30.0;

void check_ship_and_field(const PoissonShip3D& s, const EarthField& fd) {
    const PoissonShip& p = s.horizontal;
    const std::array<double, 12> v{p.a, p.b, p.c, p.d, p.e, p.f, p.P, p.Q, s.g, s.h, s.k, s.R};
    for (double x : v)
        if (!std::isfinite(x)) throw InputError("the ship's Poisson parameters must be finite numbers");
    if (!std::isfinite(fd.H) || !(fd.H > 0.0))
        throw InputError("the Earth's horizontal intensity H must be a positive number of nT");
    if (!std::isfinite(fd.Z)) throw InputError("the Earth's vertical intensity Z must be a finite number of nT");
}

void check_course(double theta) {
    if (!std::isfinite(theta)) throw InputError("the magnetic course must be a finite angle");
}

void check_attitude(const ShipAttitude& a) {
    if (!std::isfinite(a.heel_deg)) throw InputError("the heel must be a finite number of degrees");
    if (!std::isfinite(a.trim_deg)) throw InputError("the trim must be a finite number of degrees");
    if (std::fabs(a.heel_deg) > max_heel_deg)
        throw InputError(fmt::format("a heel of {}° is beyond ±{}°: the ship is on her beam ends, and the "
                                     "compass gimbals would have hit their stops long before",
                                     a.heel_deg, max_heel_deg));
    if (std::fabs(a.trim_deg) > max_trim_deg)
        throw InputError(fmt::format("a trim of {}° is beyond ±{}°", a.trim_deg, max_trim_deg));
}

struct Vec3 {
    double x = 0, y = 0, z = 0;
};

// The field at the compass in the level heading frame (x: the keel's horizontal projection, y: level
// starboard, z: down), nT. Ship axes in that frame are the columns of R = R_trim(t) · R_heel(i),
//   R_heel = [[1, 0, 0], [0, cos i, −sin i], [0, sin i, cos i]],
//   R_trim = [[cos t, 0, −sin t], [0, 1, 0], [sin t, 0, cos t]]     (bow down: the ship's x tilts to +z).
// Earth's field in the ship's frame v_s = Rᵀ v_h; Poisson: F_s = (I + M) v_s + (P, Q, R); F_h = R F_s.
Vec3 level_field(const PoissonShip3D& s, const EarthField& fd, double theta, double heel, double trim) {
    const PoissonShip& p = s.horizontal;
    const double ci = std::cos(heel), si = std::sin(heel), ct = std::cos(trim), st = std::sin(trim);
    const Vec3 vh{fd.H * std::cos(theta), -fd.H * std::sin(theta), fd.Z};
    // R_trimᵀ
    const Vec3 u{ct * vh.x + st * vh.z, vh.y, -st * vh.x + ct * vh.z};
    // R_heelᵀ
    const Vec3 vs{u.x, ci * u.y + si * u.z, -si * u.y + ci * u.z};
    const Vec3 fs{(1.0 + p.a) * vs.x + p.b * vs.y + p.c * vs.z + p.P,
                  p.d * vs.x + (1.0 + p.e) * vs.y + p.f * vs.z + p.Q,
                  s.g * vs.x + s.h * vs.y + (1.0 + s.k) * vs.z + s.R};
    // R_heel
    const Vec3 w{fs.x, ci * fs.y - si * fs.z, si * fs.y + ci * fs.z};
    // R_trim
    return {ct * w.x - st * w.z, w.y, st * w.x + ct * w.z};
}

// The upright field and its derivatives with respect to heel (′, ″) and trim (d/dt), at zero attitude.
struct UprightJet {
    double Fx = 0, Fy = 0;      // horizontal field at the compass, nT (level frame = ship frame upright)
    double Fx1 = 0, Fy1 = 0;    // ∂/∂i
    double Fx2 = 0, Fy2 = 0;    // ∂²/∂i²
    double FxT = 0, FyT = 0;    // ∂/∂t
};

UprightJet upright_jet(const PoissonShip3D& s, const EarthField& fd, double theta) {
    const PoissonShip& p = s.horizontal;
    const double X = fd.H * std::cos(theta), Y = -fd.H * std::sin(theta), Z = fd.Z;
    const double Gy = p.d * X + (1.0 + p.e) * Y + p.f * Z + p.Q;
    const double Gz = s.g * X + s.h * Y + (1.0 + s.k) * Z + s.R;
    UprightJet j;
    j.Fx = (1.0 + p.a) * X + p.b * Y + p.c * Z + p.P;
    j.Fy = Gy;
    // Heel: the ship-frame Earth components obey dY/di = Z_s, dZ_s/di = −Y (docs/heel.md §3).
    j.Fx1 = p.b * Z - p.c * Y;
    j.Fx2 = -p.b * Y - p.c * Z;
    const double Gy1 = (1.0 + p.e) * Z - p.f * Y, Gy2 = -(1.0 + p.e) * Y - p.f * Z;
    const double Gz1 = s.h * Z - (1.0 + s.k) * Y;
    j.Fy1 = Gy1 - Gz;            // F_y = G_y cos i − G_z sin i
    j.Fy2 = Gy2 - Gy - 2.0 * Gz1;
    // Trim: dX/dt = Z, dZ_s/dt = −X; F_x = X' cos t − Z' sin t, F_y = Y' (docs/heel.md §6).
    j.FxT = (1.0 + p.a) * Z - p.c * X - Gz;
    j.FyT = p.d * Z - p.f * X;
    return j;
}

}  // namespace

HeeledHeading on_magnetic_course(const PoissonShip3D& s, const EarthField& fd, double theta,
                                 const ShipAttitude& att) {
    check_ship_and_field(s, fd);
    check_course(theta);
    check_attitude(att);
    const Vec3 F = level_field(s, fd, theta, deg_to_rad(att.heel_deg), deg_to_rad(att.trim_deg));
    const double hk = std::hypot(F.x, F.y);
    if (hk == 0.0) throw DomainError("no horizontal field at the compass on this heading and attitude");
    HeeledHeading out;
    const double psi = std::atan2(F.y, F.x);  // the card's north seen from the lubber line is −KK
    out.magnetic_course_rad = deg_to_rad(wrap_360(rad_to_deg(theta)));
    out.compass_course_rad = deg_to_rad(wrap_360(rad_to_deg(-psi)));
    out.deviation_rad = wrap_pi(theta + psi);
    out.hk_ratio = hk / fd.H;
    out.vertical_force = F.z;
    return out;
}

double heeling_error(const PoissonShip3D& s, const EarthField& fd, double theta, const ShipAttitude& att) {
    const HeeledHeading heeled = on_magnetic_course(s, fd, theta, att);
    const HeeledHeading upright = on_magnetic_course(s, fd, theta, ShipAttitude{});
    return wrap_pi(heeled.deviation_rad - upright.deviation_rad);
}

double vertical_force_upright(const PoissonShip3D& s, const EarthField& fd, double theta) {
    check_ship_and_field(s, fd);
    check_course(theta);
    return s.g * fd.H * std::cos(theta) - s.h * fd.H * std::sin(theta) + (1.0 + s.k) * fd.Z + s.R;
}

double vertical_force_ratio(const PoissonShip3D& s, const EarthField& fd, double theta) {
    const double zp = vertical_force_upright(s, fd, theta);
    if (fd.Z == 0.0)
        throw DomainError("on the magnetic equator (Z = 0) there is no shore vertical force to compare with");
    return zp / fd.Z;
}

double mean_vertical_force_ratio(const PoissonShip3D& s, const EarthField& fd) {
    check_ship_and_field(s, fd);
    if (fd.Z == 0.0)
        throw DomainError("on the magnetic equator (Z = 0) there is no shore vertical force to compare with");
    return 1.0 + s.k + s.R / fd.Z;
}

AttitudeDerivatives attitude_derivatives(const PoissonShip3D& s, const EarthField& fd, double theta) {
    check_ship_and_field(s, fd);
    check_course(theta);
    const UprightJet j = upright_jet(s, fd, theta);
    const double rho2 = j.Fx * j.Fx + j.Fy * j.Fy;
    if (rho2 == 0.0) throw DomainError("no horizontal field at the compass on this heading");
    // ψ = atan2(F_y, F_x), δ = θ + ψ.
    const double cross1 = j.Fx * j.Fy1 - j.Fy * j.Fx1, dot1 = j.Fx * j.Fx1 + j.Fy * j.Fy1;
    const double cross2 = j.Fx * j.Fy2 - j.Fy * j.Fx2;
    AttitudeDerivatives d;
    d.heel = cross1 / rho2;
    d.heel_field_second = cross2 / rho2;
    d.heel_second = cross2 / rho2 - 2.0 * cross1 * dot1 / (rho2 * rho2);
    d.trim = (j.Fx * j.FyT - j.Fy * j.FxT) / rho2;
    return d;
}

HeelingCoefficients heeling_coefficients(const PoissonShip3D& s, const EarthField& fd) {
    check_ship_and_field(s, fd);
    const PoissonShip& p = s.horizontal;
    const double l = p.lambda();
    if (!(l > 0.0)) throw DomainError(fmt::format("the shielding factor λ = {:.6f} must be positive", l));
    const double lh = l * fd.H;
    HeelingCoefficients j;
    j.J = ((p.e - s.k) * fd.Z - s.R) / lh;
    j.J_sin = p.b * fd.Z / lh;
    j.J0 = (p.c - s.g) / (2.0 * l);
    j.J_cos2 = -(p.c + s.g) / (2.0 * l);
    j.J_sin2 = (p.f + s.h) / (2.0 * l);
    j.J_trim = ((p.a - s.k) * fd.Z - s.R) / lh;
    return j;
}

double heeling_error_classical(const HeelingCoefficients& j, double kk, double heel_deg) {
    if (!std::isfinite(kk) || !std::isfinite(heel_deg))
        throw InputError("the compass course and the heel must be finite numbers");
    return deg_to_rad(heel_deg) * (j.J0 + j.J * std::cos(kk) + j.J_sin * std::sin(kk) +
                                   j.J_cos2 * std::cos(2.0 * kk) + j.J_sin2 * std::sin(2.0 * kk));
}

double target_vertical_force_ratio(const PoissonShip& p) noexcept { return 1.0 + p.e; }

double target_vertical_force_ratio(double lambda, double D) noexcept { return lambda * (1.0 - D); }

PoissonShip3D with_heeling_magnet(const PoissonShip3D& s, double delta_R) {
    if (!std::isfinite(delta_R)) throw InputError("the heeling magnet's field ΔR must be a finite number of nT");
    PoissonShip3D out = s;
    out.R += delta_R;
    return out;
}

double heeling_magnet_for_J(const PoissonShip3D& s, const EarthField& fd) {
    check_ship_and_field(s, fd);
    return (s.horizontal.e - s.k) * fd.Z - s.R;
}

double heeling_magnet_for_course(const PoissonShip3D& s, const EarthField& fd, double theta) {
    check_ship_and_field(s, fd);
    check_course(theta);
    const UprightJet j = upright_jet(s, fd, theta);
    const double rho = std::hypot(j.Fx, j.Fy);
    if (!(std::fabs(j.Fx) >= 0.1 * rho))
        throw DomainError("on this heading the horizontal field is nearly athwartships: a vertical magnet "
                          "hardly changes the heeling error here (adjust on a north or south heading)");
    // ∂δ/∂i = (Fx·Fy′ − Fy·Fx′)/ρ², and Fy′ contains −R: adding ΔR changes the numerator by −Fx·ΔR.
    return (j.Fx * j.Fy1 - j.Fy * j.Fx1) / j.Fx;
}

double heeling_magnet_for_vfi(const PoissonShip3D& s, const EarthField& fd, double theta, double target_ratio) {
    if (!std::isfinite(target_ratio) || !(target_ratio > 0.0))
        throw InputError("the target vertical force ratio must be a positive number");
    return target_ratio * fd.Z - vertical_force_upright(s, fd, theta);
}

RollingResult rolling_heeling_error(const PoissonShip3D& s, const EarthField& fd, double theta,
                                    double roll_amplitude_deg, int samples, double trim_deg) {
    check_ship_and_field(s, fd);
    check_course(theta);
    check_attitude(ShipAttitude{roll_amplitude_deg, trim_deg});
    if (samples < 8) throw InputError("a roll period needs at least 8 samples");
    const double trim = deg_to_rad(trim_deg), i0 = deg_to_rad(roll_amplitude_deg);
    const Vec3 F0 = level_field(s, fd, theta, 0.0, trim);
    if (std::hypot(F0.x, F0.y) == 0.0) throw DomainError("no horizontal field at the compass on this heading");
    const double psi0 = std::atan2(F0.y, F0.x);
    double sum = 0, lo = 0, hi = 0, sx = 0, sy = 0;
    for (int n = 0; n < samples; ++n) {
        const double heel = i0 * std::sin(2.0 * pi * n / samples);
        const Vec3 F = level_field(s, fd, theta, heel, trim);
        if (std::hypot(F.x, F.y) == 0.0) throw DomainError("no horizontal field at the compass during the roll");
        const double err = wrap_pi(std::atan2(F.y, F.x) - psi0);
        sum += err;
        lo = std::min(lo, err);
        hi = std::max(hi, err);
        sx += F.x;
        sy += F.y;
    }
    RollingResult r;
    r.mean_error_rad = sum / samples;
    r.amplitude_rad = 0.5 * (hi - lo);
    r.mean_field_error_rad = wrap_pi(std::atan2(sy, sx) - psi0);
    const AttitudeDerivatives d = attitude_derivatives(s, fd, theta);
    r.predicted_mean_rad = 0.25 * d.heel_second * i0 * i0;
    r.predicted_amplitude_rad = std::fabs(d.heel) * std::fabs(i0);
    r.predicted_mean_field_rad = 0.25 * d.heel_field_second * i0 * i0;
    return r;
}

}  // namespace binnacle
