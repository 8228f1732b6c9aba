// The deviation on compass course 090° of a compass with B = 1° only (exact coefficient B = π/180). On the
// magnetic course θ the exact model is h·e^{iδ} = 1 + B·e^{iθ}; on compass course 090°, θ = 90° + δ, which
// gives sin δ = B: δ = asin(π/180) = 1.00005°.
#include <cstdio>
#include "binnacle/core/coefficients.hpp"
#include "binnacle/core/model.hpp"
int main() {
    const binnacle::Coefficients c = binnacle::from_degrees({0, 1, 0, 0, 0});
    std::printf("%.5f\n", binnacle::deviation_on_compass_course(c, 90 * 3.14159265358979323846 / 180) * 180 / 3.14159265358979323846);
}
