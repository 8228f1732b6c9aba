// The man pages' roff escaping (apps/binnacle/man_pages.cpp), on hand-made text that would break a page
// written naively: a description that starts with a dot (a request) or an apostrophe, backslashes, option
// dashes, and characters outside ASCII (°, δ, λ, −, …, é, ń). The escapes are written out by hand, and the
// page is rendered by groff itself: no warning, and the text comes back as written.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "binnacle/system/process.hpp"
#include "man_pages.hpp"

namespace binnacle::cli {
namespace {

TEST(ManPageRoff, EscapesWhatRoffWouldReadAsMarkup) {
    EXPECT_EQ(roff_text("a\\b"), "a\\eb");
    EXPECT_EQ(roff_text("--step -o"), "\\-\\-step \\-o");
    EXPECT_EQ(roff_text(".TH not a request"), "\\&.TH not a request");
    EXPECT_EQ(roff_text("'br not a request"), "\\&\\(aqbr not a request");
    EXPECT_EQ(roff_text("line\n.SH\nx"), "line\n\\&.SH\nx");
    EXPECT_EQ(roff_text("mid. dot and ' quote"), "mid. dot and \\(aq quote");
    EXPECT_EQ(roff_text("`x`"), "\\(gax\\(ga");
    EXPECT_EQ(roff_text("54°21'N"), "54\\[u00B0]21\\(aqN");
    EXPECT_EQ(roff_text("δ λ − … é"), "\\[u03B4] \\[u03BB] \\[u2212] \\[u2026] \\[u00E9]");
    EXPECT_EQ(roff_text("Gdańsk"), "Gda\\[u0144]sk");
    EXPECT_EQ(roff_text("\xF0\x9F\x9A\xA2"), "\\[u1F6A2]");  // a ship, outside the BMP
    EXPECT_EQ(roff_text("bad \xC3 byte"), "bad \\[uFFFD] byte");
    EXPECT_EQ(roff_text("cut \xE2\x88"), "cut \\[uFFFD]\\[uFFFD]");
}

/// `argv` run with `input` on its standard input.
system::ProcessResult piped(const std::vector<std::string>& argv, const std::string& input) {
    system::ProcessOptions options;
    options.input = input;
    return system::run_process(argv, options);
}

TEST(ManPageRoff, APageOfHostileTextRendersWithoutWarningsAndReadsBack) {
    CommandInfo c;
    c.path = "observe sun";
    c.description = ".the sun's bearing: \\ backslash, 54°21'N, δ and λ, −3° … café in Gdańsk";
    OptionInfo o;
    o.name = "-x,--ex-ample";
    o.long_names = {"ex-ample"};
    o.short_names = {"x"};
    o.type = "TEXT:{a.b,'c}";
    o.default_value = ".5";
    o.description = "'starts with a quote; \\fB not bold \\n, ends with a dot.";
    c.options.push_back(o);
    c.examples = ".  binnacle observe sun --lat 54°30'N \\\n      --compass-bearing 071.5   # λ\n";
    const ManPage page = command_man_page(c, {c}, ManSettings{"9.8.7", "/usr/share/binnacle/wmm", "/usr/libexec"});
    EXPECT_EQ(page.name, "binnacle-observe-sun");
    for (unsigned char ch : page.roff) ASSERT_LT(ch, 0x80) << "not ASCII: " << page.roff;

    const auto warnings = piped({"/usr/bin/groff", "-man", "-ww", "-z"}, page.roff);
    ASSERT_TRUE(warnings.exited) << warnings.err;
    EXPECT_EQ(warnings.out + warnings.err, "");
    const auto text = piped({"/usr/bin/groff", "-man", "-Tutf8", "-rLL=200n"}, page.roff);
    ASSERT_EQ(text.exit_code, 0) << text.err;
    const auto plain = piped({"/usr/bin/col", "-bx"}, text.out);
    auto norm = [](const std::string& s) {
        std::string out;
        for (char ch : s) {
            if (ch == ' ' || ch == '\n' || ch == '\t') {
                if (!out.empty() && out.back() != ' ') out += ' ';
            } else {
                out += ch;
            }
        }
        return out;
    };
    const std::string rendered = norm(plain.out);
    for (const std::string want :
         {".the sun's bearing: \\ backslash, 54°21'N, δ and λ, −3° … café in Gdańsk",
          "'starts with a quote; \\fB not bold \\n, ends with a dot.", "-x, --ex-ample TEXT:{a.b,'c}", "Default: .5.",
          "One of a.b, 'c.", ". binnacle observe sun --lat 54°30'N \\", "--compass-bearing 071.5 # λ", "binnacle 9.8.7"})
        EXPECT_NE(rendered.find(want), std::string::npos) << "missing \"" << want << "\" in\n" << plain.out;
}

}  // namespace
}  // namespace binnacle::cli
