// binnacle/simulation/simulated_adjuster.hpp -- an adjuster at work on a simulated ship: the referee of Airy's method
// (adjustment.hpp), the teaching mode of `binnacle adjust --simulate`, and the source of docs/adjustment.md's
// transcript.
//
// The ship is a bare PoissonShip3D (heel.hpp) in the Earth's field; the correctors are physics
// (correctors.hpp): the B and C magnets as the fields ΔP, ΔQ of their trays (nT, any value a tray can
// give), the quadrantal spheres as a pair of soft-iron spheres of a fixed radius at a distance d with their
// mutual induction (sphere_change: they move a, e and k, so λ, D and the vertical force together), the
// heeling magnet as ΔR (nT). The adjuster reads δ with a random error, and brings the card to the reading
// he is told with another; he moves one corrector at a time, continuously, until the simulated compass
// shows it.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "binnacle/ship/adjustment.hpp"
#include "binnacle/ship/correctors.hpp"
#include "binnacle/ship/heel.hpp"

namespace binnacle {

struct SimulatedAdjusterOptions {
    double reading_sd_deg = 0.2;  ///< error of the δ he sees (heading reference and card), degrees, ≥ 0
    double setting_sd_deg = 0.1;  ///< error of bringing the card to a reading, degrees, ≥ 0
    double vfi_sd = 0.005;        ///< error of the vertical force instrument's ratio, ≥ 0
    double sphere_radius_m = 0.0889;  ///< the spheres' radius, m (7-inch spheres), > 0
    double sphere_kappa = 1.0;        ///< κ of the sphere iron, (0, 1]
    double sphere_min_distance_m = 0.15;  ///< the closest the brackets allow, m, > radius
    std::uint64_t seed = 1;
};

/// The simulated ship at the compass, with the correctors as they are now.
class SimulatedAdjuster {
public:
    /// Throws InputError for bad options or field.
    SimulatedAdjuster(PoissonShip3D bare_ship, EarthField field, SimulatedAdjusterOptions options = {});

    /// The ship steadied on the magnetic heading `p`: the reading he enters ("N 356.4", as a compass reading).
    AdjustReading read(CardinalPoint p);
    /// The vertical force instrument read on magnetic heading `p` (balanced ashore): "vfi 1.123".
    AdjustReading read_vfi(CardinalPoint p = CardinalPoint::N);
    /// Does what the instruction says: moves its corrector until the simulated compass reads
    /// bring_compass_to_deg (or the instrument reads vfi_target_ratio), with the setting error. A check
    /// moves nothing. Throws DomainError when the corrector cannot reach it (spheres at their stops).
    void carry_out(const AdjustInstruction& instruction);

    /// A change of hand or of conditions (a first round hurried while the ship yawed, a second done with
    /// care): the reading and setting errors from now on, degrees, ≥ 0. Throws InputError otherwise.
    void set_errors(double reading_sd_deg, double setting_sd_deg);

    /// The ship with the correctors as they are now.
    PoissonShip3D ship() const;
    const EarthField& field() const noexcept { return field_; }
    /// The true exact coefficients of the corrected ship.
    Coefficients coefficients() const;
    double delta_P_nT() const noexcept { return dP_; }
    double delta_Q_nT() const noexcept { return dQ_; }
    double delta_R_nT() const noexcept { return dR_; }
    const Spheres& spheres() const noexcept { return spheres_; }

private:
    double true_deviation_deg(CardinalPoint p) const;
    PoissonShip3D bare_;
    EarthField field_;
    SimulatedAdjusterOptions opt_;
    std::mt19937_64 rng_;
    double dP_ = 0, dQ_ = 0, dR_ = 0;
    Spheres spheres_{};
    double sphere_u_ = 0;  ///< signed: > 0 athwartship, < 0 fore-and-aft, 0 none
};

/// A whole simulated adjustment: the session run on `plan` (headings; the vfi reading after the last
/// heading when `with_vfi`), each instruction carried out by the adjuster.
struct SimulatedAdjustment {
    std::vector<AdjustInstruction> steps;
    AdjustReport report;
    Coefficients true_before, true_after;  ///< the simulated ship's exact coefficients
    double true_J_before = 0, true_J_after = 0;  ///< the heeling coefficient J (heel.hpp), dimensionless
    PoissonShip3D corrected;
};
SimulatedAdjustment simulate_adjustment(const PoissonShip3D& bare_ship, const EarthField& field,
                                        const AdjustOptions& session_options, const std::vector<CardinalPoint>& plan,
                                        const SimulatedAdjusterOptions& adjuster_options, bool with_vfi);

}  // namespace binnacle
