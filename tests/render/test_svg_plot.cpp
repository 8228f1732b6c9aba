// svg_plot: XML escaping, refused input, and a document that is well-formed enough to open.
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "binnacle/core/error.hpp"
#include "binnacle/render/svg_plot.hpp"

namespace {

using binnacle::PlotAxes;
using binnacle::PlotSeries;

std::size_t count(const std::string& s, const std::string& needle) {
    std::size_t n = 0;
    for (std::size_t p = s.find(needle); p != std::string::npos; p = s.find(needle, p + 1)) ++n;
    return n;
}

/// Every <text ...>...</text> body, in order.
std::vector<std::string> text_bodies(const std::string& svg) {
    std::vector<std::string> out;
    for (std::size_t p = svg.find("<text"); p != std::string::npos; p = svg.find("<text", p + 1)) {
        const std::size_t open_end = svg.find('>', p);
        const std::size_t close = svg.find("</text>", p);
        if (open_end == std::string::npos || close == std::string::npos || close < open_end) {
            ADD_FAILURE() << "unterminated <text> at " << p;
            break;
        }
        out.push_back(svg.substr(open_end + 1, close - open_end - 1));
    }
    return out;
}

bool has_text(const std::vector<std::string>& bodies, const std::string& t) {
    for (const auto& b : bodies)
        if (b == t) return true;
    return false;
}

TEST(SvgPlot, XmlEscape) {
    EXPECT_EQ(binnacle::xml_escape("plain text 123"), "plain text 123");
    EXPECT_EQ(binnacle::xml_escape("<a & 'b' \"c\">"), "&lt;a &amp; &apos;b&apos; &quot;c&quot;&gt;");
    EXPECT_EQ(binnacle::xml_escape("&amp;"), "&amp;amp;");  // not idempotent: escapes what it is given
    EXPECT_EQ(binnacle::xml_escape(""), "");
    EXPECT_EQ(binnacle::xml_escape("m\u0394B \u00b0"), "m\u0394B \u00b0");  // UTF-8 passes through
}

TEST(SvgPlot, MismatchedSeriesAndEmptyAxesThrow) {
    PlotAxes ax;
    PlotSeries s{"s", {0, 1, 2}, {0, 1}};
    EXPECT_THROW((void)binnacle::render_line_plot(ax, {s}), binnacle::InputError);
    PlotSeries ok{"ok", {0, 1}, {0, 1}};
    PlotAxes empty;
    empty.x_min = 10, empty.x_max = 10;
    EXPECT_THROW((void)binnacle::render_line_plot(empty, {ok}), binnacle::InputError);
    PlotAxes no_tick;
    no_tick.x_tick = 0;
    EXPECT_THROW((void)binnacle::render_line_plot(no_tick, {ok}), binnacle::InputError);
}

TEST(SvgPlot, DocumentStructureAndTexts) {
    PlotAxes ax;
    ax.title = "Errors <m\u0394B> & 'm\u0394C'";
    ax.x_label = "compass course KK, degrees";
    ax.y_label = "standard error, degrees";
    ax.note = "m\u03b4 = 0.5\u00b0";
    PlotSeries b{"m\u0394B (exact)", {}, {}, "#c0392b"};
    PlotSeries c{"m\u0394C & co", {}, {}, "#2471a3", true, true};
    for (int k = 0; k <= 360; k += 5) {
        b.x.push_back(k), b.y.push_back(0.5 + 0.001 * k);
        c.x.push_back(k), c.y.push_back(k == 180 ? std::nan("") : 1.0 - 0.001 * k);  // a break in the line
    }
    const std::string svg = binnacle::render_line_plot(ax, {b, c});
    EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
    EXPECT_EQ(count(svg, "<svg"), 1u);
    EXPECT_EQ(count(svg, "</svg>"), 1u);
    EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
    EXPECT_NE(svg.find("xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
    // Balanced elements.
    EXPECT_EQ(count(svg, "<text"), count(svg, "</text>"));
    EXPECT_EQ(count(svg, "<g"), count(svg, "</g>"));
    EXPECT_EQ(count(svg, "<path"), count(svg, "</path>"));
    EXPECT_EQ(count(svg, "<path"), 2u);
    // Nothing unescaped from the title: the raw '<m' and '& ' never appear.
    EXPECT_EQ(svg.find("<m\u0394B>"), std::string::npos);
    EXPECT_EQ(svg.find("& 'm"), std::string::npos);
    EXPECT_EQ(count(svg, "nan"), 0u) << "a non-finite point must break the line, not be printed";
    // Title, labels, note, legend, ticks as real text.
    const auto texts = text_bodies(svg);
    EXPECT_TRUE(has_text(texts, "Errors &lt;m\u0394B&gt; &amp; &apos;m\u0394C&apos;"));
    EXPECT_TRUE(has_text(texts, "compass course KK, degrees"));
    EXPECT_TRUE(has_text(texts, "standard error, degrees"));
    EXPECT_TRUE(has_text(texts, "m\u03b4 = 0.5\u00b0"));
    EXPECT_TRUE(has_text(texts, "m\u0394B (exact)"));    // legend
    EXPECT_TRUE(has_text(texts, "m\u0394C &amp; co"));  // legend, escaped
    for (const char* tick : {"0", "45", "90", "180", "270", "360"}) EXPECT_TRUE(has_text(texts, tick)) << tick;
    // Markers for the second series only, one per finite point.
    EXPECT_EQ(count(svg, "<circle"), c.x.size() - 1);
    EXPECT_NE(svg.find("stroke-dasharray"), std::string::npos);
}

TEST(SvgPlot, ExplicitYAxisAndNoSeries) {
    PlotAxes ax;
    ax.y_min = 0, ax.y_max = 1.2, ax.y_tick = 0.2;
    const std::string svg = binnacle::render_line_plot(ax, {});
    EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
    EXPECT_EQ(count(svg, "</svg>"), 1u);
    const auto texts = text_bodies(svg);
    for (const char* tick : {"0.0", "0.2", "0.6", "1.2"}) EXPECT_TRUE(has_text(texts, tick)) << tick;
}

}  // namespace
