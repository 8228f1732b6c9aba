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
        const double k = kk[ui], d = dev[ui], t = 2.0 * k + d;
        const double w = slope.empty() ? 1.0 : 1.0 / slope[ui];
        s.design(i, 0) = w * std::cos(d);
        s.design(i, 1) = w * std::sin(k);
        s.design(i, 2) = w * std::cos(k);
        s.design(i, 3) = w * std::sin(t);
        s.design(i, 4) = w * std::cos(t);
        s.rhs(i) = w * std::sin(d);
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
