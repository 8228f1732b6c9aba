// Internal: the exact linear least squares of eq. (1), shared by the swing analysis and the coefficient
// conversion. Not part of the public API.
#pragma once

#include <span>

#include <Eigen/Dense>

#include "binnacle/core/coefficients.hpp"

namespace binnacle::detail {

/// Design matrix of eq. (1) with δ observed: the rows of equation1_row (model.hpp), [cos δ, sin KK, cos KK,
/// sin(2KK+δ), cos(2KK+δ)], right-hand side sin δ, each row divided by `slope[i]` when given (weights that
/// turn the misfit of eq. (1) into radians of δ).
struct Equation1System {
    Eigen::MatrixXd design;
    Eigen::VectorXd rhs;
};
Equation1System equation1_system(std::span<const double> kk_rad, std::span<const double> dev_rad,
                                 std::span<const double> slope = {});

/// Solves the (weighted) system by column-pivoted Householder QR.
Coefficients solve_equation1(const Equation1System& sys);

/// Unweighted pass, then one pass weighted by 1/slope evaluated with the first solution: the estimate
/// whose residuals are radians of deviation. With `relative_sd` (one per observation, > 0) the second
/// pass also divides each row by it: observations of different standard errors weighted by 1/m².
Coefficients fit_equation1(std::span<const double> kk_rad, std::span<const double> dev_rad,
                           std::span<const double> relative_sd = {});

inline Eigen::Matrix<double, 5, 1> as_vector(const Coefficients& c) { return {c.A, c.B, c.C, c.D, c.E}; }
inline Coefficients as_coefficients(const Eigen::Matrix<double, 5, 1>& v) { return {v(0), v(1), v(2), v(3), v(4)}; }

}  // namespace binnacle::detail
