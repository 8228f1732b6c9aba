// The pictures of binnacle/render/pictures.hpp: geometry and sources documented there and in docs/pictures.md.
#include "binnacle/render/pictures.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/calendar.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/core/model.hpp"
#include "binnacle/render/svg_plot.hpp"

namespace binnacle {

namespace {

constexpr double sin60 = 0.86602540378443864676;  // √3/2
constexpr double cos60 = 0.5;

const std::string red = "#c0392b", blue = "#2471a3", green = "#1e8449", grey = "#7f8c8d", dark = "#222222";

/// "045°" for a course tick, "360°" at the end of the scale.
std::string course_tick(double v) { return fmt::format("{:03.0f}\u00b0", v); }

/// A deviation tick in the navigator's notation: "2°E", "0°", "1.5°W".
std::string deviation_tick(double v, int decimals) { return format_correction(Correction::from_degrees(v), decimals); }

/// A signed tick: "+0.2°", "0°", "-1.0°" (coefficients and residuals, which are not corrections).
std::string signed_tick(double v, int decimals) {
    std::string s = format_number(v, decimals, true);
    if (s.find_first_not_of("+-0.") == std::string::npos) s = format_number(0.0, decimals);
    s += "\u00b0";
    return s;
}

/// A value for a label: "+0.29°".
std::string signed_deg(double v, int decimals = 2) {
    std::string s = format_number(v, decimals, true);
    s += "\u00b0";
    return s;
}

std::string coefficient_note(const Coefficients& exact, const TableLabel& label) {
    const CoefficientsDeg d = to_degrees(exact);
    std::string s = fmt::format("A {}  B {}  C {}  D {}  E {}", signed_deg(d.A), signed_deg(d.B), signed_deg(d.C),
                                signed_deg(d.D), signed_deg(d.E));
    if (label.lambda) s += fmt::format("  \u03bb {:.3f}", *label.lambda);
    if (!label.note.empty()) {
        s += "  \u2014  ";
        s += label.note;
    }
    return s;
}

void require_finite(double v, const std::string& what, const std::string& field) {
    if (!std::isfinite(v)) throw InputError(what + " must be a finite number", {}, 0, field);
}

void check_observations(std::span<const Observation> obs) {
    for (const auto& o : obs) {
        if (!std::isfinite(o.compass_course_deg) || o.compass_course_deg < 0.0 || o.compass_course_deg > 360.0)
            throw InputError("an observation's compass course must be a finite number in 0…360°", o.source, o.line,
                             "compass_course");
        if (!std::isfinite(o.deviation_deg) || std::fabs(o.deviation_deg) > 180.0)
            throw InputError("an observation's deviation must be a finite number within ±180°", o.source, o.line,
                             "deviation");
    }
}

/// δ (degrees) of the table on the compass courses k·0.5°, k = 0 … 719 (eq. (1) in closed form).
std::vector<double> half_degree_curve(const Coefficients& c) {
    std::vector<double> d(720);
    for (int k = 0; k < 720; ++k) d[static_cast<std::size_t>(k)] = rad_to_deg(deviation_on_compass_course(c, deg_to_rad(0.5 * k)));
    return d;
}

/// The curve at a compass course on the 0.5° grid, any integer index (wrapped).
double on_grid(const std::vector<double>& d, long k) {
    const long n = static_cast<long>(d.size());
    return d[static_cast<std::size_t>(((k % n) + n) % n)];
}

/// A nice axis [lo, hi] covering the values with `pad` (fraction) to spare; returns {lo, hi, step}.
std::array<double, 3> nice_axis(double lo, double hi, double pad, int target = 6) {
    if (!(hi > lo)) lo -= 0.5, hi += 0.5;
    const double span = hi - lo;
    lo -= pad * span, hi += pad * span;
    const double step = nice_step(hi - lo, target);
    return {std::floor(lo / step + 1e-9) * step, std::ceil(hi / step - 1e-9) * step, step};
}

std::vector<AxisTick> course_ticks() {
    std::vector<AxisTick> t;
    for (int v = 0; v <= 360; v += 45) t.push_back({static_cast<double>(v), course_tick(v)});
    return t;
}

std::string data_attr(const std::string& name, double v) { return fmt::format(" data-{}=\"{}\"", name, svg_data(v)); }

}  // namespace

// ---- 1. the deviation curve ------------------------------------------------------------------------

std::string deviation_curve_svg(const Coefficients& table, std::span<const Observation> observations,
                                const CurvePictureOptions& options) {
    check_observations(observations);
    if (options.limit_deg && (!std::isfinite(*options.limit_deg) || *options.limit_deg <= 0.0 || *options.limit_deg > 90.0))
        throw InputError("the deviation limit must be more than 0° and at most 90°", {}, 0, "limit");
    const std::vector<double> curve = half_degree_curve(table);  // throws DomainError for an unphysical ship

    struct Obs {
        double kk, dev, fit, res;
    };
    std::vector<Obs> obs;
    for (const auto& o : observations) {
        const double fit = rad_to_deg(deviation_on_compass_course(table, deg_to_rad(o.compass_course_deg)));
        obs.push_back({o.compass_course_deg, o.deviation_deg, fit, wrap_180(o.deviation_deg - fit)});
    }
    const bool residual_panel = !obs.empty();

    double lo = *std::min_element(curve.begin(), curve.end()), hi = *std::max_element(curve.begin(), curve.end());
    for (const auto& o : obs) lo = std::min(lo, o.dev), hi = std::max(hi, o.dev);
    if (options.limit_deg) lo = std::min(lo, -*options.limit_deg), hi = std::max(hi, *options.limit_deg);
    lo = std::min(lo, -0.5), hi = std::max(hi, 0.5);
    const auto [y0, y1, ystep] = nice_axis(lo, hi, 0.06);

    const int W = 1000;
    const double left = 96, top = 62, pw = 680, ph = 340;
    const double rtop = top + ph + 62, rph = 130;
    const double bottom_of_charts = residual_panel ? rtop + rph : top + ph;
    const int H = static_cast<int>(bottom_of_charts + 86);
    const std::string title = options.label.title.empty() ? std::string("Deviation curve") : options.label.title;
    SvgDoc doc(W, H, title);
    doc.text(W / 2.0, 30, title, "middle", "font-size=\"17\" font-weight=\"bold\" class=\"title\"");

    const ChartFrame f{left, top, pw, ph, 0, 360, y0, y1};
    std::vector<AxisTick> yt;
    const int dec = tick_decimals(ystep);
    for (double v : ticks_between(y0, y1, ystep)) yt.push_back({v, deviation_tick(v, dec)});
    draw_chart_axes(doc, f, course_ticks(), yt, residual_panel ? "" : "compass course KK, degrees",
                    "deviation \u03b4, degrees (E east, W west)", "curve");
    // Zero line, the limit band.
    doc.line(f.left, f.py(0), f.left + f.width, f.py(0), "#888888", 1);
    std::vector<LegendEntry> legend{{"deviation curve of the table", red, LegendEntry::Symbol::line}};
    if (options.limit_deg) {
        const double L = *options.limit_deg;
        doc.raw(fmt::format("<rect class=\"limit-band\" data-limit=\"{}\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" "
                            "fill=\"{}\" fill-opacity=\"0.10\" clip-path=\"url(#clip-curve)\"/>\n",
                            svg_data(L), svg_coord(f.left), svg_coord(f.py(L)), svg_coord(f.width),
                            svg_coord(f.py(-L) - f.py(L)), green));
        for (double s : {L, -L})
            doc.line(f.left, f.py(s), f.left + f.width, f.py(s), green, 1.2, "stroke-dasharray=\"6 4\" class=\"limit-line\"");
        doc.text(f.left + f.width - 4, f.py(L) - 4, "limit \u00b1" + fmt::format("{:g}\u00b0", L),
                 "end", "font-size=\"11\" fill=\"" + green + "\"");
        legend.push_back({fmt::format("\u00b1{:g}\u00b0 limit", L), green, LegendEntry::Symbol::band});
    }
    // The curve.
    std::vector<double> xs, ys;
    for (int k = 0; k <= 720; ++k) xs.push_back(0.5 * k), ys.push_back(on_grid(curve, k));
    doc.raw(chart_path(f, xs, ys, red, 2.2, "class=\"deviation-curve\"", "curve"));
    doc.raw("<g class=\"curve-samples\">\n");
    for (int k = 0; k <= 720; k += 10)
        doc.raw(fmt::format("<circle class=\"curve-sample\" cx=\"{}\" cy=\"{}\" r=\"0\"{}{}/>\n", svg_coord(f.px(0.5 * k)),
                            svg_coord(f.py(on_grid(curve, k))), data_attr("compass-course", 0.5 * k),
                            data_attr("deviation", on_grid(curve, k))));
    doc.raw("</g>\n");
    // Observations with their stems to the curve.
    if (residual_panel) {
        legend.push_back({"observed (stem: residual to the curve)", dark, LegendEntry::Symbol::circle});
        doc.raw("<g class=\"observations\" clip-path=\"url(#clip-curve)\">\n");
        for (const auto& o : obs) {
            doc.line(f.px(o.kk), f.py(o.fit), f.px(o.kk), f.py(o.dev), dark, 1, "class=\"residual-stem\"");
            doc.raw(marker(LegendEntry::Symbol::circle, f.px(o.kk), f.py(o.dev), 4, dark,
                           "class=\"observation\"" + data_attr("compass-course", o.kk) + data_attr("deviation", o.dev) +
                               data_attr("curve", o.fit) + data_attr("residual", o.res)));
        }
        doc.raw("</g>\n");
        // The residual panel.
        double rmax = 0.1;
        for (const auto& o : obs) rmax = std::max(rmax, std::fabs(o.res));
        const auto [r0, r1, rstep] = nice_axis(-rmax, rmax, 0.08, 4);
        const ChartFrame rf{left, rtop, pw, rph, 0, 360, r0, r1};
        std::vector<AxisTick> rt;
        const int rdec = tick_decimals(rstep);
        for (double v : ticks_between(r0, r1, rstep)) rt.push_back({v, signed_tick(v, rdec)});
        draw_chart_axes(doc, rf, course_ticks(), rt, "compass course KK, degrees", "observed \u2212 curve, \u00b0",
                        "residuals");
        doc.text(rf.left + 6, rf.top - 8, "Residuals: observed deviation minus the curve (easterly positive)", "start",
                 "font-size=\"12\" fill=\"#444444\"");
        doc.line(rf.left, rf.py(0), rf.left + rf.width, rf.py(0), "#888888", 1);
        doc.raw("<g class=\"residuals\" clip-path=\"url(#clip-residuals)\">\n");
        for (const auto& o : obs) {
            doc.line(rf.px(o.kk), rf.py(0), rf.px(o.kk), rf.py(o.res), blue, 3,
                     "class=\"residual-bar\"" + data_attr("compass-course", o.kk) + data_attr("residual", o.res));
            doc.raw(marker(LegendEntry::Symbol::circle, rf.px(o.kk), rf.py(o.res), 3, blue, {}));
        }
        doc.raw("</g>\n");
    }
    draw_legend(doc, W - 10, top, legend);
    // Largest deviation of the curve, for the note.
    long kmax = 0;
    for (long k = 0; k < 720; ++k)
        if (std::fabs(on_grid(curve, k)) > std::fabs(on_grid(curve, kmax))) kmax = k;
    std::string note = coefficient_note(table, options.label);
    doc.text(left + pw / 2, bottom_of_charts + 62, note, "middle", "font-size=\"12\" fill=\"#444444\" class=\"note\"");
    doc.text(left + pw / 2, bottom_of_charts + 78,
             fmt::format("Largest deviation of the curve {} on compass course {}; magnetic course = compass course + "
                         "deviation",
                         format_correction(Correction::from_degrees(on_grid(curve, kmax)), 1),
                         format_course(Course::from_degrees(0.5 * static_cast<double>(kmax)))),
             "middle", "font-size=\"12\" fill=\"#444444\"");
    return doc.finish();
}

// ---- 2. the Napier diagram -------------------------------------------------------------------------

std::string napier_diagram_svg(const Coefficients& table, std::span<const Observation> observations,
                               const NapierPictureOptions& options) {
    check_observations(observations);
    const std::vector<double> curve = half_degree_curve(table);
    double max_dev = 0;
    for (double d : curve) max_dev = std::max(max_dev, std::fabs(d));
    for (const auto& o : observations) max_dev = std::max(max_dev, std::fabs(o.deviation_deg));
    // The deviation scale (degrees each side) and the common scale s (px per degree, both directions).
    const double wdev = std::max(10.0, std::ceil(max_dev * 1.15 / 5.0) * 5.0);
    const double s = wdev <= 10.0 ? 8.0 : std::max(1.0, 80.0 / wdev);
    const double hw = wdev * sin60 * s;          // half-width of a column, px
    const double ext = std::ceil(wdev / 2.0);   // a column is drawn this far (degrees) beyond its ends
    const double col_len = (90.0 + 2.0 * ext) * s;
    const double pitch = 2.0 * hw + 74.0, left0 = 70.0, top = 122.0;
    const int W = static_cast<int>(std::max(880.0, left0 + 4 * pitch + 10));
    const double bottom = top + col_len;
    const int H = static_cast<int>(bottom + 150);
    const std::string title = options.label.title.empty() ? std::string("Napier diagram") : options.label.title;
    SvgDoc doc(W, H, title);
    doc.text(W / 2.0, 30, title, "middle", "font-size=\"17\" font-weight=\"bold\" class=\"title\"");
    doc.text(W / 2.0, 50,
             "Compass \u2192 magnetic: from the compass course along the dotted line to the curve, back along the "
             "plain line. Magnetic \u2192 compass: the other way round.",
             "middle", "font-size=\"12\" fill=\"#444444\"");

    static const char* const points[] = {"N", "NE", "E", "SE", "S", "SW", "W", "NW", "N"};
    for (int j = 0; j < 4; ++j) {
        const double start = 90.0 * j, end = start + 90.0;
        const double xc = left0 + pitch * j + 40.0 + hw;
        const double y0 = top - s * (start - ext);  // y(v) = y0 + s·v
        auto Y = [&](double v) { return y0 + s * v; };
        const std::string clip = fmt::format("napier-{}", j);
        doc.raw(fmt::format("<g class=\"napier-column\" data-course-start=\"{}\" data-course-end=\"{}\" data-centre-x=\"{}\" "
                            "data-y0=\"{}\" data-scale=\"{}\">\n",
                            svg_data(start), svg_data(end), svg_data(xc), svg_data(y0), svg_data(s)));
        doc.raw(fmt::format("<clipPath id=\"clip-{}\"><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/></clipPath>\n", clip,
                            svg_coord(xc - hw), svg_coord(top), svg_coord(2 * hw), svg_coord(col_len)));
        doc.raw(fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#999999\"/>\n",
                            svg_coord(xc - hw), svg_coord(top), svg_coord(2 * hw), svg_coord(col_len)));
        doc.text(xc, top - 50, fmt::format("{}\u2013{}", course_tick(start), course_tick(end)), "middle",
                 "font-weight=\"bold\"");
        doc.text(xc - hw + 3, top - 32, "\u2190 W", "start", "font-size=\"12\"");
        doc.text(xc + hw - 3, top - 32, "E \u2192", "end", "font-size=\"12\"");
        // The dotted and plain lines every 15° of the centre line: slopes ±1/√3 (60° to the vertical).
        std::string g = fmt::format("<g clip-path=\"url(#clip-{})\" stroke-width=\"0.8\">\n", clip);
        const double dy = hw / std::sqrt(3.0);
        for (double v = 15.0 * std::floor((start - ext - wdev) / 15.0); v <= end + ext + wdev; v += 15.0) {
            g += fmt::format("<line class=\"dotted-line\" data-course=\"{}\" x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" "
                             "stroke=\"#5d6d7e\" stroke-dasharray=\"2 3\"/>\n",
                             svg_data(v), svg_coord(xc - hw), svg_coord(Y(v) - dy), svg_coord(xc + hw), svg_coord(Y(v) + dy));
            g += fmt::format("<line class=\"plain-line\" data-course=\"{}\" x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" "
                             "stroke=\"#aab7b8\"/>\n",
                             svg_data(v), svg_coord(xc - hw), svg_coord(Y(v) + dy), svg_coord(xc + hw), svg_coord(Y(v) - dy));
        }
        g += "</g>\n";
        doc.raw(g);
        // The centre line and its graduation (every 1°, longer every 5° and 10°; labels every 10°).
        doc.line(xc, top, xc, bottom, dark, 1.4, "class=\"centre-line\"");
        for (double v = std::ceil(start - ext); v <= end + ext + 1e-9; v += 1.0) {
            const long iv = std::lround(v);
            const double len = iv % 10 == 0 ? 9 : iv % 5 == 0 ? 6 : 3;
            doc.line(xc - len, Y(v), xc + len, Y(v), dark, iv % 10 == 0 ? 1.2 : 0.7,
                     "class=\"centre-tick\"" + data_attr("course", v));
            if (iv % 10 == 0) {
                const bool main = v >= start - 1e-9 && v <= end + 1e-9;
                doc.text(xc - hw - 4, Y(v) + 4, course_tick(wrap_360(v) == 0.0 && v > 0 ? 360.0 : wrap_360(v)), "end",
                         std::string("font-size=\"11\" class=\"course-label\"") + (main ? "" : " fill=\"#999999\""));
            }
            if (iv % 45 == 0 && v >= start - 1e-9 && v <= end + 1e-9)
                doc.text(xc + hw + 4, Y(v) + 4, points[(iv / 45) % 9], "start", "font-size=\"11\" font-weight=\"bold\"");
        }
        // The deviation scale along the dotted line through the column's first course.
        for (double d = -wdev; d <= wdev + 1e-9; d += 1.0) {
            const double px = xc + s * d * sin60, py = Y(start) + s * d * cos60;
            const long id = std::lround(d);
            const double len = id % 5 == 0 ? 4.5 : 2.5;  // perpendicular to the dotted line: (cos60, −sin60)
            doc.line(px - len * cos60, py + len * sin60, px + len * cos60, py - len * sin60, "#5d6d7e", 0.8,
                     "class=\"deviation-scale-tick\"" + data_attr("deviation", d));
            if (id % 5 == 0 && id != 0) {
                const double tx = px + 8 * cos60, ty = py - 8 * sin60;
                doc.text(tx, ty, deviation_tick(d, 0), "middle",
                         fmt::format("font-size=\"10\" fill=\"#5d6d7e\" transform=\"rotate(30 {} {})\"", svg_coord(tx),
                                     svg_coord(ty)));
            }
        }
        // The curve: the points (xc + s·δ·sin60°, y(KK + δ/2)) for KK on the 0.5° grid.
        const long k0 = static_cast<long>(std::floor((start - ext - wdev) * 2.0)), k1 = static_cast<long>(std::ceil((end + ext + wdev) * 2.0));
        std::string d;
        for (long k = k0; k <= k1; ++k) {
            const double kk = 0.5 * static_cast<double>(k), dev = on_grid(curve, k);
            d += k == k0 ? 'M' : 'L';
            d += svg_coord(xc + s * dev * sin60);
            d += ',';
            d += svg_coord(Y(kk + dev * cos60));
            d += ' ';
        }
        doc.raw(fmt::format("<path class=\"napier-curve\" d=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"2\" "
                            "clip-path=\"url(#clip-{})\"/>\n",
                            d, red, clip));
        for (long k = 10 * static_cast<long>(std::ceil(static_cast<double>(k0) / 10.0)); k <= k1; k += 10) {
            const double kk = 0.5 * static_cast<double>(k), dev = on_grid(curve, k), v = kk + dev * cos60;
            if (v < start - ext || v > end + ext) continue;
            doc.raw(fmt::format("<circle class=\"curve-sample\" cx=\"{}\" cy=\"{}\" r=\"0\"{}{}/>\n",
                                svg_coord(xc + s * dev * sin60), svg_coord(Y(v)), data_attr("compass-course", wrap_360(kk)),
                                data_attr("deviation", dev)));
        }
        // Observations, with the residual along the dotted line from the curve's point.
        for (const auto& o : observations) {
            const double fit = rad_to_deg(deviation_on_compass_course(table, deg_to_rad(o.compass_course_deg)));
            for (double shift : {-360.0, 0.0, 360.0}) {
                const double kk = o.compass_course_deg + shift, v = kk + o.deviation_deg * cos60;
                if (v < start - ext || v > end + ext) continue;
                const double x = xc + s * o.deviation_deg * sin60, y = Y(v);
                doc.line(xc + s * fit * sin60, Y(kk + fit * cos60), x, y, dark, 1.2, "class=\"residual\"");
                doc.raw(marker(LegendEntry::Symbol::circle, x, y, 3.6, dark,
                               "class=\"observation\"" + data_attr("compass-course", o.compass_course_deg) +
                                   data_attr("deviation", o.deviation_deg) +
                                   data_attr("residual", wrap_180(o.deviation_deg - fit))));
            }
        }
        doc.raw("</g>\n");
    }
    std::vector<LegendEntry> legend{{"deviation curve of the table", red, LegendEntry::Symbol::line},
                                    {"dotted lines: lay off the deviation (E right, W left)", "#5d6d7e",
                                     LegendEntry::Symbol::dotted},
                                    {"plain lines: back to the centre line", "#aab7b8", LegendEntry::Symbol::line}};
    if (!observations.empty()) legend.push_back({"observed (line: residual to the curve)", dark, LegendEntry::Symbol::circle});
    draw_legend(doc, W - 20, bottom + 16, legend);
    doc.text(20, bottom + 112, coefficient_note(table, options.label), "start",
             "font-size=\"12\" fill=\"#444444\" class=\"note\"");
    doc.text(20, bottom + 130,
             fmt::format("Scale: {:g} px per degree on the centre line and along the dotted lines; lines every 15\u00b0 "
                         "at 60\u00b0 to the centre line",
                         s),
             "start", "font-size=\"12\" fill=\"#444444\"");
    return doc.finish();
}

// ---- 3. accuracy -----------------------------------------------------------------------------------

namespace {
/// accuracy_svg's line_plot style (AccuracyPictureStyle): `binnacle accuracy --plot`.
std::string accuracy_line_plot_svg(const CompassTable& t, const ActualizeErrors& e, bool seed_ship) {
    PlotSeries b{"m\u0394B (exact solution)", {}, {}, "#c0392b", false, false};
    PlotSeries c{"m\u0394C (exact solution)", {}, {}, "#2471a3", false, false};
    PlotSeries b17{"m\u0394B, seed's eq. (17)", {}, {}, "#c0392b", true, false};
    PlotSeries c17{"m\u0394C, seed's eq. (17)", {}, {}, "#2471a3", true, false};
    for (int k = 0; k <= 360; ++k) {
        const CourseAccuracy a = accuracy_on_course(t, k, e);
        b.x.push_back(k), b.y.push_back(a.m_dB);
        c.x.push_back(k), c.y.push_back(a.m_dC);
        b17.x.push_back(k), b17.y.push_back(a.m_dB_eq17);
        c17.x.push_back(k), c17.y.push_back(a.m_dC_eq17);
    }
    PlotAxes ax;
    ax.title = "Standard errors of \u0394B and \u0394C against the compass course (the seed's Fig. 1)";
    ax.x_label = "compass course KK, degrees";
    ax.y_label = "standard error, degrees";
    ax.x_min = 0, ax.x_max = 360, ax.x_tick = 45;
    ax.y_min = 0;
    double top = 0;
    for (double v : b.y) top = std::max(top, v);
    for (double v : c.y) top = std::max(top, v);
    ax.y_max = std::ceil(top * 1.3 / 0.2) * 0.2;  // headroom for the legend
    ax.note = fmt::format("m\u03b4 = {:g}\u00b0, mHk/Hk = {:g} %, mH/H = {:g} %, m\u03bb/\u03bb = {:g} %{}", e.m_delta_deg,
                          100 * e.m_hk, 100 * e.m_h, 100 * e.m_lambda,
                          seed_ship ? "; H_k \u2248 H, \u03bb \u2248 1 as in the seed" : "; the table's ship");
    std::vector<PlotSeries> s{b, c};
    if (!seed_ship) s.push_back(b17), s.push_back(c17);
    return render_line_plot(ax, s);
}
}  // namespace

std::string accuracy_svg(const CompassTable& table, const ActualizeErrors& e, const AccuracyPictureOptions& options) {
    if (options.style == AccuracyPictureStyle::line_plot) return accuracy_line_plot_svg(table, e, options.seed_ship);
    if (options.observed_course_deg)
        if (!std::isfinite(*options.observed_course_deg) || *options.observed_course_deg < 0 || *options.observed_course_deg > 360)
            throw InputError("the observed compass course must be a finite number in 0…360°", {}, 0, "course");
    std::vector<CourseAccuracy> acc;
    for (int k = 0; k <= 360; ++k) acc.push_back(accuracy_on_course(table, k == 360 ? 0.0 : k, e));
    acc.back().compass_course_deg = 360;
    double top_value = 0;
    for (const auto& a : acc) top_value = std::max({top_value, a.m_dB, a.m_dC, a.m_dB_eq16, a.m_dC_eq16});
    const BestCourses best = best_courses(table, e);
    if (!(top_value > 0)) top_value = 1;
    const double ystep = nice_step(top_value * 1.15, 6);
    const double ymax = std::ceil(top_value * 1.15 / ystep - 1e-9) * ystep;

    const int W = 1000, H = 560;
    const double left = 96, top = 62, pw = 680, ph = 380;
    const std::string title = options.title.empty()
                                  ? std::string("Standard errors of \u0394B and \u0394C by compass course (the seed's Fig. 1)")
                                  : options.title;
    SvgDoc doc(W, H, title);
    doc.text(W / 2.0, 30, title, "middle", "font-size=\"17\" font-weight=\"bold\" class=\"title\"");
    const ChartFrame f{left, top, pw, ph, 0, 360, 0, ymax};
    std::vector<AxisTick> yt;
    const int dec = tick_decimals(ystep);
    for (double v : ticks_between(0, ymax, ystep)) yt.push_back({v, fmt::format("{:.{}f}\u00b0", v, dec)});
    draw_chart_axes(doc, f, course_ticks(), yt, "compass course KK, degrees", "standard error, degrees", "accuracy");

    struct Series {
        const char* key;
        std::string label, color;
        bool dashed;
        double CourseAccuracy::*member;
    };
    const std::vector<Series> series{
        {"m_dB", "m\u0394B, first order through the exact solution", red, false, &CourseAccuracy::m_dB},
        {"m_dC", "m\u0394C, first order through the exact solution", blue, false, &CourseAccuracy::m_dC},
        {"m_dB_eq16", "m\u0394B, the seed's eq. (16)", red, true, &CourseAccuracy::m_dB_eq16},
        {"m_dC_eq16", "m\u0394C, the seed's eq. (16)", blue, true, &CourseAccuracy::m_dC_eq16}};
    std::vector<LegendEntry> legend;
    for (const auto& sr : series) {
        std::vector<double> xs, ys;
        for (const auto& a : acc) xs.push_back(a.compass_course_deg), ys.push_back(a.*sr.member);
        doc.raw(chart_path(f, xs, ys, sr.color, sr.dashed ? 1.6 : 2.2,
                           std::string("class=\"accuracy-curve\" data-series=\"") + sr.key + "\"" +
                               (sr.dashed ? " stroke-dasharray=\"8 5\"" : ""),
                           "accuracy"));
        doc.raw(fmt::format("<g class=\"accuracy-samples\" data-series=\"{}\">\n", sr.key));
        for (std::size_t k = 0; k < acc.size(); k += 5)
            doc.raw(fmt::format("<circle class=\"accuracy-sample\" data-series=\"{}\" cx=\"{}\" cy=\"{}\" r=\"0\"{}{}/>\n",
                                sr.key, svg_coord(f.px(acc[k].compass_course_deg)), svg_coord(f.py(acc[k].*sr.member)),
                                data_attr("compass-course", acc[k].compass_course_deg), data_attr("value", acc[k].*sr.member)));
        doc.raw("</g>\n");
        legend.push_back({sr.label, sr.color, sr.dashed ? LegendEntry::Symbol::dashed : LegendEntry::Symbol::line});
    }
    // The best courses.
    struct Best {
        const char* kind;
        double course, value;
        std::string color, text;
    };
    const std::vector<Best> bests{
        {"balanced", best.balanced_course_deg, best.balanced_m_deg, green, "B and C"},
        {"B", best.best_B_course_deg, best.best_B_m_deg, red, "B"},
        {"C", best.best_C_course_deg, best.best_C_m_deg, blue, "C"}};
    for (const auto& b : bests) {
        const double x = f.px(b.course), y = f.py(b.value);
        doc.raw(fmt::format("<g class=\"best-course\" data-kind=\"{}\"{}{}>\n", b.kind, data_attr("compass-course", b.course),
                            data_attr("value", b.value)));
        doc.raw(fmt::format("<title>best course for {}: {} ({:.2f}\u00b0)</title>\n", b.text,
                            format_course(Course::from_degrees(b.course)), b.value));
        doc.raw(marker(LegendEntry::Symbol::triangle, x, y + 9, 5, b.color, {}));
        doc.text(x, y + 27, b.text, "middle", fmt::format("font-size=\"11\" fill=\"{}\"", b.color));
        doc.raw("</g>\n");
    }
    legend.push_back({"best courses (\u25b2)", green, LegendEntry::Symbol::triangle});
    // The observed course.
    if (options.observed_course_deg) {
        const double kk = *options.observed_course_deg;
        const CourseAccuracy a = accuracy_on_course(table, kk == 360 ? 0.0 : kk, e);
        doc.raw(fmt::format("<g class=\"observed-course\"{}{}{}>\n", data_attr("compass-course", kk), data_attr("m-db", a.m_dB),
                            data_attr("m-dc", a.m_dC)));
        doc.line(f.px(kk), f.top, f.px(kk), f.top + f.height, "#6c3483", 1.5, "stroke-dasharray=\"3 3\"");
        doc.raw(marker(LegendEntry::Symbol::open_circle, f.px(kk), f.py(a.m_dB), 5, red, {}));
        doc.raw(marker(LegendEntry::Symbol::open_circle, f.px(kk), f.py(a.m_dC), 5, blue, {}));
        const bool right_half = kk > 250;
        doc.text(f.px(kk) + (right_half ? -6 : 6), f.top + 16,
                 fmt::format("observed {}: m\u0394B {:.2f}\u00b0, m\u0394C {:.2f}\u00b0",
                             format_course(Course::from_degrees(kk)), a.m_dB, a.m_dC),
                 right_half ? "end" : "start", "font-size=\"12\" fill=\"#6c3483\"");
        doc.raw("</g>\n");
        legend.push_back({"the observed course", "#6c3483", LegendEntry::Symbol::open_circle});
    }
    const double lh = draw_legend(doc, W - 10, top, legend);
    // The best courses in words, under the legend.
    double ty = top + lh + 22;
    doc.text(W - 206, ty, "Best courses:", "start", "font-size=\"12\" font-weight=\"bold\"");
    for (const auto& line :
         {fmt::format("B and C: {} (both \u2264 {:.2f}\u00b0)", format_course(Course::from_degrees(best.balanced_course_deg)),
                      best.balanced_m_deg),
          fmt::format("B alone: {} ({:.2f}\u00b0)", format_course(Course::from_degrees(best.best_B_course_deg)), best.best_B_m_deg),
          fmt::format("C alone: {} ({:.2f}\u00b0)", format_course(Course::from_degrees(best.best_C_course_deg)),
                      best.best_C_m_deg)}) {
        ty += 17;
        doc.text(W - 206, ty, line, "start", "font-size=\"12\" class=\"best-course-text\"");
    }
    std::string note = fmt::format("m\u03b4 {:g}\u00b0, mHk {:g} %, mH {:g} %, m\u03bb {:g} %;  table \u03bb {:.3f}", e.m_delta_deg,
                                   100 * e.m_hk, 100 * e.m_h, 100 * e.m_lambda, table.lambda);
    if (!options.note.empty()) {
        note += "  \u2014  ";
        note += options.note;
    }
    doc.text(left + pw / 2, H - 40, note, "middle", "font-size=\"12\" fill=\"#444444\" class=\"note\"");
    doc.text(left + pw / 2, H - 22,
             "Solid: propagated through the exact solution (eqs. (3), (6), (8)); dashed: eq. (16), \u03b4 \u2248 0 in the "
             "derivatives",
             "middle", "font-size=\"12\" fill=\"#444444\"");
    return doc.finish();
}

// ---- 4. history ------------------------------------------------------------------------------------

namespace {

/// Days since 1970-01-01 of the first day of month index mi = 12·year + (month − 1).
long days_of_month_index(long mi) {
    return static_cast<long>(
        calendar::days_from_civil(mi / 12, static_cast<unsigned>(mi % 12 + 1), 1).time_since_epoch().count());
}

long month_index_of(long days) {
    const calendar::CivilDate date = calendar::civil_from_days(days);
    return static_cast<long>(12 * date.year + date.month - 1);
}

std::vector<AxisTick> date_ticks(double d0, double d1) {
    const long m0 = month_index_of(static_cast<long>(std::floor(d0))), m1 = month_index_of(static_cast<long>(std::ceil(d1)));
    for (long step : {1L, 2L, 3L, 6L, 12L, 24L, 60L, 120L, 240L}) {
        std::vector<AxisTick> t;
        for (long mi = (m0 + step - 1) / step * step; mi <= m1 + 1; mi += step) {
            const double d = static_cast<double>(days_of_month_index(mi));
            if (d < d0 || d > d1) continue;
            t.push_back({d, step >= 12 ? fmt::format("{}", mi / 12) : fmt::format("{}-{:02d}", mi / 12, mi % 12 + 1)});
        }
        if (t.size() <= 6) return t;
    }
    return {};
}

}  // namespace

std::string history_svg(const std::vector<Adjustment>& adjustments, const std::vector<Actualization>& actualizations,
                        const HistoryPictureOptions& options) {
    struct Point {
        long day;
        bool adjustment;
        std::string date;
        double B, C;
        std::optional<double> seB, seC;
        double dB = 0, dC = 0;
    };
    std::vector<Point> pts;
    struct Table {
        long day;
        double B, C;
    };
    std::vector<Table> tables;
    for (const auto& a : adjustments) {
        const long day = days_from_iso_date(a.date, "date");
        require_finite(a.B, "an adjustment's B", "B");
        require_finite(a.C, "an adjustment's C", "C");
        for (const auto& se : {a.se_B, a.se_C})
            if (se && (!std::isfinite(*se) || *se < 0))
                throw InputError("a standard error must be a finite number ≥ 0", {}, 0, "se");
        pts.push_back({day, true, a.date, a.B, a.C, a.se_B, a.se_C, 0.0, 0.0});
        tables.push_back({day, a.B, a.C});
    }
    for (const auto& a : actualizations) {
        const long day = days_from_iso_date(a.date, "date");
        require_finite(a.B, "an actualization's B", "B");
        require_finite(a.C, "an actualization's C", "C");
        for (const auto& se : {a.m_dB, a.m_dC})
            if (se && (!std::isfinite(*se) || *se < 0))
                throw InputError("a standard error must be a finite number ≥ 0", {}, 0, "m_dB");
        pts.push_back({day, false, a.date, a.B, a.C, a.m_dB, a.m_dC, a.dB, a.dC});
    }
    // Date order; on one date the adjustment first (the table it sets is what a later check compares with).
    std::stable_sort(pts.begin(), pts.end(), [](const Point& x, const Point& y) {
        return x.day != y.day ? x.day < y.day : (x.adjustment && !y.adjustment);
    });
    std::stable_sort(tables.begin(), tables.end(), [](const Table& x, const Table& y) { return x.day < y.day; });

    const std::string title = options.title.empty() ? std::string("History of B and C") : options.title;
    const int W = 1000;
    const double left = 96, top = 62, pw = 680, ph = 210, gap = 36;
    const int H = static_cast<int>(top + 2 * ph + gap + 100);
    SvgDoc doc(W, H, title);
    doc.text(W / 2.0, 30, title, "middle", "font-size=\"17\" font-weight=\"bold\" class=\"title\"");
    if (pts.empty()) {
        doc.raw(fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"#f8f9f9\" stroke=\"#999999\"/>\n",
                            svg_coord(left), svg_coord(top), svg_coord(pw), svg_coord(2 * ph + gap)));
        doc.text(left + pw / 2, top + ph + gap / 2, "No full adjustment or actualization recorded for this compass", "middle",
                 "font-size=\"16\" class=\"no-history\"");
        doc.text(left + pw / 2, top + ph + gap / 2 + 24, "(binnacle swing record, then binnacle actualize --vessel …)", "middle",
                 "font-size=\"12\" fill=\"#444444\"");
        if (!options.note.empty())
            doc.text(left + pw / 2, H - 30, options.note, "middle", "font-size=\"12\" fill=\"#444444\" class=\"note\"");
        return doc.finish();
    }
    const double first = static_cast<double>(pts.front().day), last = static_cast<double>(pts.back().day);
    const double pad = last > first ? std::max(30.0, 0.06 * (last - first)) : 183.0;
    const double x0 = first - pad, x1 = last + pad;
    const std::vector<AxisTick> xt = date_ticks(x0, x1);
    std::vector<AxisTick> xt_grid = xt;
    for (auto& t : xt_grid) t.label.clear();

    const char* const names[2] = {"B", "C"};
    const std::string colors[2] = {red, blue};
    for (int panel = 0; panel < 2; ++panel) {
        auto value = [&](const Point& p) { return panel == 0 ? p.B : p.C; };
        auto se = [&](const Point& p) { return panel == 0 ? p.seB : p.seC; };
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (const auto& p : pts) {
            const double m = se(p).value_or(0.0);
            lo = std::min(lo, value(p) - m), hi = std::max(hi, value(p) + m);
        }
        lo = std::min(lo, 0.0), hi = std::max(hi, 0.0);
        if (hi - lo < 1.0) lo -= 0.5, hi += 0.5;
        const auto [y0, y1, ystep] = nice_axis(lo, hi, 0.08, 5);
        const double ptop = top + panel * (ph + gap);
        const ChartFrame f{left, ptop, pw, ph, x0, x1, y0, y1};
        std::vector<AxisTick> yt;
        const int dec = tick_decimals(ystep);
        for (double v : ticks_between(y0, y1, ystep)) yt.push_back({v, signed_tick(v, dec)});
        const std::string id = names[panel];
        draw_chart_axes(doc, f, panel == 1 ? xt : xt_grid, yt, panel == 1 ? "date" : "",
                        fmt::format("{}, degrees", names[panel]), id);
        doc.line(f.left, f.py(0), f.left + f.width, f.py(0), "#888888", 1);
        doc.text(f.left + 6, f.top + 16, panel == 0 ? "B: semicircular, fore-and-aft" : "C: semicircular, athwartships",
                 "start", "font-size=\"12\" font-weight=\"bold\"");
        // The table's B_T / C_T: a step line over each adjustment period.
        std::string g = fmt::format("<g class=\"table-references\" clip-path=\"url(#clip-{})\">\n", id);
        for (std::size_t i = 0; i < tables.size(); ++i) {
            const double from = static_cast<double>(tables[i].day);
            const double to = i + 1 < tables.size() ? static_cast<double>(tables[i + 1].day) : x1;
            const double v = panel == 0 ? tables[i].B : tables[i].C;
            g += fmt::format("<line class=\"table-reference\" data-coefficient=\"{}\" data-from=\"{}\" data-to=\"{}\"{} "
                             "x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{}\" stroke-width=\"1.4\" "
                             "stroke-dasharray=\"6 4\"/>\n",
                             id, iso_date_from_days(tables[i].day),
                             i + 1 < tables.size() ? iso_date_from_days(tables[i + 1].day) : std::string(""),
                             data_attr("value", v), svg_coord(f.px(from)), svg_coord(f.py(v)), svg_coord(f.px(to)),
                             svg_coord(f.py(v)), colors[panel]);
            if (i + 1 < tables.size()) {
                const double next = panel == 0 ? tables[i + 1].B : tables[i + 1].C;
                g += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"{3}\" stroke-width=\"1\" "
                                 "stroke-dasharray=\"2 3\"/>\n",
                                 svg_coord(f.px(to)), svg_coord(f.py(v)), svg_coord(f.py(next)), colors[panel]);
            }
        }
        g += "</g>\n";
        doc.raw(g);
        // The points, in date order.
        for (const auto& p : pts) {
            const double x = f.px(static_cast<double>(p.day)), v = value(p), y = f.py(v);
            std::string attrs = fmt::format(" data-kind=\"{}\" data-coefficient=\"{}\" data-date=\"{}\"{}",
                                            p.adjustment ? "adjustment" : "actualization", id, p.date, data_attr("value", v));
            if (se(p)) attrs += data_attr("se", *se(p));
            doc.raw(fmt::format("<g class=\"history-point\"{}>\n", attrs));
            std::string tip = fmt::format("{} {}: {} {}", p.date, p.adjustment ? "full adjustment" : "actualization", id,
                                          signed_deg(v));
            if (se(p)) tip += fmt::format(" \u00b1 {:.2f}\u00b0", *se(p));
            if (!p.adjustment) tip += fmt::format(" (correction d{} {})", id, signed_deg(panel == 0 ? p.dB : p.dC));
            doc.raw("<title>" + xml_escape(tip) + "</title>\n");
            if (se(p) && *se(p) > 0) {
                const double ya = f.py(v - *se(p)), yb = f.py(v + *se(p));
                doc.line(x, ya, x, yb, colors[panel], 1.2,
                         "class=\"error-bar\"" + data_attr("low", v - *se(p)) + data_attr("high", v + *se(p)));
                doc.line(x - 4, ya, x + 4, ya, colors[panel], 1.2);
                doc.line(x - 4, yb, x + 4, yb, colors[panel], 1.2);
            }
            doc.raw(marker(p.adjustment ? LegendEntry::Symbol::square : LegendEntry::Symbol::open_circle, x, y,
                           p.adjustment ? 4.5 : 4.5, colors[panel], {}));
            doc.raw("</g>\n");
        }
    }
    int n_adj = 0, n_act = 0;
    for (const auto& p : pts) (p.adjustment ? n_adj : n_act) += 1;
    draw_legend(doc, W - 10, top,
                {{"full adjustment (\u00b1 std. error)", dark, LegendEntry::Symbol::square},
                 {"actualization (\u00b1 m\u0394B, m\u0394C)", dark, LegendEntry::Symbol::open_circle},
                 {"table's B_T, C_T (per adjustment)", dark, LegendEntry::Symbol::dashed}});
    std::string note = fmt::format("{} full adjustment{}, {} actualization{}, {} to {}", n_adj, n_adj == 1 ? "" : "s", n_act,
                                   n_act == 1 ? "" : "s", pts.front().date, pts.back().date);
    if (!options.note.empty()) {
        note += "  \u2014  ";
        note += options.note;
    }
    doc.text(left + pw / 2, H - 22, note, "middle", "font-size=\"12\" fill=\"#444444\" class=\"note\"");
    return doc.finish();
}

}  // namespace binnacle

// ---- 5. the velocity circle of a GNSS swing --------------------------------------------------------

namespace binnacle {

namespace {

/// (east, north) of a unit vector at a direction in degrees true.
std::array<double, 2> unit_deg(double deg) { return {std::sin(deg_to_rad(deg)), std::cos(deg_to_rad(deg))}; }

/// The exaggeration that makes the largest residual about a tenth of the radius: 1, 2 or 5 × 10ⁿ, ≥ 1.
double auto_exaggeration(double largest_kn, double radius_kn) {
    if (!(largest_kn > 0)) return 1.0;
    const double want = 0.1 * radius_kn / largest_kn;
    if (want <= 1.0) return 1.0;
    const double p = std::pow(10.0, std::floor(std::log10(want)));
    for (double m : {5.0, 2.0, 1.0})
        if (m * p <= want) return std::min(1000.0, m * p);
    return p;
}

std::string knots_text(double v) { return format_number(v, 2) + " kn"; }

}  // namespace

std::string velocity_circle_svg(const GnssSwing& sw, const std::vector<GnssLeg>& legs,
                                const VelocityCirclePictureOptions& options) {
    if (legs.size() != sw.legs.size())
        throw InputError(fmt::format("the picture needs the {} legs the swing was fitted to, got {}", sw.legs.size(),
                                     legs.size()),
                         {}, 0, "legs");
    if (options.residual_exaggeration &&
        !(std::isfinite(*options.residual_exaggeration) && *options.residual_exaggeration > 0 &&
          *options.residual_exaggeration <= 1000))
        throw InputError("the residual exaggeration must be more than 0 and at most 1000", {}, 0, "exaggeration");
    const double ce = sw.current.east_kn, cn = sw.current.north_kn, V = sw.speed_kn;
    require_finite(ce, "the current", "current");
    require_finite(cn, "the current", "current");
    if (!(std::isfinite(V) && V > 0)) throw InputError("the speed through the water must be positive", {}, 0, "speed");

    struct Leg {
        double kk, ge, gn, psi, psi_fit, dev, fit, res, m_dev, drift;
        double ee, en;        // the residual g − ĝ, kn
        double along, across; // 1-σ of g along and across the COG
        double cog, sog;
        bool flagged;
        long line;
        std::string note;
    };
    std::vector<Leg> L;
    double largest = 0;
    for (std::size_t i = 0; i < legs.size(); ++i) {
        const GnssLeg& in = legs[i];
        const GnssLegResult& r = sw.legs[i];
        require_finite(in.cog_deg, "a leg's COG", "cog");
        require_finite(in.sog_kn, "a leg's SOG", "sog");
        Leg l{};
        l.kk = r.compass_course_deg, l.cog = in.cog_deg, l.sog = in.sog_kn;
        const auto g = unit_deg(in.cog_deg);
        l.ge = in.sog_kn * g[0], l.gn = in.sog_kn * g[1];
        l.psi = r.true_heading_deg, l.psi_fit = wrap_360(r.true_heading_deg - r.residual_deg);
        l.dev = r.deviation_deg, l.fit = r.fitted_deg, l.res = r.residual_deg, l.m_dev = r.m_deviation_deg;
        l.drift = r.drift_angle_deg;
        const auto u = unit_deg(l.psi_fit);
        l.ee = l.ge - (ce + V * u[0]), l.en = l.gn - (cn + V * u[1]);
        const GnssLegVelocityError e = leg_velocity_error(in, options.swing_options);
        l.along = e.along_kn, l.across = e.across_kn;
        l.flagged = r.flagged, l.line = r.line != 0 ? r.line : in.line, l.note = in.note;
        largest = std::max(largest, std::hypot(l.ee, l.en));
        L.push_back(l);
    }
    const double k = options.residual_exaggeration.value_or(auto_exaggeration(largest, V));

    // The plane: the circle, the origin and the legs, square, on nice ticks.
    double x0 = std::min({0.0, ce - V}), x1 = std::max({0.0, ce + V});
    double y0 = std::min({0.0, cn - V}), y1 = std::max({0.0, cn + V});
    for (const auto& l : L) x0 = std::min(x0, l.ge), x1 = std::max(x1, l.ge), y0 = std::min(y0, l.gn), y1 = std::max(y1, l.gn);
    const double pad = 0.16 * std::max(x1 - x0, y1 - y0);  // room for the course labels beyond the circle
    x0 -= pad, x1 += pad, y0 -= pad, y1 += pad;
    const double step = nice_step(std::max(x1 - x0, y1 - y0), 8);
    x0 = std::floor(x0 / step) * step, x1 = std::ceil(x1 / step) * step;
    y0 = std::floor(y0 / step) * step, y1 = std::ceil(y1 / step) * step;
    const double span = std::max(x1 - x0, y1 - y0);
    // Centre the smaller range in the square, on whole steps.
    const double xgrow = std::floor((span - (x1 - x0)) / step / 2) * step, ygrow = std::floor((span - (y1 - y0)) / step / 2) * step;
    x0 -= xgrow, x1 = x0 + span, y0 -= ygrow, y1 = y0 + span;

    const int W = 1090;
    const double left = 96, top = 70, side = 560;
    const double dtop = top + side + 78, dph = 200, dpw = 680;
    const int H = static_cast<int>(dtop + dph + 96);
    const std::string title = options.title.empty() ? std::string("GNSS swing: the velocity circle") : options.title;
    SvgDoc doc(W, H, title);
    doc.text(W / 2.0, 30, title, "middle", "font-size=\"17\" font-weight=\"bold\" class=\"title\"");
    doc.raw(fmt::format("<defs><marker id=\"arrow-current\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" markerWidth=\"8\" "
                        "markerHeight=\"8\" orient=\"auto-start-reverse\"><path d=\"M0,0 L10,5 L0,10 Z\" fill=\"{}\"/></marker>"
                        "<marker id=\"arrow-residual\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" markerWidth=\"6\" "
                        "markerHeight=\"6\" markerUnits=\"userSpaceOnUse\" orient=\"auto-start-reverse\"><path d=\"M0,0 L10,5 L0,10 Z\" fill=\"{}\"/></marker>"
                        "</defs>\n",
                        green, blue));
    const ChartFrame f{left, top, side, side, x0, x1, y0, y1};
    const double scale = side / span;  // px per knot, both directions
    std::vector<AxisTick> xt, yt;
    const int dec = tick_decimals(step);
    for (double v : ticks_between(x0, x1, step)) xt.push_back({v, format_number(v, dec)});
    for (double v : ticks_between(y0, y1, step)) yt.push_back({v, format_number(v, dec)});
    draw_chart_axes(doc, f, xt, yt, "east, knots (ground velocity)", "north, knots", "velocity");
    doc.text(f.left + side - 8, f.top + 20, "N \u2191", "end", "font-size=\"14\" font-weight=\"bold\"");
    doc.line(f.left, f.py(0), f.left + side, f.py(0), "#bbbbbb", 1);
    doc.line(f.px(0), f.top, f.px(0), f.top + side, "#bbbbbb", 1);

    doc.raw("<g clip-path=\"url(#clip-velocity)\">\n");
    doc.raw(fmt::format("<circle class=\"velocity-circle\" cx=\"{}\" cy=\"{}\" r=\"{}\"{}{}{} fill=\"none\" stroke=\"{}\" "
                        "stroke-width=\"2\"/>\n",
                        svg_coord(f.px(ce)), svg_coord(f.py(cn)), svg_coord(V * scale), data_attr("east-kn", ce),
                        data_attr("north-kn", cn), data_attr("radius-kn", V), red));
    // The legs: heading lines, ellipses, the measured velocity, the residual arrows.
    doc.raw(fmt::format("<g class=\"residuals\"{}>\n", data_attr("exaggeration", k)));
    for (const auto& l : L) {
        const std::string colour = l.flagged ? red : dark;
        doc.raw(fmt::format("<g class=\"leg\"{}{}{}{}{}{}{} data-flagged=\"{}\">\n", data_attr("line", static_cast<double>(l.line)),
                            data_attr("compass-course", l.kk), data_attr("cog", l.cog), data_attr("sog", l.sog),
                            data_attr("true-heading", l.psi), data_attr("deviation", l.dev), data_attr("residual", l.res),
                            l.flagged ? "true" : "false"));
        std::string tip = fmt::format("compass course {}: COG {}, SOG {}; true heading {}, deviation {} (residual {})",
                                      course_tick(l.kk), format_course(Course::from_degrees(l.cog)), knots_text(l.sog),
                                      format_course(Course::from_degrees(l.psi)),
                                      format_correction(Correction::from_degrees(l.dev), 2), signed_deg(l.res));
        if (!l.note.empty()) tip += "; " + l.note;
        doc.raw("<title>" + xml_escape(tip) + "</title>\n");
        // The heading line from the centre, to the farther of the circle and the leg's point, and its label.
        const auto u = unit_deg(l.psi);
        const double reach = std::max(V, std::hypot(l.ge - ce, l.gn - cn));
        doc.line(f.px(ce), f.py(cn), f.px(ce + reach * u[0]), f.py(cn + reach * u[1]), "#7f8c8d", 1,
                 "class=\"heading-line\" stroke-dasharray=\"4 3\"" + data_attr("true-heading", l.psi));
        const double lab = reach + 18.0 / scale;
        const double lx = f.px(ce + lab * u[0]), ly = f.py(cn + lab * u[1]) + 4;
        doc.text(lx, ly, course_tick(l.kk), u[0] > 0.3 ? "start" : u[0] < -0.3 ? "end" : "middle",
                 "font-size=\"11\" class=\"course-label\" fill=\"" + colour + "\"");
        // The 1-σ ellipse about the measured velocity: semi-axes along and across the COG.
        doc.raw(fmt::format("<ellipse class=\"leg-ellipse\" cx=\"{}\" cy=\"{}\" rx=\"{}\" ry=\"{}\" "
                            "transform=\"rotate({} {} {})\"{}{} fill=\"{}\" fill-opacity=\"0.15\" stroke=\"{}\" "
                            "stroke-width=\"0.8\"/>\n",
                            svg_coord(f.px(l.ge)), svg_coord(f.py(l.gn)), svg_coord(l.across * scale),
                            svg_coord(l.along * scale), svg_coord(l.cog), svg_coord(f.px(l.ge)), svg_coord(f.py(l.gn)),
                            data_attr("along-kn", l.along), data_attr("across-kn", l.across), colour, colour));
        doc.raw(marker(LegendEntry::Symbol::circle, f.px(l.ge), f.py(l.gn), 3.6, colour,
                       "class=\"leg-velocity\"" + data_attr("east-kn", l.ge) + data_attr("north-kn", l.gn)));
        // The residual, exaggerated, from the fitted point on the circle.
        const auto uf = unit_deg(l.psi_fit);
        const double fe = ce + V * uf[0], fn = cn + V * uf[1];
        doc.raw(marker(LegendEntry::Symbol::open_circle, f.px(fe), f.py(fn), 2.5, blue, "class=\"fitted-point\""));
        doc.line(f.px(fe), f.py(fn), f.px(fe + k * l.ee), f.py(fn + k * l.en), blue, 1.8,
                 "class=\"residual-arrow\" marker-end=\"url(#arrow-residual)\"" + data_attr("east-kn", l.ee) +
                     data_attr("north-kn", l.en));
        doc.raw("</g>\n");
    }
    doc.raw("</g>\n");
    // The origin and the current vector.
    doc.raw(marker(LegendEntry::Symbol::square, f.px(0), f.py(0), 3.5, dark, "class=\"origin\""));
    doc.text(f.px(0) - 6, f.py(0) + 16, "0", "end", "font-size=\"11\"");
    const std::string current_label =
        fmt::format("current {} {}", format_course(Course::from_degrees(sw.current.set_deg), 0), knots_text(sw.current.drift_kn)) +
        (sw.current.drift_sd_kn && sw.current.set_sd_deg
             ? fmt::format(" (\u00b1{:.0f}\u00b0, \u00b1{:.2f} kn)", *sw.current.set_sd_deg, *sw.current.drift_sd_kn)
             : std::string());
    if (std::hypot(ce, cn) * scale > 1.0)
        doc.line(f.px(0), f.py(0), f.px(ce), f.py(cn), green, 2.4,
                 "class=\"current-vector\" marker-end=\"url(#arrow-current)\"" + data_attr("set", sw.current.set_deg) +
                     data_attr("drift-kn", sw.current.drift_kn));
    else
        doc.raw(fmt::format("<line class=\"current-vector\" x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{1}\"{2}{3}/>\n",
                            svg_coord(f.px(0)), svg_coord(f.py(0)), data_attr("set", sw.current.set_deg),
                            data_attr("drift-kn", sw.current.drift_kn)));
    doc.raw(marker(LegendEntry::Symbol::circle, f.px(ce), f.py(cn), 3, red, "class=\"circle-centre\""));
    doc.text(f.px(ce) + 8, f.py(cn) - 8, current_label, "start",
             "font-size=\"12\" font-weight=\"bold\" class=\"current-label\" fill=\"" + green + "\"");
    doc.raw("</g>\n");

    std::vector<LegendEntry> legend{
        {fmt::format("circle: speed through the water {}", knots_text(V)), red, LegendEntry::Symbol::line},
        {"current: origin \u2192 centre", green, LegendEntry::Symbol::line},
        {"leg: mean ground velocity (COG, SOG), 1-\u03c3 ellipse", dark, LegendEntry::Symbol::circle},
        {"dashed: the leg's true heading, from the centre", "#7f8c8d", LegendEntry::Symbol::dashed},
        {fmt::format("residual from the fitted point, \u00d7{:g}", k), blue, LegendEntry::Symbol::line},
    };
    if (std::any_of(L.begin(), L.end(), [](const Leg& l) { return l.flagged; }))
        legend.push_back({"flagged leg: does not fit the circle", red, LegendEntry::Symbol::circle});
    draw_legend(doc, W - 10, top, legend);
    doc.text(f.left + side + 24, top + 190, fmt::format("Scale: {:.1f} px per knot, both axes", scale), "start",
             "font-size=\"12\" fill=\"#444444\"");

    // The deviations panel.
    const std::vector<double> curve = half_degree_curve(sw.swing.coefficients);
    double lo = *std::min_element(curve.begin(), curve.end()), hi = *std::max_element(curve.begin(), curve.end());
    for (const auto& l : L) {
        lo = std::min({lo, l.dev - l.m_dev, l.dev + l.drift}), hi = std::max({hi, l.dev + l.m_dev, l.dev + l.drift});
    }
    lo = std::min(lo, -0.5), hi = std::max(hi, 0.5);
    const auto [d0, d1, dstep] = nice_axis(lo, hi, 0.06, 5);
    const ChartFrame df{left, dtop, dpw, dph, 0, 360, d0, d1};
    std::vector<AxisTick> dt;
    const int ddec = tick_decimals(dstep);
    for (double v : ticks_between(d0, d1, dstep)) dt.push_back({v, deviation_tick(v, ddec)});
    draw_chart_axes(doc, df, course_ticks(), dt, "compass course KK, degrees", "deviation \u03b4, degrees", "deviations");
    doc.text(df.left + 6, df.top - 8, "The legs' deviations (true heading from the circle) and the fitted curve", "start",
             "font-size=\"12\" fill=\"#444444\"");
    doc.line(df.left, df.py(0), df.left + dpw, df.py(0), "#888888", 1);
    std::vector<double> xs, ys;
    for (int i = 0; i <= 720; ++i) xs.push_back(0.5 * i), ys.push_back(on_grid(curve, i));
    doc.raw(chart_path(df, xs, ys, red, 2, "class=\"deviation-curve\"", "deviations"));
    doc.raw("<g class=\"curve-samples\">\n");
    for (int i = 0; i <= 720; i += 10)
        doc.raw(fmt::format("<circle class=\"curve-sample\" cx=\"{}\" cy=\"{}\" r=\"0\"{}{}/>\n", svg_coord(df.px(0.5 * i)),
                            svg_coord(df.py(on_grid(curve, i))), data_attr("compass-course", 0.5 * i),
                            data_attr("deviation", on_grid(curve, i))));
    doc.raw("</g>\n<g class=\"leg-deviations\" clip-path=\"url(#clip-deviations)\">\n");
    for (const auto& l : L) {
        const std::string colour = l.flagged ? red : dark;
        const double x = df.px(l.kk);
        doc.raw(marker(LegendEntry::Symbol::open_circle, x, df.py(l.dev + l.drift), 3, grey,
                       "class=\"cog-deviation\"" + data_attr("compass-course", l.kk) +
                           data_attr("deviation", l.dev + l.drift)));
        doc.line(x, df.py(l.dev - l.m_dev), x, df.py(l.dev + l.m_dev), colour, 1.2, "class=\"error-bar\"");
        doc.raw(marker(LegendEntry::Symbol::circle, x, df.py(l.dev), 3.6, colour,
                       "class=\"leg-deviation\"" + data_attr("compass-course", l.kk) + data_attr("deviation", l.dev) +
                           data_attr("fitted", l.fit) + data_attr("residual", l.res)));
    }
    doc.raw("</g>\n");
    draw_legend(doc, W - 10, dtop,
                {{"fitted curve", red, LegendEntry::Symbol::line},
                 {"leg's deviation \u00b1 its error", dark, LegendEntry::Symbol::circle},
                 {"COG taken for the heading", grey, LegendEntry::Symbol::open_circle}});

    std::string note = coefficient_note(sw.swing.coefficients, TableLabel{{}, {}, options.note});
    doc.text(left + dpw / 2, dtop + dph + 62, note, "middle", "font-size=\"12\" fill=\"#444444\" class=\"note\"");
    doc.text(left + dpw / 2, dtop + dph + 80,
             fmt::format("{} legs; speed through the water {}{}; {}", L.size(), knots_text(V),
                         sw.speed_sd_kn ? fmt::format(" \u00b1 {:.2f} kn", *sw.speed_sd_kn) : std::string(), current_label),
             "middle", "font-size=\"12\" fill=\"#444444\"");
    return doc.finish();
}

}  // namespace binnacle
