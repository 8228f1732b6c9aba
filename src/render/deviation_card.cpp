// The deviation card (docs/card.md): built from the record, laid out once in points, drawn by cairo
// (PDF, PNG) or written as SVG with real <text>.
#include "binnacle/render/deviation_card.hpp"

#include <algorithm>
#include <cairo-pdf.h>
#include <cairo.h>
#include <fontconfig/fontconfig.h>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/core/model.hpp"
#include "binnacle/render/svg_plot.hpp"
#include "binnacle/version.hpp"

namespace binnacle {

// ---- names ------------------------------------------------------------------------------------------

std::string to_string(CardFormat f) {
    switch (f) {
        case CardFormat::pdf: return "pdf";
        case CardFormat::svg: return "svg";
        case CardFormat::png: return "png";
    }
    return "pdf";
}

std::string to_string(Paper p) { return p == Paper::letter ? "letter" : "a4"; }

namespace {
std::string lower(std::string s) {
    for (char& ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    return s;
}
}  // namespace

CardFormat card_format_from(const std::string& text, const std::string& option) {
    const std::string t = lower(text);
    if (t == "pdf") return CardFormat::pdf;
    if (t == "svg") return CardFormat::svg;
    if (t == "png") return CardFormat::png;
    throw InputError(fmt::format("\"{}\" is not a card format (expected pdf, svg or png)", text.substr(0, 40)), option);
}

Paper paper_from(const std::string& text, const std::string& option) {
    const std::string t = lower(text);
    if (t == "a4") return Paper::a4;
    if (t == "letter" || t == "us-letter" || t == "usletter") return Paper::letter;
    throw InputError(fmt::format("\"{}\" is not a paper size (expected a4 or letter)", text.substr(0, 40)), option);
}

PageSize page_size(Paper p) noexcept {
    if (p == Paper::letter) return {612.0, 792.0};
    return {595.276, 841.890};  // 210 × 297 mm
}

PixelSize png_size(Paper p, double dpi) noexcept {
    const PageSize s = page_size(p);
    return {static_cast<int>(std::lround(s.width_pt * dpi / 72.0)), static_cast<int>(std::lround(s.height_pt * dpi / 72.0))};
}

// ---- the card from the record -----------------------------------------------------------------------

DeviationCard card_from_record(const Record& r, std::int64_t vessel_id, std::int64_t compass_id, const CardOptions& o) {
    if (!(o.step_deg == 15.0 || o.step_deg == 10.0))
        throw InputError(fmt::format("the card's step must be 15 or 10 degrees, not {:g}", o.step_deg), "--step");
    const Record::Snapshot snapshot(r);
    DeviationCard card;
    card.vessel = r.find_vessel("#" + std::to_string(vessel_id));
    card.compass = r.find_compass(vessel_id, "#" + std::to_string(compass_id));
    std::optional<Adjustment> adj = r.latest_adjustment(compass_id);
    if (!adj)
        throw InputError("no full adjustment recorded: record a swing first (binnacle swing record)",
                         fmt::format("vessel \"{}\", compass \"{}\"", card.vessel.name, card.compass.name));
    card.adjustment = std::move(*adj);
    card.adjustment.observations.clear();
    card.step_deg = o.step_deg;
    const Coefficients c = from_degrees({card.adjustment.A, card.adjustment.B, card.adjustment.C, card.adjustment.D,
                                         card.adjustment.E});
    card.table = deviation_table(c, o.step_deg, TableEntry::compass);
    card.largest = largest_deviation(c, o.limit_deg);
    for (int k = 0; k <= 180; ++k) {
        const double kk = 2.0 * k;
        card.curve_course_deg.push_back(kk);
        card.curve_deviation_deg.push_back(rad_to_deg(deviation_on_compass_course(c, deg_to_rad(kk))));
    }
    for (const CompassStatus& st : record_status(r, vessel_id, o.status)) {
        if (st.compass.id != compass_id) continue;
        card.state = st.state;
        card.valid_until = st.valid_until;
        card.warnings = st.warnings;
        card.last_actualization = st.last_actualization;
    }
    card.printed_date = iso_date_from_days(o.status.today_days);
    card.software_version = version_string;
    return card;
}

namespace {

// ---- text: valid UTF-8, code points ------------------------------------------------------------------

/// The text as valid UTF-8 with no control characters: an invalid byte becomes U+FFFD, a control
/// character (C0, DEL, C1, tab, newline) a space.
std::string clean_utf8(const std::string& s) {
    std::string out;
    out.reserve(s.size());
    const auto* p = reinterpret_cast<const unsigned char*>(s.data());
    const std::size_t n = s.size();
    std::size_t i = 0;
    while (i < n) {
        const unsigned char b = p[i];
        if (b < 0x80) {
            out += (b < 0x20 || b == 0x7F) ? ' ' : static_cast<char>(b);
            ++i;
            continue;
        }
        std::size_t len = 0;
        std::uint32_t cp = 0;
        if (b >= 0xC2 && b <= 0xDF) len = 2, cp = b & 0x1Fu;
        else if (b >= 0xE0 && b <= 0xEF) len = 3, cp = b & 0x0Fu;
        else if (b >= 0xF0 && b <= 0xF4) len = 4, cp = b & 0x07u;
        bool ok = len > 0 && i + len <= n;
        for (std::size_t k = 1; ok && k < len; ++k) {
            if ((p[i + k] & 0xC0u) != 0x80u) ok = false;
            else cp = (cp << 6) | (p[i + k] & 0x3Fu);
        }
        if (ok && ((len == 3 && cp < 0x800) || (len == 4 && (cp < 0x10000 || cp > 0x10FFFF)) ||
                   (cp >= 0xD800 && cp <= 0xDFFF)))
            ok = false;
        if (!ok) {
            out += "\xEF\xBF\xBD";
            ++i;
            continue;
        }
        if (cp >= 0x80 && cp <= 0x9F) out += ' ';
        else out.append(s, i, len);
        i += len;
    }
    return out;
}

/// Byte offsets where the code points of valid UTF-8 start, and the end.
std::vector<std::size_t> code_point_starts(const std::string& s) {
    std::vector<std::size_t> v;
    for (std::size_t i = 0; i < s.size(); ++i)
        if ((static_cast<unsigned char>(s[i]) & 0xC0u) != 0x80u) v.push_back(i);
    v.push_back(s.size());
    return v;
}

std::string trim_right(std::string s) {
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s;
}

const char* const ellipsis = "\xE2\x80\xA6";  // …

// ---- drawing ------------------------------------------------------------------------------------------

struct Rgb {
    double r = 0, g = 0, b = 0;
};
constexpr Rgb black{0, 0, 0};
constexpr Rgb gray{0.38, 0.38, 0.38};
constexpr Rgb light{0.80, 0.80, 0.80};
constexpr Rgb shade{0.93, 0.93, 0.93};
constexpr Rgb curve_blue{0.05, 0.25, 0.65};
constexpr Rgb warn_red{0.70, 0.05, 0.05};

enum class Weight { normal, bold };
enum class Anchor { start, middle, end };

struct Point {
    double x = 0, y = 0;
};

/// The drawing interface the layout talks to, in points, y down, text at its baseline.
class Canvas {
public:
    virtual ~Canvas() = default;
    virtual void text(double x, double y, const std::string& utf8, double size, Weight w, Anchor a, Rgb color) = 0;
    virtual void line(Point a, Point b, double width, Rgb color) = 0;
    virtual void rect(double x, double y, double w, double h, const std::optional<Rgb>& fill,
                      const std::optional<Rgb>& stroke, double stroke_width) = 0;
    virtual void polyline(const std::vector<Point>& points, double width, Rgb color) = 0;
    virtual void push_clip(double x, double y, double w, double h) = 0;
    virtual void pop_clip() = 0;
};

const char* const font_family = "DejaVu Sans";

struct CairoDeleter {
    void operator()(cairo_t* p) const noexcept { cairo_destroy(p); }
    void operator()(cairo_surface_t* p) const noexcept { cairo_surface_destroy(p); }
    void operator()(cairo_font_options_t* p) const noexcept { cairo_font_options_destroy(p); }
};
using ContextPtr = std::unique_ptr<cairo_t, CairoDeleter>;
using SurfacePtr = std::unique_ptr<cairo_surface_t, CairoDeleter>;
using FontOptionsPtr = std::unique_ptr<cairo_font_options_t, CairoDeleter>;

void check(cairo_status_t s, const char* what) {
    if (s != CAIRO_STATUS_SUCCESS) throw std::runtime_error(fmt::format("cairo: {}: {}", what, cairo_status_to_string(s)));
}

/// Unhinted metrics, so that text measures the same in points on every surface and at every scale.
void set_font_options(cairo_t* cr) {
    FontOptionsPtr fo(cairo_font_options_create());
    check(cairo_font_options_status(fo.get()), "font options");
    cairo_font_options_set_hint_metrics(fo.get(), CAIRO_HINT_METRICS_OFF);
    cairo_font_options_set_hint_style(fo.get(), CAIRO_HINT_STYLE_NONE);
    cairo_set_font_options(cr, fo.get());
}

void select_font(cairo_t* cr, double size, Weight w) {
    cairo_select_font_face(cr, font_family, CAIRO_FONT_SLANT_NORMAL,
                           w == Weight::bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, size);
}

/// Text widths in points, DejaVu Sans through cairo (the SVG back end is laid out with the same numbers).
class Measurer {
public:
    Measurer() {
        surface_.reset(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 4, 4));
        check(cairo_surface_status(surface_.get()), "measuring surface");
        cr_.reset(cairo_create(surface_.get()));
        check(cairo_status(cr_.get()), "measuring context");
        set_font_options(cr_.get());
    }
    double width(const std::string& utf8, double size, Weight w) const {
        if (utf8.empty()) return 0;
        select_font(cr_.get(), size, w);
        cairo_text_extents_t ext;
        cairo_text_extents(cr_.get(), utf8.c_str(), &ext);
        check(cairo_status(cr_.get()), "measuring text");
        return ext.x_advance;
    }

private:
    SurfacePtr surface_;
    ContextPtr cr_;
};

class CairoCanvas final : public Canvas {
public:
    explicit CairoCanvas(cairo_t* cr) : cr_(cr) { set_font_options(cr_); }
    void text(double x, double y, const std::string& utf8, double size, Weight w, Anchor a, Rgb c) override {
        if (utf8.empty()) return;
        select_font(cr_, size, w);
        double dx = 0;
        if (a != Anchor::start) {
            cairo_text_extents_t ext;
            cairo_text_extents(cr_, utf8.c_str(), &ext);
            dx = a == Anchor::middle ? ext.x_advance / 2 : ext.x_advance;
        }
        cairo_set_source_rgb(cr_, c.r, c.g, c.b);
        cairo_move_to(cr_, x - dx, y);
        cairo_show_text(cr_, utf8.c_str());
        cairo_new_path(cr_);
    }
    void line(Point a, Point b, double width, Rgb c) override {
        cairo_set_source_rgb(cr_, c.r, c.g, c.b);
        cairo_set_line_width(cr_, width);
        cairo_move_to(cr_, a.x, a.y);
        cairo_line_to(cr_, b.x, b.y);
        cairo_stroke(cr_);
    }
    void rect(double x, double y, double w, double h, const std::optional<Rgb>& fill, const std::optional<Rgb>& stroke,
              double stroke_width) override {
        cairo_rectangle(cr_, x, y, w, h);
        if (fill) {
            cairo_set_source_rgb(cr_, fill->r, fill->g, fill->b);
            if (stroke) cairo_fill_preserve(cr_);
            else cairo_fill(cr_);
        }
        if (stroke) {
            cairo_set_source_rgb(cr_, stroke->r, stroke->g, stroke->b);
            cairo_set_line_width(cr_, stroke_width);
            cairo_stroke(cr_);
        }
        cairo_new_path(cr_);
    }
    void polyline(const std::vector<Point>& pts, double width, Rgb c) override {
        if (pts.size() < 2) return;
        cairo_set_source_rgb(cr_, c.r, c.g, c.b);
        cairo_set_line_width(cr_, width);
        cairo_set_line_join(cr_, CAIRO_LINE_JOIN_ROUND);
        cairo_move_to(cr_, pts[0].x, pts[0].y);
        for (std::size_t i = 1; i < pts.size(); ++i) cairo_line_to(cr_, pts[i].x, pts[i].y);
        cairo_stroke(cr_);
    }
    void push_clip(double x, double y, double w, double h) override {
        cairo_save(cr_);
        cairo_rectangle(cr_, x, y, w, h);
        cairo_clip(cr_);
    }
    void pop_clip() override { cairo_restore(cr_); }

private:
    cairo_t* cr_;
};

std::string num(double v) { return format_number(v, 2); }

std::string svg_color(Rgb c) {
    const auto byte = [](double v) { return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); };
    return fmt::format("#{:02x}{:02x}{:02x}", byte(c.r), byte(c.g), byte(c.b));
}

class SvgCanvas final : public Canvas {
public:
    explicit SvgCanvas(std::string& out) : out_(out) {}
    void text(double x, double y, const std::string& utf8, double size, Weight w, Anchor a, Rgb c) override {
        if (utf8.empty()) return;
        out_ += "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\" font-size=\"" + num(size) + "\"";
        if (w == Weight::bold) out_ += " font-weight=\"bold\"";
        if (a == Anchor::middle) out_ += " text-anchor=\"middle\"";
        if (a == Anchor::end) out_ += " text-anchor=\"end\"";
        if (c.r != 0 || c.g != 0 || c.b != 0) out_ += " fill=\"" + svg_color(c) + "\"";
        out_ += ">";
        out_ += xml_escape(utf8);
        out_ += "</text>\n";
    }
    void line(Point a, Point b, double width, Rgb c) override {
        out_ += "<line x1=\"" + num(a.x) + "\" y1=\"" + num(a.y) + "\" x2=\"" + num(b.x) + "\" y2=\"" + num(b.y) +
                "\" stroke=\"" + svg_color(c) + "\" stroke-width=\"" + num(width) + "\"/>\n";
    }
    void rect(double x, double y, double w, double h, const std::optional<Rgb>& fill, const std::optional<Rgb>& stroke,
              double stroke_width) override {
        out_ += "<rect x=\"" + num(x) + "\" y=\"" + num(y) + "\" width=\"" + num(w) + "\" height=\"" + num(h) + "\"";
        out_ += " fill=\"" + (fill ? svg_color(*fill) : std::string("none")) + "\"";
        if (stroke) out_ += " stroke=\"" + svg_color(*stroke) + "\" stroke-width=\"" + num(stroke_width) + "\"";
        out_ += "/>\n";
    }
    void polyline(const std::vector<Point>& pts, double width, Rgb c) override {
        if (pts.size() < 2) return;
        out_ += "<polyline fill=\"none\" stroke=\"" + svg_color(c) + "\" stroke-width=\"" + num(width) +
                "\" stroke-linejoin=\"round\" points=\"";
        for (std::size_t i = 0; i < pts.size(); ++i) {
            if (i) out_ += ' ';
            out_ += num(pts[i].x);
            out_ += ',';
            out_ += num(pts[i].y);
        }
        out_ += "\"/>\n";
    }
    void push_clip(double x, double y, double w, double h) override {
        const std::string id = fmt::format("clip{}", ++clips_);
        out_ += "<clipPath id=\"" + id + "\"><rect x=\"" + num(x) + "\" y=\"" + num(y) + "\" width=\"" + num(w) +
                "\" height=\"" + num(h) + "\"/></clipPath>\n<g clip-path=\"url(#" + id + ")\">\n";
    }
    void pop_clip() override { out_ += "</g>\n"; }

private:
    std::string& out_;
    int clips_ = 0;
};

// ---- layout -------------------------------------------------------------------------------------------

constexpr double mm = 72.0 / 25.4;
constexpr double margin = 15.0 * mm;

/// The layout's pen: the canvas, the measurer, and text that never leaves its box.
class Pen {
public:
    Pen(Canvas& cv, const Measurer& m) : cv_(cv), m_(m) {}
    Canvas& canvas() { return cv_; }
    double width(const std::string& s, double size, Weight w) const { return m_.width(s, size, w); }

    /// The text cut with an ellipsis (at a code point) so that it is at most `max_width` wide.
    std::string fit(const std::string& raw, double max_width, double size, Weight w) const {
        const std::string s = clean_utf8(raw);
        if (width(s, size, w) <= max_width) return s;
        const auto starts = code_point_starts(s);
        std::size_t lo = 0, hi = starts.size() - 1;  // code points kept: lo fits, hi does not
        while (hi - lo > 1) {
            const std::size_t mid = (lo + hi) / 2;
            if (width(trim_right(s.substr(0, starts[mid])) + ellipsis, size, w) <= max_width) lo = mid;
            else hi = mid;
        }
        std::string out = trim_right(s.substr(0, starts[lo]));
        out += ellipsis;
        return width(out, size, w) <= max_width ? out : std::string();
    }

    /// The text broken at spaces into at most `max_lines` lines of `max_width`; the last line cut with
    /// an ellipsis if there is more.
    std::vector<std::string> wrap(const std::string& raw, double max_width, double size, Weight w,
                                  std::size_t max_lines) const {
        const std::string s = clean_utf8(raw);
        std::vector<std::string> words;
        std::string cur;
        for (char ch : s) {
            if (ch == ' ') {
                if (!cur.empty()) words.push_back(cur);
                cur.clear();
            } else {
                cur += ch;
            }
        }
        if (!cur.empty()) words.push_back(cur);
        std::vector<std::string> lines;
        std::string line;
        std::size_t i = 0;
        bool more = false;
        for (; i < words.size(); ++i) {
            std::string candidate = line;
            if (!candidate.empty()) candidate += ' ';
            candidate += words[i];
            if (line.empty() || width(candidate, size, w) <= max_width) {
                line = std::move(candidate);
                continue;
            }
            if (lines.size() + 1 >= max_lines) {
                more = true;
                break;
            }
            lines.push_back(fit(line, max_width, size, w));
            line = words[i];
        }
        if (more) {  // the rest is wider than the line, so fit() cuts it with an ellipsis
            for (; i < words.size(); ++i) {
                line += ' ';
                line += words[i];
            }
        }
        if (!line.empty() && lines.size() < max_lines) lines.push_back(fit(line, max_width, size, w));
        return lines;
    }

    /// Draws the text fitted to `max_width` (measured from x in the anchor's direction).
    void text(double x, double y, const std::string& s, double max_width, double size, Weight w = Weight::normal,
              Anchor a = Anchor::start, Rgb c = black) {
        cv_.text(x, y, fit(s, max_width, size, w), size, w, a, c);
    }

    /// "Label  value": the label small and grey, the value after a fixed label column, both fitted.
    void field(double x, double y, double width_total, double label_width, const std::string& label,
               const std::string& value, double size = 9, Weight w = Weight::normal) {
        text(x, y, label, label_width - 3, 7, Weight::normal, Anchor::start, gray);
        text(x + label_width, y, value.empty() ? "\xE2\x80\x94" : value, width_total - label_width, size, w);
    }

    /// A box with a small capital title in its top-left corner.
    void box(double x, double y, double w, double h, const std::string& title) {
        cv_.rect(x, y, w, h, std::nullopt, black, 0.8);
        if (!title.empty()) text(x + 5, y + 10, title, w - 10, 7, Weight::bold, Anchor::start, gray);
    }

private:
    Canvas& cv_;
    const Measurer& m_;
};

std::string coefficient_text(double v) { return format_number(v, 2, true) + "\xC2\xB0"; }

std::string latlon_text(const std::optional<double>& lat, const std::optional<double>& lon) {
    if (!lat || !lon) return {};
    const auto part = [](double v, int deg_digits, char pos, char neg) {
        const double a = std::fabs(v);
        long deg = static_cast<long>(std::floor(a));
        double min = std::round((a - static_cast<double>(deg)) * 600.0) / 10.0;
        if (min >= 60.0) {
            min -= 60.0;
            ++deg;
        }
        return fmt::format("{:0{}d}\xC2\xB0{:04.1f}\xE2\x80\xB2{}", deg, deg_digits, min, v < 0 ? neg : pos);
    };
    return part(*lat, 2, 'N', 'S') + " " + part(*lon, 3, 'E', 'W');
}

std::string corrector_text(const CorrectorState& c) {
    std::string t = c.kind;
    std::string rest;
    const auto add = [&rest](const std::string& s) {
        if (s.empty()) return;
        if (!rest.empty()) rest += ", ";
        rest += s;
    };
    if (c.count) add(std::to_string(*c.count));
    add(c.side);
    add(c.position);
    add(c.note);
    if (!rest.empty()) {
        t += ": ";
        t += rest;
    }
    return t;
}

/// A "nice" tick for a symmetric axis of half-range `ymax`: at most three ticks on each side.
double nice_tick(double ymax) {
    for (double t : {0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 30.0, 45.0, 90.0})
        if (ymax <= 3.0 * t) return t;
    return 90.0;
}

void draw_curve(Pen& pen, const DeviationCard& card, double x, double y, double w, double h) {
    Canvas& cv = pen.canvas();
    pen.box(x, y, w, h, "DEVIATION CURVE (EXACT MODEL)");
    const double px = x + 30, py = y + 18, pw = w - 30 - 14, ph = h - 18 - 26;
    double ymax = 0;
    for (double d : card.curve_deviation_deg)
        if (std::isfinite(d)) ymax = std::max(ymax, std::fabs(d));
    const double tick = nice_tick(std::max(ymax, 0.5));
    const double lim = std::max(1.0, std::ceil(ymax / tick - 1e-9)) * tick;
    const auto X = [&](double kk) { return px + pw * kk / 360.0; };
    const auto Y = [&](double d) { return py + ph * (0.5 - 0.5 * d / lim); };
    for (double kk = 0; kk <= 360.0; kk += 45.0) {
        cv.line({X(kk), py}, {X(kk), py + ph}, 0.3, light);
        if (std::fmod(kk, 90.0) == 0.0)
            pen.text(X(kk), py + ph + 9, fmt::format("{:03.0f}\xC2\xB0", kk), 30, 6.5, Weight::normal, Anchor::middle, gray);
    }
    for (double d = -lim; d <= lim + 1e-9; d += tick) {
        cv.line({px, Y(d)}, {px + pw, Y(d)}, std::fabs(d) < 1e-9 ? 0.7 : 0.3, std::fabs(d) < 1e-9 ? gray : light);
        pen.text(px - 3, Y(d) + 2.3, format_correction(Correction::from_degrees(d), tick < 1.0 ? 1 : 0), 27, 6.5,
                 Weight::normal, Anchor::end, gray);
    }
    pen.text(px + pw / 2, py + ph + 19, "compass course", pw, 6.5, Weight::normal, Anchor::middle, gray);
    cv.rect(px, py, pw, ph, std::nullopt, gray, 0.5);
    std::vector<Point> pts;
    for (std::size_t i = 0; i < card.curve_course_deg.size() && i < card.curve_deviation_deg.size(); ++i)
        if (std::isfinite(card.curve_deviation_deg[i]))
            pts.push_back({X(card.curve_course_deg[i]), Y(card.curve_deviation_deg[i])});
    cv.push_clip(px, py, pw, ph);
    cv.polyline(pts, 1.2, curve_blue);
    for (const TableRow& r : card.table) {
        const double cx = X(r.compass_course_deg), cy = Y(r.deviation_deg);
        cv.rect(cx - 1.1, cy - 1.1, 2.2, 2.2, curve_blue, std::nullopt, 0);
    }
    cv.pop_clip();
}

/// The corrector lines: each corrector (two columns beyond three), then the free text; or the free
/// text alone, wrapped on three lines.
struct CorrectorBlock {
    bool text_only = false, two_cols = false;
    std::vector<std::string> lines;
    double height = 0;
};
CorrectorBlock corrector_block(const Pen& pen, const Adjustment& a, double cw) {
    constexpr std::size_t per_col = 3;
    CorrectorBlock b;
    std::vector<std::string> items;
    for (const CorrectorState& c : a.correctors) items.push_back(corrector_text(c));
    b.text_only = items.empty() && !a.correctors_text.empty();
    if (b.text_only) {
        b.lines = pen.wrap(a.correctors_text, cw - 12, 8.5, Weight::normal, per_col);
    } else {
        if (!a.correctors_text.empty()) items.push_back(a.correctors_text);
        if (items.empty()) items.push_back("not recorded");
        b.two_cols = items.size() > per_col;
        const std::size_t capacity = b.two_cols ? 2 * per_col : per_col;
        b.lines.assign(items.begin(), items.begin() + static_cast<std::ptrdiff_t>(std::min(items.size(), capacity)));
        if (items.size() > capacity)
            b.lines.back() = fmt::format("{} more (see binnacle history)", items.size() - capacity + 1);
    }
    const std::size_t rows = b.two_cols ? per_col : std::max<std::size_t>(b.lines.size(), 1);
    b.height = 16 + 11.0 * static_cast<double>(rows);
    return b;
}

/// The validity lines: the state, the last actualization (or none), up to three warnings.
std::vector<std::pair<std::string, Rgb>> status_lines(const DeviationCard& card) {
    std::vector<std::pair<std::string, Rgb>> lines;
    std::string st = "Status on " + card.printed_date + ": " + card.state;
    if (!card.valid_until.empty()) st += " \xE2\x80\x94 table good until " + card.valid_until;
    lines.emplace_back(st, black);
    if (card.last_actualization) {
        const Actualization& x = *card.last_actualization;
        std::string t = "Last actualization " + x.date + " on compass course " +
                        format_course(Course::from_degrees(x.compass_course), 1) + ": \xCE\x94" "B " +
                        format_number(x.dB, 2, true) + "\xC2\xB0, \xCE\x94" "C " + format_number(x.dC, 2, true) +
                        "\xC2\xB0";
        if (x.m_dB && x.m_dC)
            t += " (accuracy \xC2\xB1" + format_number(*x.m_dB, 2) + "\xC2\xB0, \xC2\xB1" + format_number(*x.m_dC, 2) + "\xC2\xB0)";
        lines.emplace_back(t, black);
        std::string moves = x.observer.empty() ? std::string() : "Observer " + x.observer + ". ";
        moves += "Corrector moves: " + (x.corrector_moves.empty() ? std::string("none recorded") : x.corrector_moves);
        lines.emplace_back(moves, black);
    } else {
        lines.emplace_back("No actualization since the full adjustment of " + card.adjustment.date + ".", black);
    }
    constexpr std::size_t max_warnings = 3;
    for (std::size_t i = 0; i < card.warnings.size() && i < max_warnings; ++i) {
        std::string w = "Warning: " + card.warnings[i];
        if (i + 1 == max_warnings && card.warnings.size() > max_warnings)
            w = fmt::format("Warning: {} more warnings (binnacle status)", card.warnings.size() - max_warnings + 1);
        lines.emplace_back(w, warn_red);
    }
    return lines;
}

void draw_card(const DeviationCard& card, PageSize page, Canvas& cv, const Measurer& m) {
    Pen pen(cv, m);
    const double x0 = margin, x1 = page.width_pt - margin, cw = x1 - x0;
    const double bottom = page.height_pt - margin;
    const Adjustment& a = card.adjustment;
    double y = margin;

    // The heights: every box but the table and the signatures is fixed by its content; what is left of
    // the page goes to the table's rows (the part the navigator reads), then to the signatures.
    const CorrectorBlock correctors = corrector_block(pen, a, cw);
    const auto status = status_lines(card);
    const double status_h = 16 + 11.0 * static_cast<double>(status.size());
    const std::size_t rows = (card.table.size() + 1) / 2;
    const double head = 22, sig_min = 58;
    const double fixed = 39 + (50 + 6) + (74 + 6) + (correctors.height + 6) + 14 + head + 19 + (4 + status_h + 6) +
                         sig_min + 16;
    const double rh_min = rows > 12 ? 12.0 : 14.0, rh_max = rows > 12 ? 15.0 : 18.0;
    const double spare = std::max(0.0, bottom - margin - fixed - rh_min * static_cast<double>(rows));
    const double rh = std::min(rh_max, rh_min + spare / static_cast<double>(std::max<std::size_t>(rows, 1)));
    const double sig_h = sig_min + std::clamp(spare - (rh - rh_min) * static_cast<double>(rows), 0.0, 30.0);

    // Title.
    const std::string printed = "Printed " + card.printed_date;
    const double printed_w = pen.width(printed, 8.5, Weight::normal);
    pen.text(x0, y + 15, "DEVIATION CARD", cw - printed_w - 12, 17, Weight::bold);
    pen.text(x1, y + 8, printed, cw / 2, 8.5, Weight::normal, Anchor::end);
    pen.text(x1, y + 17, "binnacle " + card.software_version, cw / 2, 7, Weight::normal, Anchor::end, gray);
    pen.text(x0, y + 28,
             "Residual deviations of the magnetic compass after adjustment \xE2\x80\x94 SOLAS V/19, IMO Res. A.382(X)",
             cw, 7.5, Weight::normal, Anchor::start, gray);
    cv.line({x0, y + 33}, {x1, y + 33}, 1.2, black);
    y += 39;

    // Vessel and compass.
    {
        const double h = 50, half = cw / 2, lw = 50;
        pen.box(x0, y, half - 3, h, "VESSEL");
        pen.box(x0 + half + 3, y, half - 3, h, "COMPASS");
        const double lx = x0 + 6, rx = x0 + half + 9, fw = half - 15;
        pen.field(lx, y + 23, fw, lw, "Name", card.vessel.name, 11, Weight::bold);
        pen.field(lx, y + 35, fw, lw, "IMO number", card.vessel.imo);
        pen.field(lx, y + 46, fw, lw, "Call sign", card.vessel.call_sign);
        pen.field(rx, y + 23, fw, lw, "Compass",
                  card.compass.name + " (" + to_string(card.compass.role) + ")", 11, Weight::bold);
        std::string make = card.compass.make;
        if (!card.compass.serial.empty()) {
            if (!make.empty()) make += ", ";
            make += "s/n " + card.compass.serial;
        }
        pen.field(rx, y + 35, fw, lw, "Make, serial", make);
        pen.field(rx, y + 46, fw, lw, "Position", card.compass.position);
        y += h + 6;
    }

    // The full adjustment.
    {
        const double h = 74, half = cw / 2, lw = 50;
        pen.box(x0, y, cw, h, "FULL ADJUSTMENT (LAST SWING)");
        const double lx = x0 + 6, fw = half - 12;
        pen.field(lx, y + 23, fw, lw, "Date", a.date, 9, Weight::bold);
        std::string place = a.place;
        const std::string ll = latlon_text(a.latitude, a.longitude);
        if (!ll.empty()) place += place.empty() ? ll : "  (" + ll + ")";
        pen.field(lx, y + 35, fw, lw, "Place", place);
        pen.field(lx, y + 47, fw, lw, "Adjuster", a.adjuster);
        std::string field;
        if (a.H_nT) field += "H " + format_number(*a.H_nT, 0) + " nT";
        if (a.Z_nT) {
            if (!field.empty()) field += ", ";
            field += "Z " + format_number(*a.Z_nT, 0) + " nT";
        }
        pen.field(lx, y + 59, fw, lw, "Earth's field", field.empty() ? "not recorded" : field);
        pen.field(lx, y + 70, fw, lw, "Swing", a.source.empty() ? "" : a.source, 7);

        // Coefficients A..E with their standard errors.
        const double cx = x0 + half + 4, col0 = 44, colw = (half - 10 - col0) / 5;
        const char* const names[5] = {"A", "B", "C", "D", "E"};
        const double vals[5] = {a.A, a.B, a.C, a.D, a.E};
        const std::optional<double> ses[5] = {a.se_A, a.se_B, a.se_C, a.se_D, a.se_E};
        pen.text(cx, y + 23, "coefficient", col0 - 2, 7, Weight::normal, Anchor::start, gray);
        pen.text(cx, y + 35, "value", col0 - 2, 7, Weight::normal, Anchor::start, gray);
        pen.text(cx, y + 46, "std. error", col0 - 2, 7, Weight::normal, Anchor::start, gray);
        for (int i = 0; i < 5; ++i) {
            const double rx = cx + col0 + colw * (i + 1) - 4;
            pen.text(rx, y + 23, names[i], colw - 2, 8.5, Weight::bold, Anchor::end);
            pen.text(rx, y + 35, coefficient_text(vals[i]), colw - 2, 9, Weight::normal, Anchor::end);
            pen.text(rx, y + 46,
                     ses[i] ? "\xC2\xB1" + format_number(*ses[i], 2) + "\xC2\xB0" : std::string("\xE2\x80\x94"),
                     colw - 2, 8, Weight::normal, Anchor::end, gray);
        }
        std::string lam = a.lambda ? "\xCE\xBB = " + format_number(*a.lambda, 4) : std::string("\xCE\xBB not determined");
        if (a.lambda && a.lambda_se) lam += " \xC2\xB1 " + format_number(*a.lambda_se, 4);
        lam += "   (shielding factor)";
        pen.text(cx, y + 59, lam, half - 10, 8.5);
        std::string fit = "Residual RMS " + format_number(a.residual_rms, 2) + "\xC2\xB0";
        if (a.sigma) fit += ", \xCF\x83 " + format_number(*a.sigma, 2) + "\xC2\xB0";
        fit += "  (degrees = exact coefficient \xC3\x97 180/\xCF\x80)";
        pen.text(cx, y + 70, fit, half - 10, 7, Weight::normal, Anchor::start, gray);
        y += h + 6;
    }

    // Correctors.
    {
        constexpr std::size_t per_col = 3;
        const double half = cw / 2;
        pen.box(x0, y, cw, correctors.height, "CORRECTORS AFTER ADJUSTMENT");
        for (std::size_t i = 0; i < correctors.lines.size(); ++i) {
            const std::size_t col = correctors.two_cols ? i / per_col : 0, row = correctors.two_cols ? i % per_col : i;
            const double tx = x0 + 6 + half * static_cast<double>(col);
            pen.text(tx, y + 23 + 11.0 * static_cast<double>(row), correctors.lines[i],
                     (correctors.two_cols ? half : cw) - 12, 8.5);
        }
        y += correctors.height + 6;
    }

    // The table and the curve.
    {
        const std::size_t n = card.table.size();
        const double sub[3] = {46, 52, 54};
        const double colw = sub[0] + sub[1] + sub[2], gap = 10;
        const double tw = 2 * colw + gap;
        const double th = head + rh * static_cast<double>(rows);
        const std::string caption =
            fmt::format("RESIDUAL DEVIATION TABLE \xE2\x80\x94 every {:g}\xC2\xB0 of compass course", card.step_deg);
        const double caption_w = pen.width(caption, 8.5, Weight::bold);
        pen.text(x0, y + 9, caption, cw, 8.5, Weight::bold);
        pen.text(x1, y + 9, "magnetic = compass course + deviation (E +, W \xE2\x88\x92)", cw - caption_w - 10, 7.5,
                 Weight::normal, Anchor::end, gray);
        y += 14;
        const double fs = std::clamp(rh * 0.72, 9.0, 12.0);
        for (int col = 0; col < 2; ++col) {
            const double tx = x0 + (colw + gap) * col;
            cv.rect(tx, y, colw, head, shade, std::nullopt, 0);
            const double c1 = tx + sub[0] / 2, c2 = tx + sub[0] + sub[1] / 2, c3 = tx + sub[0] + sub[1] + sub[2] / 2;
            pen.text(c1, y + 9, "Compass", sub[0] - 2, 7, Weight::bold, Anchor::middle);
            pen.text(c1, y + 18, "course", sub[0] - 2, 7, Weight::bold, Anchor::middle);
            pen.text(c2, y + 13.5, "Deviation", sub[1] - 2, 7, Weight::bold, Anchor::middle);
            pen.text(c3, y + 9, "Magnetic", sub[2] - 2, 7, Weight::bold, Anchor::middle);
            pen.text(c3, y + 18, "course", sub[2] - 2, 7, Weight::bold, Anchor::middle);
            for (std::size_t r = 0; r < rows; ++r) {
                const std::size_t k = static_cast<std::size_t>(col) * rows + r;
                if (k >= n) break;
                const TableRow& row = card.table[k];
                const double ry = y + head + rh * static_cast<double>(r);
                if (r % 2 == 1) cv.rect(tx, ry, colw, rh, shade, std::nullopt, 0);
                const double base = ry + rh / 2 + fs * 0.36;
                pen.text(tx + sub[0] - 8, base, format_course(Course::from_degrees(row.compass_course_deg), 0), sub[0] - 4,
                         fs, Weight::bold, Anchor::end);
                pen.text(tx + sub[0] + sub[1] - 6, base, format_correction(Correction::from_degrees(row.deviation_deg), 1),
                         sub[1] - 4, fs, Weight::bold, Anchor::end);
                pen.text(tx + colw - 7, base, format_course(Course::from_degrees(row.magnetic_course_deg), 1), sub[2] - 4,
                         fs, Weight::normal, Anchor::end);
            }
            cv.rect(tx, y, colw, th, std::nullopt, black, 0.8);
            cv.line({tx + sub[0], y}, {tx + sub[0], y + th}, 0.4, gray);
            cv.line({tx + sub[0] + sub[1], y}, {tx + sub[0] + sub[1], y + th}, 0.4, gray);
            cv.line({tx, y + head}, {tx + colw, y + head}, 0.6, black);
        }
        const double gx = x0 + tw + 8;
        draw_curve(pen, card, gx, y, x1 - gx, th);
        y += th + 11;
        const LargestDeviation& big = card.largest;
        pen.text(x0, y,
                 fmt::format("Largest deviation {} on compass course {}: {} the {:g}\xC2\xB0 limit.",
                             format_correction(Correction::from_degrees(big.deviation_deg), 1),
                             format_course(Course::from_degrees(big.compass_course_deg), 1),
                             big.within_limit ? "within" : "BEYOND", big.limit_deg),
                 cw, 8.5, big.within_limit ? Weight::normal : Weight::bold, Anchor::start,
                 big.within_limit ? black : warn_red);
        y += 8;
    }

    // Validity and the last actualization.
    {
        y += 4;
        pen.box(x0, y, cw, status_h, "VALIDITY OF THIS CARD");
        for (std::size_t i = 0; i < status.size(); ++i)
            pen.text(x0 + 6, y + 23 + 11.0 * static_cast<double>(i), status[i].first, cw - 12, i == 0 ? 9 : 8,
                     i == 0 ? Weight::bold : Weight::normal, Anchor::start, status[i].second);
        y += status_h + 6;
    }

    // Signatures.
    {
        const double h = sig_h, half = cw / 2;
        const auto block = [&](double bx, const std::string& title, const std::string& name) {
            pen.box(bx, y, half - 3, h, title);
            const double lx = bx + 8, w = half - 3 - 16;
            const double name_y = y + 27 + (h - sig_min) / 3, sign_y = y + h - 10;
            if (!name.empty()) pen.text(lx, name_y - 3, name, w, 9);
            cv.line({lx, name_y}, {lx + w, name_y}, 0.5, black);
            pen.text(lx, name_y + 7, "name", w, 6.5, Weight::normal, Anchor::start, gray);
            const double sw = w * 0.62;
            cv.line({lx, sign_y}, {lx + sw, sign_y}, 0.5, black);
            cv.line({lx + sw + 10, sign_y}, {lx + w, sign_y}, 0.5, black);
            pen.text(lx, sign_y + 7, "signature", sw, 6.5, Weight::normal, Anchor::start, gray);
            pen.text(lx + sw + 10, sign_y + 7, "date", w - sw - 10, 6.5, Weight::normal, Anchor::start, gray);
        };
        block(x0, "COMPASS ADJUSTER", a.adjuster);
        block(x0 + half + 3, "MASTER", "");
        y += h;
    }

    // Footer, at the bottom margin.
    (void)y;
    pen.text(x0, bottom,
             "binnacle " + card.software_version + " \xC2\xB7 printed " + card.printed_date +
                 " \xC2\xB7 exact model from Poisson's equations \xC2\xB7 deviation east positive \xC2\xB7 print at 100 % "
                 "scale, no fit to page",
             cw, 6.5, Weight::normal, Anchor::start, gray);
}

// ---- back ends ----------------------------------------------------------------------------------------

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
    try {
        static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
        return CAIRO_STATUS_SUCCESS;
    } catch (...) {
        return CAIRO_STATUS_WRITE_ERROR;
    }
}

std::string card_title(const DeviationCard& card) {
    std::string t = "Deviation card \xE2\x80\x94 ";
    t += clean_utf8(card.vessel.name);
    t += ", ";
    t += clean_utf8(card.compass.name);
    return t;
}

std::string render_pdf(const DeviationCard& card, PageSize page, const Measurer& m) {
    std::string out;
    SurfacePtr surface(cairo_pdf_surface_create_for_stream(append_to_string, &out, page.width_pt, page.height_pt));
    check(cairo_surface_status(surface.get()), "PDF surface");
    const std::string title = card_title(card);
    const std::string creator = std::string("binnacle ") + version_string;
    cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_TITLE, title.c_str());
    cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATOR, creator.c_str());
    cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_SUBJECT,
                                   "Magnetic compass deviation card (SOLAS V/19, IMO Res. A.382(X))");
    {
        ContextPtr cr(cairo_create(surface.get()));
        check(cairo_status(cr.get()), "PDF context");
        CairoCanvas cv(cr.get());
        draw_card(card, page, cv, m);
        cairo_show_page(cr.get());
        check(cairo_status(cr.get()), "drawing the PDF");
    }
    cairo_surface_finish(surface.get());
    check(cairo_surface_status(surface.get()), "writing the PDF");
    return out;
}

std::string render_png(const DeviationCard& card, Paper paper, const Measurer& m) {
    constexpr double dpi = 150.0;
    const PageSize page = page_size(paper);
    const PixelSize px = png_size(paper, dpi);
    SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, px.width, px.height));
    check(cairo_surface_status(surface.get()), "PNG surface");
    {
        ContextPtr cr(cairo_create(surface.get()));
        check(cairo_status(cr.get()), "PNG context");
        cairo_set_source_rgb(cr.get(), 1, 1, 1);
        cairo_paint(cr.get());
        cairo_scale(cr.get(), dpi / 72.0, dpi / 72.0);
        CairoCanvas cv(cr.get());
        draw_card(card, page, cv, m);
        check(cairo_status(cr.get()), "drawing the PNG");
    }
    cairo_surface_flush(surface.get());
    std::string out;
    check(cairo_surface_write_to_png_stream(surface.get(), append_to_string, &out), "writing the PNG");
    return out;
}

std::string render_svg(const DeviationCard& card, PageSize page, const Measurer& m) {
    std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    out += fmt::format(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"{0:.3f}pt\" height=\"{1:.3f}pt\" "
        "viewBox=\"0 0 {0:.3f} {1:.3f}\">\n",
        page.width_pt, page.height_pt);
    out += "<title>" + xml_escape(card_title(card)) + "</title>\n";
    out += "<desc>" + xml_escape(std::string("Written by binnacle ") + version_string) + "</desc>\n";
    out += fmt::format("<rect x=\"0\" y=\"0\" width=\"{:.3f}\" height=\"{:.3f}\" fill=\"#ffffff\"/>\n", page.width_pt,
                       page.height_pt);
    out += "<g font-family=\"DejaVu Sans, sans-serif\">\n";
    SvgCanvas cv(out);
    draw_card(card, page, cv, m);
    out += "</g>\n</svg>\n";
    return out;
}

}  // namespace

std::string render_card(const DeviationCard& card, CardFormat format, Paper paper) {
    const Measurer m;
    switch (format) {
        case CardFormat::pdf: return render_pdf(card, page_size(paper), m);
        case CardFormat::png: return render_png(card, paper, m);
        case CardFormat::svg: return render_svg(card, page_size(paper), m);
    }
    throw std::runtime_error("unknown card format");
}

void release_font_caches() noexcept {
    cairo_debug_reset_static_data();
    FcFini();
}

}  // namespace binnacle
