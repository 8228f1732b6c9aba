#include "binnacle/render/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "binnacle/core/error.hpp"

namespace binnacle {

std::string xml_escape(const std::string& t) {
    std::string o;
    o.reserve(t.size());
    for (char c : t) {
        switch (c) {
            case '&': o += "&amp;"; break;
            case '<': o += "&lt;"; break;
            case '>': o += "&gt;"; break;
            case '"': o += "&quot;"; break;
            case '\'': o += "&apos;"; break;
            default: o += c;
        }
    }
    return o;
}

double nice_step(double span, int target) {
    if (!(span > 0) || !std::isfinite(span) || target < 1) return 1.0;
    const double raw = span / target;
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    const double f = raw / mag;
    return (f <= 1.0 ? 1.0 : f <= 2.0 ? 2.0 : f <= 5.0 ? 5.0 : 10.0) * mag;
}

namespace {

std::string tick_label(double v, double step) {
    const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
    std::string s = fmt::format("{:.{}f}", v, decimals);
    if (s.find_first_not_of("-0.") == std::string::npos) s = fmt::format("{:.{}f}", 0.0, decimals);
    return s;
}
}  // namespace

std::string render_line_plot(const PlotAxes& ax, const std::vector<PlotSeries>& series) {
    if (!(ax.x_max > ax.x_min) || !(ax.x_tick > 0)) throw InputError("the plot's x axis is empty", {}, 0, "plot");
    double ymin = std::numeric_limits<double>::infinity(), ymax = -ymin;
    for (const auto& s : series) {
        if (s.x.size() != s.y.size()) throw InputError("a plot series has x and y of different lengths", {}, 0, "plot");
        for (double v : s.y)
            if (std::isfinite(v)) ymin = std::min(ymin, v), ymax = std::max(ymax, v);
    }
    if (!std::isfinite(ymin)) ymin = 0, ymax = 1;
    double y0 = ax.y_min.value_or(ymin), y1 = ax.y_max.value_or(ymax);
    if (!(y1 > y0)) y1 = y0 + 1.0;
    double ytick = ax.y_tick.value_or(nice_step(y1 - y0, 6));
    if (!ax.y_min) y0 = std::floor(y0 / ytick) * ytick;
    if (!ax.y_max) y1 = std::ceil(y1 / ytick - 1e-9) * ytick;
    if (!(y1 > y0)) y1 = y0 + ytick;

    const double W = ax.width, H = ax.height;
    const double left = 80, right = 24, top = ax.title.empty() ? 24 : 56, bottom = ax.note.empty() ? 64 : 88;
    const double pw = W - left - right, ph = H - top - bottom;
    auto X = [&](double x) { return left + (x - ax.x_min) / (ax.x_max - ax.x_min) * pw; };
    auto Y = [&](double y) { return top + (y1 - y) / (y1 - y0) * ph; };

    std::string o;
    o += fmt::format("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                     "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
                     "font-family=\"DejaVu Sans, Arial, Helvetica, sans-serif\" font-size=\"13\">\n",
                     ax.width, ax.height);
    o += fmt::format("<rect x=\"0\" y=\"0\" width=\"{}\" height=\"{}\" fill=\"white\"/>\n", ax.width, ax.height);
    if (!ax.title.empty())
        o += fmt::format("<text x=\"{:.1f}\" y=\"30\" text-anchor=\"middle\" font-size=\"16\" font-weight=\"bold\">{}</text>\n",
                         W / 2, xml_escape(ax.title));
    // Grid and ticks.
    o += "<g stroke=\"#dddddd\" stroke-width=\"1\">\n";
    const int nx = static_cast<int>(std::floor((ax.x_max - ax.x_min) / ax.x_tick + 1e-9));
    for (int i = 0; i <= nx; ++i)
        o += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\"/>\n", X(ax.x_min + i * ax.x_tick),
                         top, top + ph);
    const int ny = static_cast<int>(std::floor((y1 - y0) / ytick + 1e-9));
    for (int i = 0; i <= ny; ++i)
        o += fmt::format("<line x1=\"{1:.1f}\" y1=\"{0:.1f}\" x2=\"{2:.1f}\" y2=\"{0:.1f}\"/>\n", Y(y0 + i * ytick), left,
                         left + pw);
    o += "</g>\n<g fill=\"#222222\">\n";
    for (int i = 0; i <= nx; ++i) {
        const double v = ax.x_min + i * ax.x_tick;
        o += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{}</text>\n", X(v), top + ph + 18,
                         tick_label(v, ax.x_tick));
    }
    for (int i = 0; i <= ny; ++i) {
        const double v = y0 + i * ytick;
        o += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"end\">{}</text>\n", left - 8, Y(v) + 4,
                         tick_label(v, ytick));
    }
    o += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{}</text>\n", left + pw / 2, top + ph + 42,
                     xml_escape(ax.x_label));
    o += fmt::format("<text x=\"20\" y=\"{0:.1f}\" text-anchor=\"middle\" transform=\"rotate(-90 20 {0:.1f})\">{1}</text>\n",
                     top + ph / 2, xml_escape(ax.y_label));
    if (!ax.note.empty())
        o += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\" font-size=\"11\" fill=\"#555555\">{}</text>\n",
                         left + pw / 2, H - 14, xml_escape(ax.note));
    o += "</g>\n";
    o += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"none\" stroke=\"#333333\"/>\n",
                     left, top, pw, ph);
    // Series, clipped to the frame.
    o += fmt::format("<clipPath id=\"frame\"><rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\"/></clipPath>\n",
                     left, top, pw, ph);
    o += "<g clip-path=\"url(#frame)\" fill=\"none\" stroke-width=\"2\">\n";
    for (const auto& s : series) {
        std::string d;
        bool pen = false;
        for (std::size_t i = 0; i < s.x.size(); ++i) {
            if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
                pen = false;
                continue;
            }
            d += fmt::format("{}{:.2f},{:.2f} ", pen ? "L" : "M", X(s.x[i]), Y(s.y[i]));
            pen = true;
        }
        o += fmt::format("<path d=\"{}\" stroke=\"{}\"{}><title>{}</title></path>\n", d, xml_escape(s.color),
                         s.dashed ? " stroke-dasharray=\"8 5\"" : "", xml_escape(s.label));
        if (s.markers)
            for (std::size_t i = 0; i < s.x.size(); ++i)
                if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]))
                    o += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"3\" fill=\"{}\" stroke=\"none\"/>\n",
                                     X(s.x[i]), Y(s.y[i]), xml_escape(s.color));
    }
    o += "</g>\n";
    // Legend, top right inside the frame.
    if (!series.empty()) {
        std::size_t longest = 0;
        for (const auto& s : series) longest = std::max(longest, s.label.size());
        const double lw = 48 + 7.2 * static_cast<double>(longest), lh = 10 + 20.0 * static_cast<double>(series.size());
        const double lx = left + pw - lw - 10, ly = top + 10;
        o += fmt::format("<g><rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"white\" "
                         "fill-opacity=\"0.9\" stroke=\"#999999\"/>\n",
                         lx, ly, lw, lh);
        for (std::size_t i = 0; i < series.size(); ++i) {
            const double yy = ly + 18 + 20.0 * static_cast<double>(i);
            o += fmt::format("<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"{}\" stroke-width=\"2\"{}/>\n",
                             lx + 8, yy - 4, lx + 36, yy - 4, xml_escape(series[i].color),
                             series[i].dashed ? " stroke-dasharray=\"8 5\"" : "");
            o += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\">{}</text>\n", lx + 42, yy, xml_escape(series[i].label));
        }
        o += "</g>\n";
    }
    o += "</svg>\n";
    return o;
}

}  // namespace binnacle

// ---- building blocks ------------------------------------------------------------------------------

namespace binnacle {

std::vector<double> ticks_between(double lo, double hi, double step) {
    std::vector<double> out;
    if (!(step > 0) || !std::isfinite(lo) || !std::isfinite(hi) || hi < lo) return out;
    const double first = std::ceil(lo / step - 1e-9), last = std::floor(hi / step + 1e-9);
    if (last - first > 10000) return out;  // a tick step far too fine for the range: no ticks rather than millions
    for (double k = first; k <= last; k += 1.0) {
        const double v = k * step;
        out.push_back(std::fabs(v) < 1e-12 * step ? 0.0 : v);
    }
    return out;
}

int tick_decimals(double step) {
    if (!(step > 0) || step >= 1.0) return 0;
    return std::min(6, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
}

std::string svg_coord(double v) {
    std::string s = fmt::format("{:.2f}", v);
    if (s == "-0.00") s = "0.00";
    return s;
}

std::string svg_data(double v) { return fmt::format("{}", v == 0.0 ? 0.0 : v); }

SvgDoc::SvgDoc(int width, int height, const std::string& title) : width_(width), height_(height) {
    out_ += fmt::format("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
                        "font-family=\"DejaVu Sans, Arial, Helvetica, sans-serif\" font-size=\"13\">\n",
                        width, height);
    out_ += "<title>";
    out_ += xml_escape(title);
    out_ += "</title>\n";
    out_ += fmt::format("<rect x=\"0\" y=\"0\" width=\"{}\" height=\"{}\" fill=\"white\"/>\n", width, height);
}

SvgDoc& SvgDoc::raw(const std::string& markup) {
    out_ += markup;
    return *this;
}

SvgDoc& SvgDoc::text(double x, double y, const std::string& content, const std::string& anchor,
                     const std::string& extra) {
    out_ += fmt::format("<text x=\"{}\" y=\"{}\"", svg_coord(x), svg_coord(y));
    if (anchor != "start") out_ += fmt::format(" text-anchor=\"{}\"", anchor);
    if (!extra.empty()) {
        out_ += ' ';
        out_ += extra;
    }
    out_ += '>';
    out_ += xml_escape(content);
    out_ += "</text>\n";
    return *this;
}

SvgDoc& SvgDoc::line(double x1, double y1, double x2, double y2, const std::string& stroke, double width,
                     const std::string& extra) {
    out_ += fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{}\" stroke-width=\"{:g}\"", svg_coord(x1),
                        svg_coord(y1), svg_coord(x2), svg_coord(y2), xml_escape(stroke), width);
    if (!extra.empty()) {
        out_ += ' ';
        out_ += extra;
    }
    out_ += "/>\n";
    return *this;
}

std::string SvgDoc::finish() {
    out_ += "</svg>\n";
    return std::move(out_);
}

void draw_chart_axes(SvgDoc& doc, const ChartFrame& f, const std::vector<AxisTick>& x_ticks,
                     const std::vector<AxisTick>& y_ticks, const std::string& x_label, const std::string& y_label,
                     const std::string& id) {
    std::string g = "<g stroke=\"#dddddd\" stroke-width=\"1\">\n";
    for (const auto& t : x_ticks)
        g += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\"/>\n", svg_coord(f.px(t.value)), svg_coord(f.top),
                         svg_coord(f.top + f.height));
    for (const auto& t : y_ticks)
        g += fmt::format("<line x1=\"{1}\" y1=\"{0}\" x2=\"{2}\" y2=\"{0}\"/>\n", svg_coord(f.py(t.value)), svg_coord(f.left),
                         svg_coord(f.left + f.width));
    g += "</g>\n";
    doc.raw(g);
    doc.raw(fmt::format("<rect class=\"plot-frame\" id=\"frame-{}\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" "
                        "stroke=\"#333333\" data-x-min=\"{}\" data-x-max=\"{}\" data-y-min=\"{}\" data-y-max=\"{}\"/>\n",
                        xml_escape(id), svg_coord(f.left), svg_coord(f.top), svg_coord(f.width), svg_coord(f.height),
                        svg_data(f.x_min), svg_data(f.x_max), svg_data(f.y_min), svg_data(f.y_max)));
    doc.raw(fmt::format("<clipPath id=\"clip-{}\"><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/></clipPath>\n",
                        xml_escape(id), svg_coord(f.left), svg_coord(f.top), svg_coord(f.width), svg_coord(f.height)));
    doc.raw("<g fill=\"#222222\">\n");
    for (const auto& t : x_ticks)
        if (!t.label.empty())
            doc.text(f.px(t.value), f.top + f.height + 18, t.label, "middle", "class=\"x-tick\"");
    for (const auto& t : y_ticks)
        if (!t.label.empty()) doc.text(f.left - 8, f.py(t.value) + 4, t.label, "end", "class=\"y-tick\"");
    if (!x_label.empty()) doc.text(f.left + f.width / 2, f.top + f.height + 40, x_label, "middle", "class=\"x-label\"");
    if (!y_label.empty()) {
        const double yy = f.top + f.height / 2, xx = f.left - 62;
        doc.text(xx, yy, y_label, "middle",
                 fmt::format("class=\"y-label\" transform=\"rotate(-90 {} {})\"", svg_coord(xx), svg_coord(yy)));
    }
    doc.raw("</g>\n");
}

std::string chart_path(const ChartFrame& f, const std::vector<double>& x, const std::vector<double>& y,
                       const std::string& color, double width, const std::string& extra, const std::string& id) {
    std::string d;
    bool pen = false;
    const std::size_t n = std::min(x.size(), y.size());
    for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(x[i]) || !std::isfinite(y[i])) {
            pen = false;
            continue;
        }
        d += pen ? 'L' : 'M';
        d += svg_coord(f.px(x[i]));
        d += ',';
        d += svg_coord(f.py(y[i]));
        d += ' ';
        pen = true;
    }
    if (d.empty()) return {};
    std::string o = fmt::format("<path d=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"{:g}\" clip-path=\"url(#clip-{})\"",
                                d, xml_escape(color), width, xml_escape(id));
    if (!extra.empty()) {
        o += ' ';
        o += extra;
    }
    o += "/>\n";
    return o;
}

std::string marker(LegendEntry::Symbol symbol, double x, double y, double size, const std::string& color,
                   const std::string& extra) {
    using S = LegendEntry::Symbol;
    const std::string c = xml_escape(color);
    std::string o;
    switch (symbol) {
        case S::square:
            o = fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\" stroke=\"{}\"", svg_coord(x - size),
                            svg_coord(y - size), svg_coord(2 * size), svg_coord(2 * size), c, c);
            break;
        case S::triangle:
            o = fmt::format("<path d=\"M{},{} L{},{} L{},{} Z\" fill=\"{}\" stroke=\"{}\"", svg_coord(x), svg_coord(y - size),
                            svg_coord(x + size), svg_coord(y + 0.8 * size), svg_coord(x - size), svg_coord(y + 0.8 * size), c,
                            c);
            break;
        case S::open_circle:
            o = fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"white\" stroke=\"{}\" stroke-width=\"1.8\"",
                            svg_coord(x), svg_coord(y), svg_coord(size), c);
            break;
        default:
            o = fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"{}\" stroke=\"none\"", svg_coord(x), svg_coord(y),
                            svg_coord(size), c);
    }
    if (!extra.empty()) {
        o += ' ';
        o += extra;
    }
    o += "/>\n";
    return o;
}

double draw_legend(SvgDoc& doc, double right, double top, const std::vector<LegendEntry>& entries) {
    if (entries.empty()) return 0;
    std::size_t longest = 0;
    for (const auto& e : entries) longest = std::max(longest, e.label.size());
    const double w = 52 + 6.9 * static_cast<double>(longest), h = 10 + 20.0 * static_cast<double>(entries.size());
    const double x = right - w;
    std::string o = fmt::format("<g class=\"legend\"><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"white\" "
                                "fill-opacity=\"0.92\" stroke=\"#999999\"/>\n",
                                svg_coord(x), svg_coord(top), svg_coord(w), svg_coord(h));
    doc.raw(o);
    using S = LegendEntry::Symbol;
    for (std::size_t i = 0; i < entries.size(); ++i) {
        const auto& e = entries[i];
        const double yy = top + 19 + 20.0 * static_cast<double>(i), ys = yy - 4;
        switch (e.symbol) {
            case S::line: doc.line(x + 8, ys, x + 38, ys, e.color, 2); break;
            case S::dashed: doc.line(x + 8, ys, x + 38, ys, e.color, 2, "stroke-dasharray=\"7 4\""); break;
            case S::dotted: doc.line(x + 8, ys, x + 38, ys, e.color, 1.2, "stroke-dasharray=\"2 3\""); break;
            case S::band:
                doc.raw(fmt::format("<rect x=\"{}\" y=\"{}\" width=\"30\" height=\"10\" fill=\"{}\" fill-opacity=\"0.35\" "
                                    "stroke=\"{}\" stroke-dasharray=\"4 3\"/>\n",
                                    svg_coord(x + 8), svg_coord(ys - 5), xml_escape(e.color), xml_escape(e.color)));
                break;
            default: doc.raw(marker(e.symbol, x + 23, ys, 4, e.color, {}));
        }
        doc.text(x + 46, yy, e.label);
    }
    doc.raw("</g>\n");
    return h;
}

}  // namespace binnacle
