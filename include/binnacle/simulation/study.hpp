// binnacle/simulation/study.hpp -- the verification study of the single-course method (docs/single-course.md).
//
// A simulated ship (Poisson parameters) is fully adjusted (noise-free 8-course swing → table), then its
// permanent magnetism drifts (P, Q change so that B and C move several degrees). On each compass course
// 0…355° in steps, the drifted ship is observed by the simulator (δ, H_k/H), actualized with the table's
// A, D, E and λ, and its correctors moved by the computed ΔB, ΔC (ΔP = λH·ΔB, ΔQ = λH·ΔC). The corrected
// ship is swung again by the simulator and its deviation compared with the original table. Noise-free,
// with the seed's error levels (Monte Carlo), and where the method breaks: large drift, λ wrong, A/D/E
// drifted, the small-angle formulas.
#pragma once

#include <cstdint>
#include <string>

namespace binnacle {

struct StudyOptions {
    long trials = 2000;       ///< Monte Carlo trials per course for the noisy cases
    std::uint64_t seed = 1;
    double step_deg = 5;      ///< course step of the study
};

/// The study as Markdown (tables and a summary), deterministic for the options.
std::string single_course_study_markdown(const StudyOptions& options);

}  // namespace binnacle
