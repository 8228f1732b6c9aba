// binnacle/core/conversion.hpp -- compass ↔ magnetic ↔ true, exactly on the deviation curve.
//
//   magnetic = compass + deviation(compass)      (eq. (1), closed form)
//   compass  = magnetic − deviation(magnetic)    (the compass course to steer; closed form on θ)
//   true     = magnetic + variation;   compass error = deviation + variation.
#pragma once

#include "binnacle/core/angle.hpp"
#include "binnacle/core/coefficients.hpp"

namespace binnacle {

struct CourseSet {
    Course compass;
    Deviation deviation;
    Course magnetic;
    Variation variation;
    Course true_course;
    Correction compass_error;  ///< deviation + variation: true = compass + compass error
};

CourseSet from_compass_course(const Coefficients& c, Course compass, Variation variation = {});
CourseSet from_magnetic_course(const Coefficients& c, Course magnetic, Variation variation = {});
CourseSet from_true_course(const Coefficients& c, Course true_course, Variation variation = {});

}  // namespace binnacle
