// binnacle/render/deviation_card.hpp -- the printed deviation card posted by the compass (docs/card.md).
//
// SOLAS V/19.2.1.3 asks for a magnetic compass and the means to correct its headings to true at all
// times; IMO Res. A.382(X) (and the Register's practice) expect the compass to be adjusted and its
// residual deviations recorded on a card posted by the compass, with the date, the adjuster's
// signature and the corrector positions. A DeviationCard is what that card shows, built from the
// compass record; render_card() lays it out once (on A4 or US Letter, in points) and draws it through
// one of two back ends: cairo for PDF (DejaVu Sans embedded) and PNG (150 dpi), and a direct SVG writer
// (real <text>, searchable and printable).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "binnacle/core/coefficients.hpp"
#include "binnacle/record/record.hpp"
#include "binnacle/core/table.hpp"

namespace binnacle {

enum class CardFormat { pdf, svg, png };
enum class Paper { a4, letter };

std::string to_string(CardFormat f);
std::string to_string(Paper p);
/// "pdf", "svg", "png" (any case); throws InputError naming `option`.
CardFormat card_format_from(const std::string& text, const std::string& option = "--format");
/// "a4", "letter" (any case); throws InputError naming `option`.
Paper paper_from(const std::string& text, const std::string& option = "--paper");

/// The page in points (1/72 in), portrait: A4 595.276 × 841.890, US Letter 612 × 792.
struct PageSize {
    double width_pt = 0, height_pt = 0;
};
PageSize page_size(Paper p) noexcept;
/// The PNG's size in pixels at `dpi` (150 for render_card): the page in points × dpi/72, rounded.
struct PixelSize {
    int width = 0, height = 0;
};
PixelSize png_size(Paper p, double dpi = 150.0) noexcept;

struct CardOptions {
    double step_deg = 15;         ///< 15 or 10 (24 or 36 rows)
    double limit_deg = 3;         ///< the largest acceptable deviation (the Register's 3°)
    StatusOptions status;         ///< validity rules; status.today_days is the date printed and judged
};

/// What the card shows. Degrees everywhere, deviation east positive (docs/conventions.md).
struct DeviationCard {
    Vessel vessel;
    Compass compass;
    Adjustment adjustment;                     ///< the latest full adjustment (observations left out)
    double step_deg = 15;
    std::vector<TableRow> table;               ///< the exact model on every step_deg of compass course
    LargestDeviation largest;
    std::vector<double> curve_course_deg, curve_deviation_deg;  ///< the exact curve every 2° (for the plot)
    std::string state;                         ///< record_status: "valid", "prolonged", "actualization due", …
    std::string valid_until;                   ///< YYYY-MM-DD or empty
    std::vector<std::string> warnings;
    std::optional<Actualization> last_actualization;  ///< since the full adjustment
    std::string printed_date;                  ///< YYYY-MM-DD
    std::string software_version;              ///< binnacle's, that printed the card
};

/// The card of one compass from the record: its vessel, its latest full adjustment (coefficients, λ,
/// correctors), the residual deviation table of the exact model, the largest deviation, the validity of
/// the table on `o.status.today_days` and the last actualization since the adjustment. All read in one
/// snapshot. Throws InputError naming the vessel and compass when it has no full adjustment, or for a
/// step other than 10 or 15; DomainError for an unphysical ship.
DeviationCard card_from_record(const Record& r, std::int64_t vessel_id, std::int64_t compass_id,
                               const CardOptions& o);

/// The card as the bytes of one page: a PDF (fonts embedded, metadata title and creator), an SVG
/// document, or a PNG at 150 dpi. Text too long for its box is cut with an ellipsis; UTF-8 throughout.
/// Throws std::runtime_error if cairo fails.
std::string render_card(const DeviationCard& card, CardFormat format, Paper paper);

/// Frees cairo's and fontconfig's process-wide caches (cairo_debug_reset_static_data, FcFini), which
/// render_card fills and which otherwise live until the process ends (LeakSanitizer reports them as
/// leaks). Call it once, just before the process ends, when nothing else in it uses cairo or fontconfig:
/// `binnacle card` does, and so do the card tests. Never from a library user that keeps drawing.
void release_font_caches() noexcept;

}  // namespace binnacle
