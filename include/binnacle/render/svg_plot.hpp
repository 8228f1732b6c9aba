// binnacle/render/svg_plot.hpp -- plots as SVG with real <text> (searchable, printable, no glyph paths).
//
// Two levels:
//  * render_line_plot: a whole line plot (frame, grid, ticks, labels, legend, series) from a few settings;
//    `binnacle accuracy --plot` draws the seed's Fig. 1 with it.
//  * the building blocks under it (LinearMap, ticks, SvgDoc, ChartFrame, legends) for the pictures of
//    binnacle/render/pictures.hpp, which draw more than lines (bands, stems, error bars, the Napier diagram).
// Coordinates are SVG user units (pixels, y downward); every text goes through xml_escape.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace binnacle {

struct PlotSeries {
    std::string label;
    std::vector<double> x, y;    ///< the same length; non-finite points break the line
    std::string color = "#1f77b4";
    bool dashed = false;
    bool markers = false;        ///< draw a dot at each point
};

struct PlotAxes {
    std::string title;
    std::string x_label, y_label;
    double x_min = 0, x_max = 360, x_tick = 45;
    std::optional<double> y_min, y_max, y_tick;  ///< automatic ("nice" ticks over the data) when absent
    int width = 820, height = 520;               ///< pixels
    std::string note;                            ///< a line under the plot (inputs, source)
};

/// A standalone SVG document: frame, grid, ticks with labels, axis labels, title, legend, the series.
/// Throws InputError if a series' x and y differ in length or the axes are empty.
std::string render_line_plot(const PlotAxes& axes, const std::vector<PlotSeries>& series);

/// Text escaped for XML (&, <, >, ", ').
std::string xml_escape(const std::string& text);

// ---- building blocks ------------------------------------------------------------------------------

/// A linear map of one axis, data value v → pixel p0 + (v − v0)/(v1 − v0)·(p1 − p0).
/// For an upward y axis p1 < p0 (the top of the frame has the smaller pixel coordinate).
struct LinearMap {
    double v0 = 0, v1 = 1;  ///< data range, v1 ≠ v0
    double p0 = 0, p1 = 1;  ///< pixel range
    double operator()(double v) const noexcept { return p0 + (v - v0) / (v1 - v0) * (p1 - p0); }
};

/// A "nice" tick step (1, 2 or 5 × 10ⁿ) giving about `target` intervals over `span` (> 0).
double nice_step(double span, int target);

/// The multiples of `step` (> 0) within [lo, hi] (with a tolerance of 1e-9 steps), in increasing order.
std::vector<double> ticks_between(double lo, double hi, double step);

/// The number of decimals a tick label needs for ticks `step` apart (0 for step ≥ 1).
int tick_decimals(double step);

/// A coordinate for an attribute: two decimals, "-0.00" written "0.00".
std::string svg_coord(double v);

/// A value for a data-* attribute: the shortest text that reads back to the same double (no NaN ever
/// reaches it: callers pass finite values only).
std::string svg_data(double v);

/// A standalone SVG document assembled piece by piece.
class SvgDoc {
public:
    /// `title` goes into the document's <title> (what a browser tab or screen reader shows).
    SvgDoc(int width, int height, const std::string& title);
    int width() const noexcept { return width_; }
    int height() const noexcept { return height_; }
    /// Raw markup (the caller escapes what it interpolates).
    SvgDoc& raw(const std::string& markup);
    /// <text> at (x, y); `anchor` start|middle|end; `extra` more attributes (already escaped), e.g.
    /// "font-size=\"16\" font-weight=\"bold\"".
    SvgDoc& text(double x, double y, const std::string& content, const std::string& anchor = "start",
                 const std::string& extra = {});
    SvgDoc& line(double x1, double y1, double x2, double y2, const std::string& stroke, double width = 1,
                 const std::string& extra = {});
    /// The closing tag; the document is complete after it.
    std::string finish();

private:
    int width_, height_;
    std::string out_;
};

/// The plotting rectangle of a chart and its two axis maps (x to the right, y upward).
struct ChartFrame {
    double left = 0, top = 0, width = 1, height = 1;  ///< pixels
    double x_min = 0, x_max = 1, y_min = 0, y_max = 1;  ///< data ranges
    LinearMap x_map() const noexcept { return {x_min, x_max, left, left + width}; }
    LinearMap y_map() const noexcept { return {y_min, y_max, top + height, top}; }
    double px(double x) const noexcept { return x_map()(x); }
    double py(double y) const noexcept { return y_map()(y); }
};

/// A tick: its data value and its label (empty: a grid line without a label).
struct AxisTick {
    double value = 0;
    std::string label;
};

/// Grid lines, the frame (a <rect class="plot-frame"> carrying data-x-min … data-y-max, so that a reader
/// can map data to pixels), tick labels and the two axis labels (the y label rotated).
/// `id` names the frame's clipPath: "clip-<id>", for the data drawn inside.
void draw_chart_axes(SvgDoc& doc, const ChartFrame& f, const std::vector<AxisTick>& x_ticks,
                     const std::vector<AxisTick>& y_ticks, const std::string& x_label, const std::string& y_label,
                     const std::string& id);

/// A path through the points (x, y in data units) of the frame, clipped to it; non-finite points break
/// the line. `extra`: more attributes (class, stroke-dasharray …).
std::string chart_path(const ChartFrame& f, const std::vector<double>& x, const std::vector<double>& y,
                       const std::string& color, double width, const std::string& extra, const std::string& id);

/// One entry of a legend.
struct LegendEntry {
    enum class Symbol { line, dashed, dotted, circle, open_circle, square, triangle, band };
    std::string label;
    std::string color;
    Symbol symbol = Symbol::line;
};

/// A legend box whose top right corner is at (right, top). Returns its height in pixels.
double draw_legend(SvgDoc& doc, double right, double top, const std::vector<LegendEntry>& entries);

/// A marker shape centred on (x, y): "circle", "open_circle", "square", "triangle". `extra`: attributes.
std::string marker(LegendEntry::Symbol symbol, double x, double y, double size, const std::string& color,
                   const std::string& extra);

}  // namespace binnacle
