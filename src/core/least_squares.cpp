#include "least_squares.hpp"

#include <cmath>
#include <vector>

#include "binnacle/core/model.hpp"

namespace binnacle::detail {

Equation1System equation1_system(std::span<const double> kk, std::span<const double> dev,
                                 std::span<const double> slope) {
    const auto n = static_cast<Eigen::Index>(kk.size());
    Equation1System s{Eigen::MatrixXd(n, 5), Eigen::VectorXd(n)};
    for (Eigen::Index i = 0; i < n; ++i) {
        const auto ui = static_cast<std::size_t>(i);
        const Equation1Row row = equation1_row(kk[ui], dev[ui]);
        const double w = slope.empty() ? 1.0 : 1.0 / slope[ui];
        for (Eigen::Index j = 0; j < 5; ++j) s.design(i, j) = w * row.a[static_cast<std::size_t>(j)];
        s.rhs(i) = w * row.rhs;
    }
    return s;
}

Coefficients solve_equation1(const Equation1System& sys) {
    Eigen::Matrix<double, 5, 1> x = sys.design.colPivHouseholderQr().solve(sys.rhs);
    return as_coefficients(x);
}

Coefficients fit_equation1(std::span<const double> kk, std::span<const double> dev,
                           std::span<const double> relative_sd) {
    Coefficients first = solve_equation1(equation1_system(kk, dev));
    std::vector<double> slope(kk.size());
    for (std::size_t i = 0; i < kk.size(); ++i)
        slope[i] = equation1_slope(first, kk[i], dev[i]) * (relative_sd.empty() ? 1.0 : relative_sd[i]);
    return solve_equation1(equation1_system(kk, dev, slope));
}

}  // namespace binnacle::detail
