// The legs of a GNSS swing as CSV (docs/gnss-swing.md, "The legs file").
#include <algorithm>
#include <charconv>
#include <cmath>

#include <fmt/format.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/core/gnss_swing.hpp"
#include "binnacle/core/text.hpp"
#include "csv_line.hpp"

namespace binnacle {
namespace {

enum class LegColumn { compass_course, cog, sog, n, cog_sd, sog_sd, variation, note };
constexpr const char* leg_column_names[] = {"compass_course", "cog", "sog", "n", "cog_sd", "sog_sd", "variation", "note"};
constexpr int leg_column_count = 8;

/// A field quoted for a message: escaped (core/text.hpp) and cut at 40 bytes.
std::string shown(std::string_view f) {
    if (f.size() > 40) return fmt::format("\"{}...\" ({} bytes)", quote_input(f.substr(0, 40)), f.size());
    return fmt::format("\"{}\"", quote_input(f));
}

double leg_number(std::string_view f, const char* what) {
    double v = 0;
    const char* end = f.data() + f.size();
    const auto [p, ec] = std::from_chars(f.data(), end, v, std::chars_format::fixed);
    if (f.empty() || ec != std::errc() || p != end || !std::isfinite(v))
        throw InputError(fmt::format("{} is not a number ({})", shown(f), what));
    return v;
}

}  // namespace

std::vector<GnssLeg> read_gnss_legs_csv(std::istream& in, const std::string& source) {
    std::vector<GnssLeg> out;
    std::vector<LegColumn> columns;
    const detail::CsvLimits limits{gnss_legs_csv_max_line, gnss_legs_csv_max_rows, "a GNSS legs file", "legs"};
    const bool header_seen = detail::read_csv_lines(in, source, limits, [&](long line_no, std::vector<std::string>& fields) {
        for (const std::string& f : fields) {
            std::string name = f;
            std::transform(name.begin(), name.end(), name.begin(), [](unsigned char ch) { return std::tolower(ch); });
            int k = 0;
            while (k < leg_column_count && name != leg_column_names[k]) ++k;
            if (k == leg_column_count)
                throw InputError(fmt::format("unknown column {} (known: compass_course, cog, sog, n, cog_sd, sog_sd, "
                                             "variation, note)",
                                             shown(f)),
                                 source, line_no);
            const auto col = static_cast<LegColumn>(k);
            if (std::find(columns.begin(), columns.end(), col) != columns.end())
                throw InputError(fmt::format("column {} appears twice", shown(f)), source, line_no);
            columns.push_back(col);
        }
        for (LegColumn needed : {LegColumn::compass_course, LegColumn::cog, LegColumn::sog})
            if (std::find(columns.begin(), columns.end(), needed) == columns.end())
                throw InputError(fmt::format("the header must name the columns compass_course, cog and sog "
                                             "(missing: {})",
                                             leg_column_names[static_cast<int>(needed)]),
                                 source, line_no);
    }, [&](long line_no, std::vector<std::string>& fields) {
        GnssLeg leg;
        leg.line = line_no;
        for (std::size_t i = 0; i < fields.size(); ++i) {
            const std::string_view f = detail::csv_trim(fields[i]);
            try {
                switch (columns[i]) {
                    case LegColumn::compass_course:
                        if (f.empty()) throw InputError("empty: every leg needs the compass course steered");
                        leg.compass_course_deg = Course::parse(f).degrees();
                        break;
                    case LegColumn::cog:
                        if (f.empty()) throw InputError("empty: every leg needs its course over ground");
                        leg.cog_deg = Course::parse(f).degrees();
                        break;
                    case LegColumn::sog:
                        leg.sog_kn = leg_number(f, "the speed over ground in knots, such as 6.2");
                        if (!(leg.sog_kn > 0.0 && leg.sog_kn <= 60.0))
                            throw InputError(fmt::format("{} kn is not a speed over ground of a leg under way (more "
                                                         "than 0, at most 60 kn)",
                                                         shown(f)));
                        break;
                    case LegColumn::n: {
                        if (f.empty()) break;
                        const double n = leg_number(f, "the number of samples of the leg's means, such as 120");
                        if (!(n >= 1.0 && n <= 1e6 && n == std::floor(n)))
                            throw InputError(fmt::format("{} is not a whole number of samples from 1 to 1000000",
                                                         shown(f)));
                        leg.n = static_cast<int>(n);
                        break;
                    }
                    case LegColumn::cog_sd:
                        if (f.empty()) break;
                        leg.cog_sd_deg = leg_number(f, "the COG samples' standard deviation in degrees, such as 1.5");
                        if (!(*leg.cog_sd_deg > 0.0 && *leg.cog_sd_deg <= 90.0))
                            throw InputError(fmt::format("{} is not a standard deviation of COG (more than 0, at most 90°)",
                                                         shown(f)));
                        break;
                    case LegColumn::sog_sd:
                        if (f.empty()) break;
                        leg.sog_sd_kn = leg_number(f, "the SOG samples' standard deviation in knots, such as 0.08");
                        if (!(*leg.sog_sd_kn > 0.0 && *leg.sog_sd_kn <= 10.0))
                            throw InputError(fmt::format("{} is not a standard deviation of SOG (more than 0, at most 10 kn)",
                                                         shown(f)));
                        break;
                    case LegColumn::variation:
                        if (f.empty()) break;
                        leg.variation_deg = Correction::parse(f).degrees();
                        break;
                    case LegColumn::note:
                        leg.note = fields[i];
                        break;
                }
            } catch (const InputError& e) {
                throw e.with_context(source, line_no, leg_column_names[static_cast<int>(columns[i])]);
            }
        }
        out.push_back(std::move(leg));
    });
    if (!header_seen) throw InputError("empty input: expected the header compass_course,cog,sog", source);
    if (out.empty()) throw InputError("no legs after the header", source);
    return out;
}

namespace {

/// `v` to `decimals` places, "0.00"-style, never "-0.00".
std::string fixed_places(double v, int decimals) {
    std::string t = fmt::format("{:.{}f}", v, decimals);
    if (t.front() == '-' && t.find_first_not_of("-0.") == std::string::npos) t.erase(0, 1);
    return t;
}

}  // namespace

void write_gnss_legs_csv(std::ostream& out, std::span<const GnssLeg> legs) {
    bool any_variation = false, any_note = false;
    for (const GnssLeg& l : legs) any_variation |= l.variation_deg.has_value(), any_note |= !l.note.empty();
    std::string text = "compass_course,cog,sog,n,cog_sd,sog_sd";
    if (any_variation) text += ",variation";
    if (any_note) text += ",note";
    text += "\n";
    for (std::size_t i = 0; i < legs.size(); ++i) {
        const GnssLeg& l = legs[i];
        const std::string where = fmt::format("leg {}", i + 1);
        auto refuse = [&](const char* field, const std::string& why) { throw InputError(why, where, 0, field); };
        if (!(std::isfinite(l.compass_course_deg) && l.compass_course_deg >= 0.0 && l.compass_course_deg < 360.0))
            refuse("compass_course", "the compass course must lie in [0, 360)");
        if (!(std::isfinite(l.cog_deg) && l.cog_deg >= 0.0 && l.cog_deg < 360.0))
            refuse("cog", "the course over ground must lie in [0, 360)");
        std::string sog = fixed_places(l.sog_kn, 3);
        if (!(std::isfinite(l.sog_kn) && l.sog_kn > 0.0 && l.sog_kn <= 60.0) || sog == "0.000")
            refuse("sog", "the speed over ground must be at least 0.001 and at most 60 kn");
        if (l.n < 1 || l.n > 1000000) refuse("n", "the number of samples must be a whole number from 1 to 1000000");
        auto sd = [&](const std::optional<double>& v, double most, const char* field) -> std::string {
            if (!v) return {};
            if (!(std::isfinite(*v) && *v > 0.0 && *v <= most))
                refuse(field, fmt::format("the standard deviation must be positive and at most {:g}", most));
            return fixed_places(std::max(*v, 0.001), 3);
        };
        std::string cog = fixed_places(l.cog_deg, 2);
        if (cog == "360.00") cog = "0.00";
        text += exact_decimal(l.compass_course_deg) + "," + cog + "," + sog + "," + std::to_string(l.n) + "," +
                sd(l.cog_sd_deg, 90.0, "cog_sd") + "," + sd(l.sog_sd_kn, 10.0, "sog_sd");
        if (any_variation) {
            if (l.variation_deg && !(std::isfinite(*l.variation_deg) && std::fabs(*l.variation_deg) <= 180.0))
                refuse("variation", "the variation must be a finite angle of at most 180°");
            text += "," + (l.variation_deg ? exact_decimal(*l.variation_deg) : std::string());
        }
        if (any_note) text += "," + detail::csv_field(l.note);
        const std::size_t line_start = text.rfind('\n', text.size() - 1);
        if (text.size() - (line_start + 1) > gnss_legs_csv_max_line)
            refuse("note", fmt::format("the line would be longer than {} bytes: the file could not be read back",
                                       gnss_legs_csv_max_line));
        text += "\n";
    }
    out << text;
}

}  // namespace binnacle
