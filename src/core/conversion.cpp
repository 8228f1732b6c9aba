#include "binnacle/core/conversion.hpp"

#include "binnacle/core/model.hpp"

namespace binnacle {

namespace {
CourseSet complete(Course compass, Deviation dev, Variation var) {
    CourseSet s;
    s.compass = compass;
    s.deviation = dev;
    s.magnetic = compass + dev;
    s.variation = var;
    s.true_course = s.magnetic + var;
    s.compass_error = dev + var;
    return s;
}
}  // namespace

CourseSet from_compass_course(const Coefficients& c, Course compass, Variation var) {
    return complete(compass, Deviation::from_radians(deviation_on_compass_course(c, compass.radians())), var);
}

CourseSet from_magnetic_course(const Coefficients& c, Course magnetic, Variation var) {
    const Deviation dev = Deviation::from_radians(deviation_on_magnetic_course(c, magnetic.radians()));
    CourseSet s = complete(magnetic - dev, dev, var);
    s.magnetic = magnetic;  // exact as given, not recomputed through the round trip
    s.true_course = magnetic + var;
    return s;
}

CourseSet from_true_course(const Coefficients& c, Course true_course, Variation var) {
    CourseSet s = from_magnetic_course(c, true_course - var, var);
    s.true_course = true_course;
    return s;
}

}  // namespace binnacle
