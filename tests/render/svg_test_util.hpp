// Small readers of the SVG the pictures write, for the tests: elements with their attributes, the text
// bodies, and the well-formedness check by xmllint (libxml2-utils, installed by scripts/setup).
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace binnacle::pictest {

struct Element {
    std::string tag;
    std::map<std::string, std::string> attrs;  ///< values unescaped
    std::string body;                          ///< text content up to the closing tag (unescaped), "" if self-closing
    std::size_t pos = 0;                       ///< offset of '<' in the document
    bool has(const std::string& k) const { return attrs.count(k) != 0; }
    const std::string& at(const std::string& k) const;  ///< ADD_FAILURE and "" when missing
    double num(const std::string& k) const;             ///< the attribute as a number; ADD_FAILURE and NaN if not one
    bool has_class(const std::string& c) const;
};

/// Every start tag <tag …> in document order.
std::vector<Element> elements(const std::string& svg, const std::string& tag);
/// Those of `all` with class `cls`.
std::vector<Element> with_class(const std::vector<Element>& all, const std::string& cls);
/// The one element of the tag with this id (ADD_FAILURE when not exactly one).
Element by_id(const std::string& svg, const std::string& tag, const std::string& id);
/// The bodies of all <text> elements, unescaped.
std::vector<std::string> texts(const std::string& svg);
bool has_text(const std::string& svg, const std::string& body);
bool has_text_containing(const std::string& svg, const std::string& part);

/// Runs /usr/bin/xmllint --noout - on the document: true when it is well-formed XML. Also checks the
/// standalone SVG's root element, and that there are real <text> elements and no glyph outlines.
void expect_well_formed_svg(const std::string& svg, const std::string& what);

/// A frame's linear data → pixel map, written here from its rectangle and data ranges (not the code's).
struct Frame {
    double x, y, w, h, x_min, x_max, y_min, y_max;
    double px(double v) const { return x + (v - x_min) / (x_max - x_min) * w; }
    double py(double v) const { return y + (y_max - v) / (y_max - y_min) * h; }
};
Frame frame(const std::string& svg, const std::string& id);

/// "2°E" → 2, "1.5°W" → -1.5, "0°" → 0, "+0.2°" → 0.2 (the labels the pictures write); NaN otherwise.
double label_value(const std::string& label);

}  // namespace binnacle::pictest
