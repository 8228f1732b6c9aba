// binnacle/svg_plot.hpp -- line plots as SVG with real <text> (searchable, printable, no glyph paths).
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

}  // namespace binnacle
