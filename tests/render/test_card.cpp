// binnacle card: the printed deviation card, read back the way a reader would (poppler's pdftotext,
// pdfinfo, pdffonts, pdftoppm; xmllint), with its table refereed by the Poisson simulator: a noise-free
// swing of examples/ship.json is recorded, and every entry of the card must be the simulator's exact
// deviation on that compass course to the printed rounding.
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <cairo.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "binnacle/render/deviation_card.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/record/record.hpp"
#include "binnacle/ship/simulator.hpp"
#include "binnacle/system/process.hpp"
#include "cli_harness.hpp"

namespace binnacle::clitest {
namespace {

using json = nlohmann::json;

constexpr double kPi = 3.14159265358979323846;
constexpr double kMargin = 15.0 * 72.0 / 25.4;  // the card's margins, points

/// One table entry as printed: the compass course, the deviation (east positive) and the magnetic course.
struct Entry {
    double deviation = 0, magnetic = 0;
};

/// Every "CCC°  D.D°E  MMM.M°" in the text: the card's table entries by compass course.
std::map<int, Entry> table_entries(const std::string& text) {
    static const std::regex re(R"((\d{3})°\s+(\d+\.\d)°([EW]?)\s+(\d{3}\.\d)°)");
    std::map<int, Entry> out;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it) {
        const std::smatch& m = *it;
        const int course = std::stoi(m[1].str());
        double dev = std::stod(m[2].str());
        if (m[3].str() == "W") dev = -dev;
        EXPECT_FALSE(m[3].str().empty() && dev != 0.0) << "a deviation without E/W: " << m[0].str();
        EXPECT_EQ(out.count(course), 0u) << "course " << course << " printed twice";
        out[course] = {dev, std::stod(m[4].str())};
    }
    return out;
}

/// The exact deviation of examples/ship.json on compass course `kk` (degrees), from Poisson's equations.
double simulator_deviation(double kk) {
    std::ifstream in(examples_dir() / "ship.json");
    const json j = json::parse(in);
    PoissonShip ship;
    ship.a = j["a"], ship.b = j["b"], ship.c = j["c"], ship.d = j["d"], ship.e = j["e"], ship.f = j["f"];
    ship.P = j["P"], ship.Q = j["Q"];
    const EarthField field{j["H"].get<double>(), j["Z"].get<double>()};
    return on_compass_course(ship, field, kk * kPi / 180.0).deviation_rad * 180.0 / kPi;
}

/// Checks the entries against the exact deviations: 360/step entries, every course once, each within
/// the printed rounding (0.05°) of the referee, the magnetic course = compass course + deviation.
void expect_table(const std::map<int, Entry>& got, int step, const std::map<int, double>& exact) {
    ASSERT_EQ(got.size(), static_cast<std::size_t>(360 / step));
    for (int kk = 0; kk < 360; kk += step) {
        SCOPED_TRACE("compass course " + std::to_string(kk));
        ASSERT_EQ(got.count(kk), 1u);
        ASSERT_EQ(exact.count(kk), 1u);
        const Entry& e = got.at(kk);
        const double d = exact.at(kk);
        EXPECT_LE(std::fabs(e.deviation - d), 0.05 + 1e-9) << "printed " << e.deviation << ", exact " << d;
        double mk = std::fmod(kk + d + 360.0, 360.0);
        double diff = std::fabs(e.magnetic - mk);
        diff = std::min(diff, 360.0 - diff);
        EXPECT_LE(diff, 0.05 + 1e-9) << "magnetic " << e.magnetic << ", exact " << mk;
    }
}

/// pdfinfo says the document has exactly one page.
bool one_page(const std::string& pdfinfo) { return std::regex_search(pdfinfo, std::regex("\nPages: +1\n")); }

std::string coefficient_text(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%+.2f°", v);
    std::string s = buf;
    if (s == "-0.00°") s = "+0.00°";
    return s;
}

/// Dark pixels (luminance < 96) and the size of a PNG, decoded by cairo.
struct PngInfo {
    bool ok = false;
    int width = 0, height = 0;
    long dark = 0;
};
PngInfo decode_png(const fs::path& p) {
    PngInfo info;
    cairo_surface_t* s = cairo_image_surface_create_from_png(p.c_str());
    if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
        cairo_surface_destroy(s);
        return info;
    }
    cairo_surface_flush(s);
    info.ok = true;
    info.width = cairo_image_surface_get_width(s);
    info.height = cairo_image_surface_get_height(s);
    const int stride = cairo_image_surface_get_stride(s);
    const unsigned char* data = cairo_image_surface_get_data(s);
    for (int y = 0; y < info.height; ++y) {
        const auto* row = reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
        for (int x = 0; x < info.width; ++x) {
            const std::uint32_t px = row[x];
            const unsigned r = (px >> 16) & 0xFFu, g = (px >> 8) & 0xFFu, b = px & 0xFFu;
            if (0.299 * r + 0.587 * g + 0.114 * b < 96.0) ++info.dark;
        }
    }
    cairo_surface_destroy(s);
    return info;
}

/// The big-endian width and height of a PNG's IHDR, or {0, 0} when the bytes are not a PNG.
std::pair<long, long> png_ihdr(const std::string& bytes) {
    static const std::string signature("\x89PNG\r\n\x1a\n", 8);
    if (bytes.size() < 24 || bytes.compare(0, 8, signature) != 0 || bytes.compare(12, 4, "IHDR") != 0) return {0, 0};
    const auto be32 = [&](std::size_t at) {
        long v = 0;
        for (std::size_t k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(bytes[at + k]);
        return v;
    };
    return {be32(16), be32(20)};
}

/// pdftotext -bbox's words with their boxes (points).
struct Word {
    double x_min, y_min, x_max, y_max;
    std::string text;
};
std::vector<Word> bbox_words(const std::string& html) {
    static const std::regex re(
        R"re(<word xMin="([0-9.]+)" yMin="([0-9.]+)" xMax="([0-9.]+)" yMax="([0-9.]+)">([^<]*)</word>)re");
    std::vector<Word> out;
    for (auto it = std::sregex_iterator(html.begin(), html.end(), re); it != std::sregex_iterator(); ++it)
        out.push_back({std::stod((*it)[1]), std::stod((*it)[2]), std::stod((*it)[3]), std::stod((*it)[4]), (*it)[5]});
    return out;
}

/// The contents of every <text> element, entities decoded.
std::vector<std::string> svg_texts(const std::string& svg) {
    static const std::regex re(R"(<text[^>]*>([^<]*)</text>)");
    std::vector<std::string> out;
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator(); ++it) {
        std::string t = (*it)[1];
        std::string u;
        for (std::size_t i = 0; i < t.size(); ++i) {
            if (t[i] != '&') {
                u += t[i];
                continue;
            }
            const std::size_t semi = t.find(';', i);
            const std::string ent = t.substr(i, semi - i + 1);
            if (ent == "&amp;") u += '&';
            else if (ent == "&lt;") u += '<';
            else if (ent == "&gt;") u += '>';
            else if (ent == "&quot;") u += '"';
            else if (ent == "&apos;" || ent == "&#39;") u += '\'';
            else u += ent;
            i = semi;
        }
        out.push_back(u);
    }
    return out;
}

class CardTest : public CliTest {
protected:
    std::string db() const { return (dir() / "record.db").string(); }

    RunResult ok(const std::vector<std::string>& args) const {
        RunResult r = bn(args);
        EXPECT_EQ(r.exit_code, 0) << r.describe();
        return r;
    }

    /// Runs a poppler or libxml2 tool.
    RunResult tool(const std::vector<std::string>& argv) const {
        RunResult r = run_process(argv, dir(), std::nullopt);
        EXPECT_TRUE(r.exited && r.exit_code == 0) << r.describe();
        return r;
    }
    std::string pdftotext(const std::string& pdf) const {
        return tool({"/usr/bin/pdftotext", "-layout", "-enc", "UTF-8", pdf, "-"}).out;
    }

    /// "Ålesund Trader" (IMO 9074729, SQXY) with compass "standard", swung noise-free on 8 headings of
    /// examples/ship.json at Gdańsk on 2026-11-28; `actualized`: checked on 045° on 2027-05-01.
    void make_record(bool actualized = false, const std::string& name = "Ålesund Trader") const {
        ok({"vessel", "add", "--name", name, "--imo", "9074729", "--call-sign", "SQXY", "--db", db()});
        ok({"compass", "add", "--vessel", "9074729", "--name", "standard", "--make", "C. Plath", "--serial", "12345",
            "--position", "monkey island", "--db", db()});
        ok({"simulate", "--ship", (examples_dir() / "ship.json").string(), "--step", "45", "-o", "swing.csv"});
        ok({"swing", "record", "swing.csv", "--vessel", "9074729", "--date", "2026-11-28", "--place", "Gdańsk",
            "--lat", "54.4", "--lon", "18.65", "--adjuster", "J. Kowalski", "--h-nt", "17500", "--z-nt", "46000",
            "--corrector", "B magnets;2;red forward;tray 3", "--corrector", "Flinders bar;;;150 mm", "--db", db()});
        if (actualized)
            ok({"actualize", "--vessel", "9074729", "--course", "045", "--deviation", "1.19E", "--hk-ratio", "0.9422",
                "--m-delta", "0.3", "--m-hk", "0.01", "--m-h", "0.01", "--m-lambda", "0.01", "--date", "2027-05-01",
                "--observer", "2/O Nowak", "--corrector-moves", "none needed", "--db", db()});
    }

    /// The exact deviations of the simulator on every 15° (binnacle simulate --step 15).
    std::map<int, double> simulated_every_15() const {
        const RunResult r = ok({"simulate", "--ship", (examples_dir() / "ship.json").string(), "--step", "15"});
        std::map<int, double> out;
        std::istringstream in(r.out);
        std::string line;
        std::getline(in, line);  // header
        while (std::getline(in, line)) {
            const auto comma = line.find(',');
            const auto comma2 = line.find(',', comma + 1);
            out[static_cast<int>(std::lround(std::stod(line.substr(0, comma))))] =
                std::stod(line.substr(comma + 1, comma2 - comma - 1));
        }
        return out;
    }

    /// The words of the PDF all inside the page's margins (nothing overflows the layout).
    void expect_inside_margins(const std::string& pdf, double width, double height) const {
        const std::string html = tool({"/usr/bin/pdftotext", "-bbox", "-enc", "UTF-8", pdf, "-"}).out;
        const auto words = bbox_words(html);
        ASSERT_GT(words.size(), 100u) << html.substr(0, 2000);
        for (const Word& w : words) {
            EXPECT_GE(w.x_min, kMargin - 1.0) << w.text;
            EXPECT_LE(w.x_max, width - kMargin + 1.0) << w.text;
            EXPECT_GE(w.y_min, kMargin - 1.0) << w.text;
            EXPECT_LE(w.y_max, height - kMargin + 3.0) << w.text;
        }
    }

    /// Nothing but the inputs in the directory: a refused card wrote nothing.
    void expect_only(const std::set<std::string>& names) const {
        for (const std::string& n : listing()) {
            if (n.rfind("record.db", 0) == 0) continue;  // the record and its -wal/-shm
            EXPECT_EQ(names.count(n), 1u) << "stray file " << n;
        }
    }
};

// ---- PDF ------------------------------------------------------------------------------------------------

// The library tests render cards in this process: free cairo's and fontconfig's caches at the end, as
// `binnacle card` does, so that LeakSanitizer (the asan preset) sees a clean exit.
class FontCaches : public ::testing::Environment {
public:
    void TearDown() override { binnacle::release_font_caches(); }
};
[[maybe_unused]] ::testing::Environment* const font_caches = ::testing::AddGlobalTestEnvironment(new FontCaches);

TEST_F(CardTest, PdfA4Every15DegreesMatchesTheSimulator) {
    make_record();
    const RunResult r = ok({"card", "--vessel", "9074729", "--date", "2027-01-10", "--db", db(), "-o", "card.pdf"});
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err, "");
    const std::string pdf = (dir() / "card.pdf").string();
    ASSERT_EQ(slurp(pdf).rfind("%PDF-", 0), 0u);

    const std::string info = tool({"/usr/bin/pdfinfo", pdf}).out;
    EXPECT_TRUE(one_page(info)) << info;
    EXPECT_TRUE(std::regex_search(info, std::regex(R"(Page size: +595\.2[78]\d* x 841\.89 pts \(A4\))"))) << info;
    EXPECT_TRUE(std::regex_search(info, std::regex("Title: +Deviation card — Ålesund Trader, standard\n"))) << info;
    EXPECT_TRUE(std::regex_search(info, std::regex("Creator: +binnacle [0-9]"))) << info;

    // Every font embedded, DejaVu Sans among them.
    const std::string fonts = tool({"/usr/bin/pdffonts", pdf}).out;
    std::istringstream fl(fonts);
    std::string line;
    int n_fonts = 0, n_dejavu = 0;
    bool body = false;
    while (std::getline(fl, line)) {
        if (line.rfind("----", 0) == 0) {
            body = true;
            continue;
        }
        if (!body || line.empty()) continue;
        ++n_fonts;
        if (line.find("DejaVuSans") != std::string::npos) ++n_dejavu;
        std::istringstream ws(line.substr(line.find(' ')));
        std::vector<std::string> cols;
        for (std::string w; ws >> w;) cols.push_back(w);
        // name | type words… | encoding | emb | sub | uni | object ID (2 words): emb is the 5th from the end.
        ASSERT_GE(cols.size(), 6u) << line;
        EXPECT_EQ(cols[cols.size() - 5], "yes") << "not embedded: " << line;
    }
    EXPECT_GE(n_fonts, 1) << fonts;
    EXPECT_EQ(n_dejavu, n_fonts) << fonts;

    const std::string text = pdftotext(pdf);
    for (const char* s : {"DEVIATION CARD", "Ålesund Trader", "9074729", "SQXY", "standard", "C. Plath", "12345",
                          "monkey island", "2026-11-28", "Gdańsk", "54°24.0′N", "018°39.0′E", "J. Kowalski",
                          "17500 nT", "46000 nT", "B magnets: 2, red forward, tray 3", "Flinders bar: 150 mm",
                          "Printed 2027-01-10", "Status on 2027-01-10: valid — table good until 2027-11-28",
                          "No actualization since the full adjustment of 2026-11-28", "Largest deviation",
                          "within the 3° limit", "COMPASS ADJUSTER", "MASTER", "signature", "date", "name",
                          "every 15° of compass course", "print at 100 % scale"})
        EXPECT_NE(text.find(s), std::string::npos) << "missing \"" << s << "\" in\n" << text;

    // The coefficients and λ the record holds.
    const json h = bn_json({"history", "--vessel", "9074729", "--json", "--db", db()});
    const json& adj = h["compasses"][0]["history"][0];
    for (const char* k : {"A", "B", "C", "D", "E"})
        EXPECT_NE(text.find(coefficient_text(adj["coefficients"][k].get<double>())), std::string::npos)
            << k << " " << coefficient_text(adj["coefficients"][k].get<double>());
    char lam[32];
    std::snprintf(lam, sizeof lam, "λ = %.4f", adj["lambda"].get<double>());
    EXPECT_NE(text.find(lam), std::string::npos) << lam;

    expect_table(table_entries(text), 15, simulated_every_15());
    expect_inside_margins(pdf, 595.276, 841.890);

    // Rendered by poppler: a PNG of the page at 50 dpi, with ink on it.
    tool({"/usr/bin/pdftoppm", "-png", "-r", "50", "-singlefile", pdf, (dir() / "page").string()});
    const PngInfo png = decode_png(dir() / "page.png");
    ASSERT_TRUE(png.ok);
    EXPECT_NEAR(png.width, 595.276 * 50 / 72, 1.0);
    EXPECT_NEAR(png.height, 841.890 * 50 / 72, 1.0);
    EXPECT_GT(png.dark, 2000) << "a blank page?";
    EXPECT_LT(png.dark, png.width * png.height / 3) << "a black page?";
}

TEST_F(CardTest, LetterEvery10DegreesIsOnePage) {
    make_record();
    ok({"card", "--vessel", "Ålesund Trader", "--compass", "standard", "--paper", "letter", "--step", "10", "--date",
        "2027-01-10", "--db", db(), "-o", "card.pdf"});
    const std::string pdf = (dir() / "card.pdf").string();
    const std::string info = tool({"/usr/bin/pdfinfo", pdf}).out;
    EXPECT_TRUE(one_page(info)) << info;
    EXPECT_TRUE(std::regex_search(info, std::regex(R"(Page size: +612 x 792 pts \(letter\))"))) << info;
    const std::string text = pdftotext(pdf);
    EXPECT_NE(text.find("every 10° of compass course"), std::string::npos) << text;
    std::map<int, double> exact;
    for (int kk = 0; kk < 360; kk += 10) exact[kk] = simulator_deviation(kk);
    expect_table(table_entries(text), 10, exact);
    expect_inside_margins(pdf, 612, 792);
}

TEST_F(CardTest, A4Every10DegreesFitsToo) {
    make_record(true);
    ok({"card", "--vessel", "9074729", "--step", "10", "--date", "2027-06-01", "--db", db(), "-o", "card.pdf"});
    const std::string pdf = (dir() / "card.pdf").string();
    EXPECT_TRUE(one_page(tool({"/usr/bin/pdfinfo", pdf}).out));
    EXPECT_EQ(table_entries(pdftotext(pdf)).size(), 36u);
    expect_inside_margins(pdf, 595.276, 841.890);
}

TEST_F(CardTest, ShowsTheLastActualization) {
    make_record(true);
    ok({"card", "--vessel", "9074729", "--date", "2027-06-01", "--db", db(), "-o", "card.pdf"});
    const std::string text = pdftotext((dir() / "card.pdf").string());
    for (const char* s : {"Status on 2027-06-01: prolonged — table good until 2028-04-30",
                          "Last actualization 2027-05-01 on compass course 045.0°: ΔB +0.00°, ΔC +0.00° (accuracy ±",
                          "Observer 2/O Nowak. Corrector moves: none needed"})
        EXPECT_NE(text.find(s), std::string::npos) << "missing \"" << s << "\" in\n" << text;
    EXPECT_EQ(text.find("No actualization since"), std::string::npos);
}

TEST_F(CardTest, OverdueTableShowsItsWarning) {
    make_record();
    ok({"card", "--vessel", "9074729", "--date", "2029-03-01", "--db", db(), "-o", "card.pdf"});
    const std::string text = pdftotext((dir() / "card.pdf").string());
    EXPECT_NE(text.find("Status on 2029-03-01: full adjustment due"), std::string::npos) << text;
    EXPECT_NE(text.find("Warning: the full adjustment of 2026-11-28"), std::string::npos) << text;
}

TEST_F(CardTest, PdfToStandardOutputWhenNotATerminal) {
    make_record();
    const RunResult r = run_process({exe_path(), "card", "--vessel", "9074729", "--db", db()}, dir(), std::nullopt);
    ASSERT_EQ(r.exit_code, 0) << r.describe();
    EXPECT_EQ(r.out.rfind("%PDF-", 0), 0u);
    EXPECT_NE(r.out.find("%%EOF"), std::string::npos);
}

// ---- SVG and PNG ----------------------------------------------------------------------------------------

TEST_F(CardTest, SvgHasRealTextAndTheSameTable) {
    make_record();
    const RunResult r = ok({"card", "--vessel", "9074729", "--format", "svg", "--date", "2027-01-10", "--db", db()});
    ASSERT_EQ(r.exit_code, 0);
    const fs::path svg = write_file("card.svg", r.out);
    tool({"/usr/bin/xmllint", "--noout", svg.string()});
    EXPECT_NE(r.out.find("viewBox=\"0 0 595.276 841.890\""), std::string::npos);
    EXPECT_NE(r.out.find("font-family=\"DejaVu Sans, sans-serif\""), std::string::npos);
    EXPECT_EQ(r.out.find("<path"), std::string::npos) << "glyphs as paths?";
    const auto texts = svg_texts(r.out);
    EXPECT_GT(texts.size(), 150u);
    std::string joined;
    for (const auto& t : texts) {
        joined += t;
        joined += '\n';
    }
    for (const char* s : {"DEVIATION CARD", "Ålesund Trader", "9074729", "Gdańsk", "J. Kowalski", "COMPASS ADJUSTER",
                          "MASTER", "Status on 2027-01-10: valid — table good until 2027-11-28"})
        EXPECT_NE(joined.find(s), std::string::npos) << s;
    expect_table(table_entries(joined), 15, simulated_every_15());
}

TEST_F(CardTest, SvgLetterEvery10Degrees) {
    make_record();
    ok({"card", "--vessel", "9074729", "--step", "10", "--paper", "letter", "--db", db(), "-o", "card.svg"});
    const std::string svg = read_file("card.svg");
    tool({"/usr/bin/xmllint", "--noout", (dir() / "card.svg").string()});
    EXPECT_NE(svg.find("viewBox=\"0 0 612.000 792.000\""), std::string::npos);
    std::string joined;
    for (const auto& t : svg_texts(svg)) joined += t + "\n";
    std::map<int, double> exact;
    for (int kk = 0; kk < 360; kk += 10) exact[kk] = simulator_deviation(kk);
    expect_table(table_entries(joined), 10, exact);
}

TEST_F(CardTest, PngAt150Dpi) {
    make_record();
    ok({"card", "--vessel", "9074729", "--db", db(), "-o", "card.png"});
    const std::string a4 = read_file("card.png");
    EXPECT_EQ(png_ihdr(a4), std::make_pair(1240L, 1754L));
    const PngInfo info = decode_png(dir() / "card.png");
    ASSERT_TRUE(info.ok);
    EXPECT_GT(info.dark, 10000);
    ok({"card", "--vessel", "9074729", "--paper", "letter", "--db", db(), "-o", "letter.PNG"});
    EXPECT_EQ(png_ihdr(read_file("letter.PNG")), std::make_pair(1275L, 1650L));
}

TEST_F(CardTest, FormatFromTheExtensionElsePdf) {
    make_record();
    ok({"card", "--vessel", "9074729", "--db", db(), "-o", "a.svg"});
    EXPECT_EQ(read_file("a.svg").rfind("<?xml", 0), 0u);
    ok({"card", "--vessel", "9074729", "--db", db(), "-o", "a.card"});
    EXPECT_EQ(read_file("a.card").rfind("%PDF-", 0), 0u);
    ok({"card", "--vessel", "9074729", "--db", db(), "--format", "PNG", "-o", "b.out"});
    EXPECT_NE(png_ihdr(read_file("b.out")).first, 0);
    const RunResult help = ok({"card", "--help"});
    EXPECT_NE(help.out.find("Examples:"), std::string::npos);
    EXPECT_NE(help.out.find("binnacle card --vessel"), std::string::npos);
}

// ---- long and hostile text --------------------------------------------------------------------------------

TEST_F(CardTest, LongTextIsCutNeverOverflows) {
    std::string name;
    while (name.size() < 190) name += "Gdańsk Ålesund ";
    name.resize(190);
    while ((static_cast<unsigned char>(name.back()) & 0xC0u) == 0x80u || static_cast<unsigned char>(name.back()) >= 0xC0u)
        name.pop_back();
    ok({"vessel", "add", "--name", name, "--imo", "9074729", "--call-sign", std::string(20, 'W'), "--db", db()});
    ok({"compass", "add", "--vessel", "9074729", "--name", std::string(120, 'M'), "--make", std::string(150, 'K'),
        "--position", std::string(150, 'P'), "--db", db()});
    ok({"simulate", "--ship", (examples_dir() / "ship.json").string(), "--step", "45", "-o", "swing.csv"});
    std::string words;
    for (int i = 0; i < 80; ++i) words += "heeling magnet moved two trays down ";
    std::vector<std::string> args = {"swing", "record", "swing.csv", "--vessel", "9074729", "--date", "2026-11-28",
                                     "--place", std::string(190, 'X'), "--adjuster", std::string(190, 'J'),
                                     "--correctors-text", words, "--db", db()};
    for (int i = 0; i < 9; ++i) {
        args.push_back("--corrector");
        args.push_back("D spheres " + std::to_string(i) + ";2;" + std::string(100, 's') + ";" + std::string(100, 'p'));
    }
    ok(args);
    for (const std::string paper : {"a4", "letter"}) {
        SCOPED_TRACE(paper);
        const std::string out = "long-" + paper + ".pdf";
        ok({"card", "--vessel", "9074729", "--step", "10", "--paper", paper, "--date", "2029-06-01", "--db", db(), "-o",
            out});
        const std::string pdf = (dir() / out).string();
        EXPECT_TRUE(one_page(tool({"/usr/bin/pdfinfo", pdf}).out));
        const std::string text = pdftotext(pdf);
        EXPECT_NE(text.find("…"), std::string::npos);
        EXPECT_NE(text.find("Gdańsk Ålesund"), std::string::npos);
        EXPECT_NE(text.find("more (see binnacle history)"), std::string::npos) << text;
        EXPECT_EQ(table_entries(text).size(), 36u);
        expect_inside_margins(pdf, paper == "a4" ? 595.276 : 612.0, paper == "a4" ? 841.890 : 792.0);
    }
    const RunResult svg = ok({"card", "--vessel", "9074729", "--format", "svg", "--db", db()});
    tool({"/usr/bin/xmllint", "--noout", write_file("long.svg", svg.out).string()});
}

TEST_F(CardTest, MarkupInNamesIsEscaped) {
    make_record(false, "<Tug & \"Sons\"> 'Ltd' ]]>");
    const RunResult svg = ok({"card", "--vessel", "9074729", "--format", "svg", "--db", db()});
    tool({"/usr/bin/xmllint", "--noout", write_file("card.svg", svg.out).string()});
    bool found = false;
    for (const auto& t : svg_texts(svg.out)) found = found || t.find("<Tug & \"Sons\"> 'Ltd' ]]>") != std::string::npos;
    EXPECT_TRUE(found);
    ok({"card", "--vessel", "9074729", "--db", db(), "-o", "card.pdf"});
    EXPECT_NE(pdftotext((dir() / "card.pdf").string()).find("<Tug & \"Sons\"> 'Ltd' ]]>"), std::string::npos);
}

// ---- refused --------------------------------------------------------------------------------------------

TEST_F(CardTest, BadInputIsRefusedAndNothingWritten) {
    make_record();
    ok({"vessel", "add", "--name", "Tug", "--db", db()});
    ok({"compass", "add", "--vessel", "Tug", "--db", db()});
    const std::set<std::string> inputs = {"swing.csv"};
    struct Case {
        std::vector<std::string> args;
        std::string message;
    };
    const std::vector<Case> cases = {
        {{"--vessel", "Nonesuch"}, "Nonesuch"},
        {{"--vessel", "Tug"}, "no full adjustment recorded: record a swing first (binnacle swing record)"},
        {{"--vessel", "9074729", "--compass", "steering"}, "steering"},
        {{"--vessel", "9074729", "--format", "bmp"}, "bmp"},
        {{"--vessel", "9074729", "--step", "7"}, "15 or 10"},
        {{"--vessel", "9074729", "--step", "nan"}, "15 or 10"},
        {{"--vessel", "9074729", "--paper", "a5"}, "a5"},
        {{"--vessel", "9074729", "--date", "2027-13-45"}, "--date"},
        {{"--vessel", "9074729", "--step"}, ""},
        {{"--bogus"}, ""},
    };
    for (const Case& c : cases) {
        std::vector<std::string> args = {"card"};
        args.insert(args.end(), c.args.begin(), c.args.end());
        args.insert(args.end(), {"--db", db(), "-o", "card.pdf"});
        const RunResult r = bn(args);
        SCOPED_TRACE(r.describe());
        EXPECT_EQ(r.exit_code, 2);
        EXPECT_EQ(r.out, "");
        EXPECT_EQ(count_lines(r.err), 1u);
        EXPECT_NE(r.err.find(c.message), std::string::npos);
        expect_only(inputs);
    }
    // The Tug's message names the vessel and compass.
    const RunResult tug = bn({"card", "--vessel", "Tug", "--db", db()});
    EXPECT_NE(tug.err.find("vessel \"Tug\", compass \"standard\""), std::string::npos) << tug.err;

    // A missing record: refused, and not created.
    const RunResult missing = bn({"card", "--vessel", "9074729", "--db", (dir() / "none.db").string(), "-o", "x.pdf"});
    EXPECT_EQ(missing.exit_code, 2) << missing.describe();
    EXPECT_FALSE(fs::exists(dir() / "none.db"));

    // An output directory that does not exist: a failure (1), nothing written.
    const RunResult nodir = bn({"card", "--vessel", "9074729", "--db", db(), "-o", "no/such/dir/card.pdf"});
    EXPECT_EQ(nodir.exit_code, 1) << nodir.describe();
    EXPECT_EQ(count_lines(nodir.err), 1u) << nodir.describe();
    EXPECT_FALSE(fs::exists(dir() / "no"));
    expect_only(inputs);
}

/// Runs binnacle with standard output (and error) on a pseudo-terminal; returns its exit status and all
/// it printed.
std::pair<int, std::string> run_on_terminal(const std::vector<std::string>& args, const fs::path& cwd) {
    const int master = ::posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
    if (master < 0 || ::grantpt(master) != 0 || ::unlockpt(master) != 0) return {-1, "no pty"};
    const char* slave_name = ::ptsname(master);
    if (!slave_name) return {-1, "no pty name"};
    const std::string slave(slave_name);
    std::vector<std::string> argv = {exe_path()};
    argv.insert(argv.end(), args.begin(), args.end());
    system::ProcessOptions o;
    o.cwd = cwd.string();
    o.terminal = slave;
    system::ChildProcess child(argv, o);
    std::string out;
    char buf[4096];
    for (;;) {
        const ssize_t n = ::read(master, buf, sizeof buf);
        if (n > 0) out.append(buf, static_cast<std::size_t>(n));
        else if (n < 0 && errno == EINTR) continue;
        else break;  // EIO once the child has closed the terminal
    }
    const system::ProcessResult r = child.wait();
    ::close(master);
    return {r.exited ? r.exit_code : 128 + r.term_signal, out};
}

TEST_F(CardTest, RefusesPdfOrPngOnATerminal) {
    make_record();
    for (const std::string format : {"pdf", "png"}) {
        const auto [code, out] = run_on_terminal({"card", "--vessel", "9074729", "--format", format, "--db", db()}, dir());
        EXPECT_EQ(code, 2) << out;
        EXPECT_NE(out.find("refusing to write"), std::string::npos) << out;
        EXPECT_EQ(out.find("%PDF"), std::string::npos);
    }
    const auto [code, out] = run_on_terminal({"card", "--vessel", "9074729", "--format", "svg", "--db", db()}, dir());
    EXPECT_EQ(code, 0) << out.substr(0, 300);
    EXPECT_NE(out.find("<svg"), std::string::npos);
}

// ---- the library ----------------------------------------------------------------------------------------

TEST(CardLibrary, NamesAndSizes) {
    EXPECT_EQ(card_format_from("PDF"), CardFormat::pdf);
    EXPECT_EQ(card_format_from("svg"), CardFormat::svg);
    EXPECT_EQ(card_format_from("Png"), CardFormat::png);
    EXPECT_THROW(card_format_from("bmp"), InputError);
    EXPECT_EQ(paper_from("A4"), Paper::a4);
    EXPECT_EQ(paper_from("letter"), Paper::letter);
    EXPECT_THROW(paper_from("a5"), InputError);
    EXPECT_NEAR(page_size(Paper::a4).width_pt, 595.276, 1e-3);
    EXPECT_NEAR(page_size(Paper::a4).height_pt, 841.890, 1e-3);
    EXPECT_EQ(png_size(Paper::a4).width, 1240);
    EXPECT_EQ(png_size(Paper::a4).height, 1754);
    EXPECT_EQ(png_size(Paper::letter).width, 1275);
    EXPECT_EQ(png_size(Paper::letter).height, 1650);
}

class CardApi : public CliTest {};

TEST_F(CardApi, FromTheRecordAndEveryFormat) {
    const std::string path = (dir() / "api.db").string();
    Record r(path, Record::Mode::read_write);
    Vessel v;
    v.name = "Gdańsk";
    const auto vid = r.add_vessel(v);
    Compass c;
    c.vessel_id = vid;
    c.name = "standard";
    const auto cid = r.add_compass(c);
    CardOptions o;
    o.status.today_days = days_from_iso_date("2027-01-01", "today");
    try {
        (void)card_from_record(r, vid, cid, o);
        ADD_FAILURE() << "no error without an adjustment";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("no full adjustment recorded"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("Gdańsk"), std::string::npos) << e.what();
    }
    Adjustment a;
    a.compass_id = cid;
    a.date = "2026-11-28";
    a.A = 0.3, a.B = -4.2, a.C = 2.9, a.D = 1.1, a.E = -0.2;
    a.correctors_text = std::string(3000, 'x');  // one unbreakable word
    for (int k = 0; k < 8; ++k) {
        RecordedObservation ob;
        ob.compass_course = 45.0 * k;
        a.observations.push_back(ob);
    }
    r.add_adjustment(a);
    o.step_deg = 7;
    EXPECT_THROW((void)card_from_record(r, vid, cid, o), InputError);
    o.step_deg = 10;
    const DeviationCard card = card_from_record(r, vid, cid, o);
    EXPECT_EQ(card.table.size(), 36u);
    EXPECT_EQ(card.state, "valid");
    EXPECT_EQ(card.printed_date, "2027-01-01");
    EXPECT_FALSE(card.last_actualization);
    EXPECT_EQ(card.curve_course_deg.size(), card.curve_deviation_deg.size());
    for (const CardFormat f : {CardFormat::pdf, CardFormat::svg, CardFormat::png})
        for (const Paper p : {Paper::a4, Paper::letter}) {
            const std::string bytes = render_card(card, f, p);
            EXPECT_GT(bytes.size(), 1000u) << to_string(f) << " " << to_string(p);
        }
    // Invalid UTF-8 or control characters (which the record refuses) still make a sound SVG.
    DeviationCard odd = card;
    odd.vessel.name = std::string("bad \xC3\x28 \x01 \xFF end");
    const std::string svg = render_card(odd, CardFormat::svg, Paper::a4);
    write_file("odd.svg", svg);
    const RunResult lint = run_process({"/usr/bin/xmllint", "--noout", (dir() / "odd.svg").string()}, dir(), std::nullopt);
    EXPECT_EQ(lint.exit_code, 0) << lint.describe();
    EXPECT_FALSE(render_card(odd, CardFormat::pdf, Paper::a4).empty());
    // A bidirectional control (stored by an older record or another program) is shown as its escape:
    // the card never prints the name in another order than the one stored.
    DeviationCard bidi = card;
    bidi.vessel.name = "Exa\xE2\x80\xAEmple";
    const std::string bsvg = render_card(bidi, CardFormat::svg, Paper::a4);
    EXPECT_NE(bsvg.find("Exa\\u202emple"), std::string::npos);
    EXPECT_EQ(bsvg.find("\xE2\x80\xAE"), std::string::npos);
}

}  // namespace
}  // namespace binnacle::clitest
