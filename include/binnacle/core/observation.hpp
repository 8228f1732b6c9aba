// binnacle/core/observation.hpp -- one observation of deviation, as a swing records it.
#pragma once

#include <string>

namespace binnacle {

/// One observation of a swing as `binnacle analyze` reads it (degrees at this edge).
struct Observation {
    double compass_course_deg = 0;  ///< KK, [0, 360)
    double deviation_deg = 0;       ///< δ observed, easterly positive
    double hk_ratio = 0;            ///< H_k/H observed; meaningful only when has_hk_ratio
    bool has_hk_ratio = false;
    double m_deviation_deg = 0;     ///< standard error of δ, degrees (> 0); meaningful only when has_m_deviation
    bool has_m_deviation = false;
    long line = 0;                  ///< source line (0 when not read from a file)
    std::string source;             ///< how δ was found ("leading line", "sun", …), may be empty
    std::string note;               ///< free text, may be empty
};

}  // namespace binnacle
