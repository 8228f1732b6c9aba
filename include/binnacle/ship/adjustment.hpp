// binnacle/ship/adjustment.hpp -- Airy's method, guided: the full adjustment course by course
// (docs/adjustment.md).
//
// The ship is steadied on a cardinal or intercardinal MAGNETIC heading θ (by gyro, the sun's azimuth or
// a transit, with the variation applied); the adjuster reads the compass KK and the deviation is
// δ = θ − KK. To first order (docs/model.md §2)
//     δ(N) = A + C + E,  δ(S) = A − C + E,  δ(E) = A + B − E,  δ(W) = A − B − E,
//     δ(NE) = A + (B + C)/√2 + D,  δ(SW) = A − (B + C)/√2 + D,
//     δ(SE) = A + (B − C)/√2 − D,  δ(NW) = A − (B − C)/√2 − D,
// so Airy's method removes on the first heading of a pair all of δ with that pair's corrector (C magnets
// on N/S, B magnets on E/W, the quadrantal spheres on the intercardinals) and on the opposite heading
// half of what is seen then: the half is the corrector's own error, the other half belongs to A and E
// (or, on the intercardinals, to A), which no corrector on the axes removes.
//
// Binnacle goes beyond the rule of thumb: every reading is kept, and after each step the session
// estimates the ship's exact coefficients as they are now (the ones at the start plus every corrector
// move, each move being whatever brought the compass to the reading the adjuster was told to bring it
// to) by maximum-a-posteriori least squares over all readings so far, with a prior that says what is
// not yet observed. Its prediction of the residual table comes with standard errors; the end of the
// session says whether a check swing is needed and why.
//
// The model of a corrector move, exact in the coefficients (docs/adjustment.md §3): with
// y = (λA, λB, λC, λD, λE) and λ, a magnet move adds to λB (B magnets) or λC (C magnets) — exact, since
// λB = (P + cZ)/H; a sphere move adds s to λD and ∓s/3 to λ — spheres athwartship Δa = −2u, Δe = +4u
// give Δ(a − e)/2 = −3u, Δλ = +u (so Δλ = −s/3); fore-and-aft Δa = +4u, Δe = −2u give +3u and +u
// (Δλ = +s/3): correctors.hpp — so the spheres rescale every other coefficient by λ/λ' as they do on
// the ship. The compass then shows the exact deviation of y/λ.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "binnacle/core/coefficients.hpp"

namespace binnacle {

/// The eight headings of Airy's method.
enum class CardinalPoint { N, NE, E, SE, S, SW, W, NW };
/// 0, 45, …, 315 degrees.
double heading_deg(CardinalPoint p) noexcept;
/// "N", "NE", …
std::string to_string(CardinalPoint p);
/// Parses "N", "ne", "000", "45", "090.0", "360": one of the eight points within 1e-9°. Throws InputError
/// naming `field` and the text for any other heading ("Airy's method uses the cardinal and intercardinal
/// headings").
CardinalPoint cardinal_point_from(std::string_view text, const std::string& field);

/// The corrector that a heading's pair adjusts.
enum class AdjustCorrector {
    c_magnets,       ///< athwartship magnets (N/S)
    b_magnets,       ///< fore-and-aft magnets (E/W)
    spheres,         ///< the quadrantal spheres (the intercardinals)
    heeling_magnet,  ///< the heeling magnet (with the vertical force instrument)
    none,            ///< a check: no corrector moved
};
std::string to_string(AdjustCorrector c);

/// How much of the deviation seen to remove.
enum class Removal {
    all,       ///< the first heading of a pair: bring the compass to read the magnetic heading
    half,      ///< the opposite heading (for the spheres: an adjacent intercardinal)
    estimate,  ///< a later heading of a finished pair: remove what the session's estimate puts on it
    check,     ///< a reading only
};
std::string to_string(Removal r);

/// One line of the adjuster's input (docs/adjustment.md §2):
///   HEADING READING [after READING] [check]     e.g.  "N 356.5", "E 3.5W", "S 001.0 after 000.5", "NE 2E check"
///   vfi RATIO                                   the vertical force instrument's ratio aboard/ashore
/// READING is the compass reading (a course, 0…360, no letter) or the deviation seen (with E or W).
struct AdjustReading {
    enum class Kind { heading, vfi };
    Kind kind = Kind::heading;
    CardinalPoint point = CardinalPoint::N;
    double deviation_deg = 0;                   ///< δ seen before the correction, east positive
    std::optional<double> after_deviation_deg;  ///< δ seen after it, when the adjuster read it
    bool check_only = false;                    ///< read, move nothing
    double vfi_ratio = 1;                       ///< Z'/Z, the instrument's reading aboard over ashore
    std::string text;                           ///< the line as entered (trimmed)
};
/// Parses one line. Throws InputError naming `source`, `line` and the token that is wrong.
AdjustReading parse_adjust_line(std::string_view text, const std::string& source = "input", long line = 0);

/// The session's settings.
/// The line the quadrantal spheres sit on. Spheres athwartship lower D, spheres fore-and-aft raise it; both
/// raise λ (docs/adjustment.md §4), so the session must know which to rescale the other coefficients.
enum class SphereLine {
    automatic,     ///< not said: the first sphere move decides (lowering D: athwartship; raising it: fore-and-aft)
    athwartship,   ///< the usual line, for a positive D
    fore_and_aft,  ///< for a negative D
};
std::string to_string(SphereLine line);

struct AdjustOptions {
    double sigma_deg = 0.3;  ///< standard error of one reading of δ (heading and compass together), degrees
    /// λ of the ship before the adjustment (the last adjustment's, or from H_k): sets the spheres' rescaling
    /// of the other coefficients and the heeling magnet's target. Unknown: the rescaling uses 1 (a second-
    /// order error) and a vfi line is refused.
    std::optional<double> lambda;
    CoefficientsDeg prior{};                      ///< the coefficients expected before the first reading, degrees
    CoefficientsDeg prior_sd{2, 20, 20, 8, 2};    ///< how uncertain that is, degrees (> 0)
    double limit_deg = 3.0;     ///< the Register's limit of the residual deviation, degrees
    double tolerance_deg = 1.0; ///< what a good adjustment leaves on any heading, degrees
    /// The sign of the Earth's vertical field (+1 north of the magnetic equator, −1 south): the direction of
    /// the heeling magnet's move.
    int z_sign = +1;
    /// Where the spheres are (or will be fitted).
    SphereLine spheres = SphereLine::automatic;
};

/// The session's estimate of the ship as it is now, degrees.
struct AdjustEstimate {
    CoefficientsDeg coefficients{};  ///< exact × 180/π, with every corrector move so far
    CoefficientsDeg std_error{};     ///< a posteriori (prior and readings)
    /// Whether the readings (not the prior) fix each coefficient: its standard error below half its prior's.
    std::array<bool, 5> determined{};
    double lambda = 1;               ///< λ now (the spheres' moves applied to the assumed λ)
    /// The spheres' line as the session models it (automatic: no sphere move yet and none said).
    SphereLine spheres = SphereLine::automatic;
    /// The predicted deviation and its standard error on the eight headings (magnetic), degrees.
    std::array<double, 8> on_point_deg{}, on_point_se_deg{};
    double largest_deg = 0;                   ///< the largest |δ| of the exact curve, signed
    double largest_at_compass_course_deg = 0;
    double largest_se_deg = 0;                ///< its standard error (first order)
    int readings = 0;                          ///< heading readings used
    double chi2 = 0;                           ///< Σ(residual/σ)² of the readings (after the MAP fit)
    int dof = 0;                               ///< readings − coefficients the readings determine
};

/// One step's instruction.
struct AdjustInstruction {
    int step = 0;                 ///< 1-based
    AdjustReading reading;
    AdjustCorrector corrector = AdjustCorrector::none;
    Removal removal = Removal::check;
    double heading_deg = 0;              ///< magnetic heading
    double compass_reading_deg = 0;      ///< KK seen = heading − δ
    double remove_deg = 0;               ///< the deviation to take out on this heading, east positive
    double target_deviation_deg = 0;     ///< δ left on this heading after the move
    double bring_compass_to_deg = 0;     ///< the compass reading to bring the card to
    /// What the move does to the pair's coefficient (B, C or D, degrees), from the session's model.
    double coefficient_change_deg = 0;
    std::string direction;               ///< which way to move the corrector, in words
    // vfi steps:
    double vfi_target_ratio = 0;         ///< the heeling magnet's target, λ(1 − D)
    AdjustEstimate after;                ///< the estimate after the move
    std::vector<std::string> warnings;
    std::optional<CardinalPoint> next;   ///< the next heading of the plan not yet done, if any
};

/// The end of the session.
struct AdjustReport {
    AdjustEstimate estimate;
    bool check_swing_needed = true;
    std::vector<std::string> reasons;  ///< why (or why not)
    std::vector<std::string> advice;   ///< A (lubber line), E, the heeling magnet, …
    bool b_done = false, c_done = false, d_done = false, heeling_done = false;
};

/// A guided adjustment: feed it readings one by one. A value type (copy it to branch a session).
class AirySession {
public:
    /// `plan`: the order of headings the adjuster intends (the default N, E, S, W, NE, SE); it only chooses
    /// the `next` hint — readings may come on any heading. Throws InputError for bad options.
    explicit AirySession(AdjustOptions options, std::vector<CardinalPoint> plan = {});

    /// Takes one reading: decides the corrector and the removal, computes the move, refits, and returns the
    /// instruction (and keeps it). Throws InputError for a reading the session cannot use (a vfi line
    /// without λ, an `after` on a check), nothing kept then.
    AdjustInstruction add(const AdjustReading& reading);

    const std::vector<AdjustInstruction>& steps() const noexcept { return steps_; }
    const AdjustOptions& options() const noexcept { return options_; }
    const std::vector<CardinalPoint>& plan() const noexcept { return plan_; }
    /// The estimate now (before any reading: the prior).
    AdjustEstimate estimate() const;
    /// The final report on what has been done.
    AdjustReport report() const;

    /// One heading step as the estimator sees it (public for the tests and the docs).
    struct Move {
        CardinalPoint point;
        double observed_rad;                ///< δ seen
        AdjustCorrector corrector;          ///< none for a check
        double target_rad;                  ///< δ the move left on this heading
        bool after_read;                    ///< the adjuster read δ after the move (target is then observed)
    };

private:
    AdjustEstimate fit() const;
    std::optional<CardinalPoint> next_heading() const;
    AdjustOptions options_;
    std::vector<CardinalPoint> plan_;
    std::vector<AdjustInstruction> steps_;
    std::vector<Move> moves_;
};

}  // namespace binnacle
