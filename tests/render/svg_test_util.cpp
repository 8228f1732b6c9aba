#include "svg_test_util.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>

#include <gtest/gtest.h>

#include "cli_harness.hpp"

namespace binnacle::pictest {

namespace {
std::string unescape(const std::string& s) {
    std::string o;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] != '&') {
            o += s[i];
            continue;
        }
        static const std::pair<const char*, char> ents[] = {{"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'},
                                                            {"&apos;", '\''}};
        bool done = false;
        for (const auto& [e, c] : ents)
            if (s.compare(i, std::char_traits<char>::length(e), e) == 0) {
                o += c;
                i += std::char_traits<char>::length(e) - 1;
                done = true;
                break;
            }
        if (!done) o += '&';
    }
    return o;
}
bool name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == ':'; }
}  // namespace

const std::string& Element::at(const std::string& k) const {
    static const std::string empty;
    const auto it = attrs.find(k);
    if (it == attrs.end()) {
        ADD_FAILURE() << "<" << tag << "> at " << pos << " has no attribute " << k;
        return empty;
    }
    return it->second;
}

double Element::num(const std::string& k) const {
    const std::string& s = at(k);
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v)) {
        ADD_FAILURE() << "<" << tag << "> " << k << "=\"" << s << "\" is not a finite number";
        return std::numeric_limits<double>::quiet_NaN();
    }
    return v;
}

bool Element::has_class(const std::string& c) const {
    const auto it = attrs.find("class");
    if (it == attrs.end()) return false;
    const std::string& v = it->second;
    for (std::size_t p = v.find(c); p != std::string::npos; p = v.find(c, p + 1)) {
        const bool l = p == 0 || v[p - 1] == ' ', r = p + c.size() == v.size() || v[p + c.size()] == ' ';
        if (l && r) return true;
    }
    return false;
}

std::vector<Element> elements(const std::string& svg, const std::string& tag) {
    std::vector<Element> out;
    const std::string open = "<" + tag;
    for (std::size_t p = svg.find(open); p != std::string::npos; p = svg.find(open, p + 1)) {
        const std::size_t after = p + open.size();
        if (after >= svg.size() || name_char(svg[after])) continue;  // <textPath> is not <text>
        Element e;
        e.tag = tag;
        e.pos = p;
        std::size_t i = after;
        bool self_closing = false;
        while (i < svg.size()) {
            while (i < svg.size() && std::isspace(static_cast<unsigned char>(svg[i]))) ++i;
            if (svg[i] == '>') break;
            if (svg[i] == '/' && i + 1 < svg.size() && svg[i + 1] == '>') {
                self_closing = true;
                break;
            }
            std::size_t n = i;
            while (n < svg.size() && name_char(svg[n])) ++n;
            const std::string name = svg.substr(i, n - i);
            if (name.empty() || n >= svg.size() || svg[n] != '=' || n + 1 >= svg.size() || svg[n + 1] != '"') {
                ADD_FAILURE() << "cannot read the attributes of <" << tag << "> at " << p;
                return out;
            }
            const std::size_t close = svg.find('"', n + 2);
            e.attrs[name] = unescape(svg.substr(n + 2, close - n - 2));
            i = close + 1;
        }
        if (!self_closing) {
            const std::size_t body_start = svg.find('>', i) + 1;
            const std::size_t end = svg.find("</" + tag + ">", body_start);
            const std::size_t next_open = svg.find('<', body_start);
            if (end != std::string::npos && next_open == end) e.body = unescape(svg.substr(body_start, end - body_start));
        }
        out.push_back(std::move(e));
    }
    return out;
}

std::vector<Element> with_class(const std::vector<Element>& all, const std::string& cls) {
    std::vector<Element> out;
    for (const auto& e : all)
        if (e.has_class(cls)) out.push_back(e);
    return out;
}

Element by_id(const std::string& svg, const std::string& tag, const std::string& id) {
    std::vector<Element> found;
    for (const auto& e : elements(svg, tag))
        if (e.has("id") && e.attrs.at("id") == id) found.push_back(e);
    if (found.size() != 1) {
        ADD_FAILURE() << found.size() << " <" << tag << " id=\"" << id << "\">";
        return {};
    }
    return found[0];
}

std::vector<std::string> texts(const std::string& svg) {
    std::vector<std::string> out;
    for (const auto& e : elements(svg, "text")) out.push_back(e.body);
    return out;
}

bool has_text(const std::string& svg, const std::string& body) {
    for (const auto& t : texts(svg))
        if (t == body) return true;
    return false;
}

bool has_text_containing(const std::string& svg, const std::string& part) {
    for (const auto& t : texts(svg))
        if (t.find(part) != std::string::npos) return true;
    return false;
}

void expect_well_formed_svg(const std::string& svg, const std::string& what) {
    SCOPED_TRACE(what);
    const std::string xmllint = "/usr/bin/xmllint";
    ASSERT_TRUE(std::filesystem::exists(xmllint)) << "xmllint is missing: scripts/setup installs libxml2-utils";
    const auto r = clitest::run_process({xmllint, "--noout", "-"}, std::filesystem::temp_directory_path(), svg, 60);
    EXPECT_TRUE(r.exited && r.exit_code == 0) << "xmllint refuses the SVG:\n" << r.err.substr(0, 2000);
    EXPECT_EQ(svg.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
    const auto root = elements(svg, "svg");
    ASSERT_EQ(root.size(), 1u);
    EXPECT_TRUE(root[0].has("viewBox") && root[0].has("width") && root[0].has("height"));
    EXPECT_GE(elements(svg, "text").size(), 1u);
    EXPECT_EQ(svg.find("<glyph"), std::string::npos);
    EXPECT_EQ(svg.find("<font"), std::string::npos);
    EXPECT_FALSE(clitest::contains_nan_or_inf(svg));
    EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
}

Frame frame(const std::string& svg, const std::string& id) {
    const Element r = by_id(svg, "rect", "frame-" + id);
    if (r.attrs.empty()) return {0, 0, 1, 1, 0, 1, 0, 1};
    return {r.num("x"), r.num("y"), r.num("width"), r.num("height"), r.num("data-x-min"), r.num("data-x-max"),
            r.num("data-y-min"), r.num("data-y-max")};
}

double label_value(const std::string& label) {
    const std::string deg = "\u00b0";
    const std::size_t d = label.find(deg);
    if (d == std::string::npos) return std::numeric_limits<double>::quiet_NaN();
    const std::string num = label.substr(0, d), tail = label.substr(d + deg.size());
    char* end = nullptr;
    const double v = std::strtod(num.c_str(), &end);
    if (num.empty() || end != num.c_str() + num.size()) return std::numeric_limits<double>::quiet_NaN();
    if (tail.empty()) return v;
    if (num[0] == '+' || num[0] == '-') return std::numeric_limits<double>::quiet_NaN();
    if (tail == "E") return v;
    if (tail == "W") return -v;
    return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace binnacle::pictest
