// binnacle/single_course/directive_force.hpp -- H_k/H as adjusters actually get it, with its uncertainty.
//
// The single-course method needs the ratio of the horizontal directive force at the compass, H_k, to the
// Earth's horizontal intensity H ashore, and (for eq. (16) of the seed) the relative standard errors of
// H_k and of H separately. Four ways to get it:
//   (a) the ratio itself;
//   (b) deflector readings ashore and aboard: a deflector's scale (Colong's, Kelvin's) reads in proportion
//       to the horizontal force, so H_k/H = L_aboard / L_ashore;
//   (c) periods of oscillation of the card ashore and aboard: a magnet of moment m and moment of inertia I
//       swings with T = 2π√(I/(mH)), so H ∝ 1/T² and H_k/H = (T_ashore/T_aboard)²;
//   (d) absolute intensities from a magnetometer, H_k aboard and H ashore, nT (H ashore may come from the
//       geomagnetic model: pass its value and its uncertainty).
// With several readings of one kind the mean is used and its standard error is the larger of the scatter
// (s/√n, when n ≥ 2) and the stated reading error over √n.
#pragma once

#include <span>
#include <string>

namespace binnacle {

struct DirectiveForceRatio {
    double ratio = 1;     ///< H_k/H, dimensionless
    double m_hk_rel = 0;  ///< relative standard error of H_k (the aboard measurement)
    double m_h_rel = 0;   ///< relative standard error of H (the ashore measurement)
    std::string method;   ///< "ratio", "deflector", "periods", "magnetometer"
    std::string detail;   ///< the inputs in words, for reports and the record

    /// Relative standard error of the ratio itself: √(m_hk² + m_h²).
    double m_ratio_rel() const;
};

/// (a) The ratio, with the relative standard error of H_k (and of H, if known separately).
DirectiveForceRatio ratio_from_value(double ratio, double m_hk_rel = 0, double m_h_rel = 0);

/// (b) Deflector readings (scale units, proportional to force); `m_reading` is the standard error of one
/// reading in the same units.
DirectiveForceRatio ratio_from_deflector(std::span<const double> ashore, std::span<const double> aboard,
                                         double m_reading = 0);

/// (c) Periods of oscillation in seconds (each one the time of a counted number of swings divided by that
/// number); `m_period_s` is the standard error of one period.
DirectiveForceRatio ratio_from_periods(std::span<const double> ashore_s, std::span<const double> aboard_s,
                                       double m_period_s = 0);

/// (d) Horizontal intensities in nT: H_k aboard (magnetometer at the compass position) and H ashore (a
/// magnetometer ashore or the geomagnetic model), with their standard errors in nT.
DirectiveForceRatio ratio_from_intensities(double hk_nT, double h_nT, double m_hk_nT = 0, double m_h_nT = 0);

}  // namespace binnacle
