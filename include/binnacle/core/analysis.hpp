// binnacle/core/analysis.hpp -- swing analysis: A..E, λ, residuals, standard errors (docs/model.md §6-§7).
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "binnacle/core/coefficients.hpp"
#include "binnacle/core/observation.hpp"

namespace binnacle {

struct AnalysisOptions {
    /// Observations whose externally studentized residual exceeds this are flagged (default 3σ).
    double flag_sigma = 3.0;
    /// Compass courses closer than this (degrees) count as one heading when counting distinct headings.
    double distinct_tolerance_deg = 0.5;
    /// Tolerance (degrees) for recognising the 8 cardinal and intercardinal courses of the classical formulas.
    double classical_tolerance_deg = 0.5;
};

/// One observation against the fitted exact curve.
struct Residual {
    double compass_course_deg = 0;
    double observed_deg = 0;   ///< δ observed
    double fitted_deg = 0;     ///< δ of the fitted exact model on this compass course
    double residual_deg = 0;   ///< observed − fitted
    double leverage = 0;       ///< diagonal of the hat matrix, [0, 1]
    /// Externally studentized residual r / (σ₍ᵢ₎ √(1 − leverage)), σ₍ᵢ₎ the scatter without this
    /// observation; absent when fewer than 7 observations leave no such σ.
    std::optional<double> studentized;
    bool flagged = false;      ///< |studentized| > AnalysisOptions::flag_sigma
    long line = 0;
};

/// λ from the observed H_k/H.
struct LambdaEstimate {
    double lambda = 1;                  ///< exact least squares: H_k/H = λ·(eq. (4)) over the observations
    std::optional<double> std_error;    ///< of λ, from the scatter about that fit (≥ 2 ratios)
    double lambda_mean = 1;             ///< the seed's ΣH_k/(nH): the plain mean of the ratios
    bool mean_is_eight_course = false;  ///< true when the ratios are exactly on the 8 cardinal/intercardinal courses
    int count = 0;                      ///< number of ratios used
    double hk_rms = 0;                  ///< RMS of H_k/H − λ·(eq. (4)), dimensionless
};

/// The classical (approximate, degree) coefficients from 8 or 4 equally spaced compass courses.
struct ClassicalCoefficients {
    CoefficientsDeg coefficients;  ///< degrees; D is 0 (unknown) for the 4-course variant
    bool eight_course = true;      ///< false: cardinal courses only, D not determined
};

struct SwingAnalysis {
    Coefficients coefficients;                 ///< exact, dimensionless
    std::optional<Coefficients> std_errors;    ///< of the exact coefficients, dimensionless (n > 5)
    std::vector<Residual> residuals;           ///< in input order
    double residual_rms_deg = 0;               ///< √(Σr²/n)
    std::optional<double> sigma_deg;           ///< √(Σr²/(n − 5)), the scatter of one observation (n > 5)
    int observations = 0;
    int distinct_headings = 0;
    std::optional<LambdaEstimate> lambda;      ///< when H_k/H was observed
    std::optional<ClassicalCoefficients> classical;      ///< when the 8 courses are present
    std::optional<ClassicalCoefficients> classical_four; ///< when the 4 cardinal courses are present
    SeedConstants seed;                        ///< M, N, U, V from the exact A, D, E
    /// True when every observation stated its standard error (m_deviation) and the fit weighted each by
    /// 1/m²; sigma_deg is then the scatter of an observation of standard error m_deviation_mean_deg
    /// (√(n/Σm⁻²)), and the standard errors scale with the scatter actually found (a posteriori).
    bool weighted_by_m_deviation = false;
    double m_deviation_mean_deg = 0;
    std::vector<std::string> warnings;
};

/// Analyses a swing. Least squares of the exact model: eq. (1) is linear in A..E once δ is observed, so
/// the fit is linear (a first unweighted pass, then rows weighted by 1/∂eq.(1)/∂δ so that the residuals are
/// radians of δ, and by 1/mᵢ when every observation states its standard error mᵢ). Standard errors from
/// σ²(WᵀW)⁻¹ with σ² = Σ(wᵢrᵢ)²/(n − 5).
/// Throws InputError for a set that cannot determine five coefficients: fewer than 5 distinct headings,
/// or all headings within one half circle.
SwingAnalysis analyze_swing(std::span<const Observation> observations, const AnalysisOptions& options = {});

}  // namespace binnacle
