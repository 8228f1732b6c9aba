#include "binnacle/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "binnacle/error.hpp"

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

namespace {
/// A "nice" tick step (1, 2 or 5 × 10ⁿ) giving about `target` intervals over `span`.
double nice_step(double span, int target) {
    const double raw = span / target;
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    const double f = raw / mag;
    return (f <= 1.0 ? 1.0 : f <= 2.0 ? 2.0 : f <= 5.0 ? 5.0 : 10.0) * mag;
}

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
