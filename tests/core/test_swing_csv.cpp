// swing_csv.hpp: the swing file, good and hostile. Every refusal is an InputError naming the source, the
// line and (for a field's content) the field.
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/ship/simulator.hpp"
#include "binnacle/core/swing_csv.hpp"

namespace {

using binnacle::InputError;
using binnacle::Observation;

std::vector<Observation> read(const std::string& text) {
    std::istringstream in(text);
    return binnacle::read_swing_csv(in, "swing.csv");
}

/// The text must be refused with an InputError on `line` (0: none) naming `field` (empty: none) and
/// containing `needle` in its message.
void expect_refused(const std::string& text, long line, const std::string& field, const std::string& needle = {}) {
    try {
        (void)read(text);
        ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_EQ(e.source(), "swing.csv") << what;
        EXPECT_EQ(e.line(), line) << what;
        EXPECT_EQ(e.field(), field) << what;
        if (line > 0) {
            EXPECT_NE(what.find("swing.csv:" + std::to_string(line) + ":"), std::string::npos) << what;
        } else {
            EXPECT_EQ(what.rfind("swing.csv: ", 0), 0u) << what;
        }
        if (!field.empty()) {
            EXPECT_NE(what.find("field '" + field + "'"), std::string::npos) << what;
        }
        if (!needle.empty()) {
            EXPECT_NE(what.find(needle), std::string::npos) << what;
        }
    } catch (const std::exception& e) {
        ADD_FAILURE() << "not an InputError: " << e.what();
    }
}

const std::string header = "compass_course,deviation,hk_ratio\n";

// ---------------------------------------------------------------------------------------------------------
// Good input
// ---------------------------------------------------------------------------------------------------------

TEST(SwingCsv, ReadsASimpleFile) {
    const auto obs = read("# swing of 12 March\ncompass_course,deviation,hk_ratio\n000,1.5E,0.962\n045,-0.75,0.985\n");
    ASSERT_EQ(obs.size(), 2u);
    EXPECT_EQ(obs[0].compass_course_deg, 0.0);
    EXPECT_EQ(obs[0].deviation_deg, 1.5);
    EXPECT_EQ(obs[0].hk_ratio, 0.962);
    EXPECT_TRUE(obs[0].has_hk_ratio);
    EXPECT_EQ(obs[0].line, 3);
    EXPECT_EQ(obs[1].compass_course_deg, 45.0);
    EXPECT_EQ(obs[1].deviation_deg, -0.75);
    EXPECT_EQ(obs[1].line, 4);
}

TEST(SwingCsv, ReadsEverythingAFriendlyFileMayContain) {
    // BOM, CR LF, comments and blank (and blank-looking) lines, columns in another order and case, a note
    // column, an empty hk_ratio, quoted fields, navigator's notation, no newline at the end.
    const std::string text =
        "\xEF\xBB\xBF# a swing off the breakwater\r\n"
        "\r\n"
        "Note, deviation ,hk_ratio,Compass_Course\r\n"
        "first light,3.5E,0.98,045\r\n"
        ",2W,,090\r\n"
        "# a comment between observations\r\n"
        "   \t \r\n"
        "x,\"3\xC2\xB0" "30'E\",1.01,NE\r\n"
        "y,-1.25,0.97,180.5\r\n"
        "z,3 30 W,0.99,SSW\r\n"
        "w,0.5e,1,360";
    const auto obs = read(text);
    ASSERT_EQ(obs.size(), 6u);
    struct Want {
        double kk, dev;
        bool has_hk;
        double hk;
        long line;
    };
    const std::vector<Want> want{{45, 3.5, true, 0.98, 4},    {90, -2, false, 0, 5},        {45, 3.5, true, 1.01, 8},
                                 {180.5, -1.25, true, 0.97, 9}, {202.5, -3.5, true, 0.99, 10}, {0, 0.5, true, 1, 11}};
    for (std::size_t i = 0; i < want.size(); ++i) {
        SCOPED_TRACE(i);
        EXPECT_EQ(obs[i].compass_course_deg, want[i].kk);
        EXPECT_EQ(obs[i].deviation_deg, want[i].dev);
        EXPECT_EQ(obs[i].has_hk_ratio, want[i].has_hk);
        if (want[i].has_hk) {
            EXPECT_EQ(obs[i].hk_ratio, want[i].hk);
        }
        EXPECT_EQ(obs[i].line, want[i].line);
    }
    EXPECT_EQ(obs[0].note, "first light");  // the note column is kept with the observation
    EXPECT_EQ(obs[1].note, "");
    EXPECT_EQ(obs[3].note, "y");
}

TEST(SwingCsv, AWrittenLineTheReaderWouldRefuseIsNotWritten) {
    // A note of 2 100 quotes is written quoted, each quote doubled: 4 202 bytes with the enclosing pair,
    // past the reader's 4 096. The writer refuses it, naming the observation, and writes nothing (found
    // by the swing_csv fuzz target: fuzz/regressions/swing_csv/note-quotes-doubled-past-the-line-limit.csv).
    Observation ok, long_note;
    ok.compass_course_deg = 10;
    long_note.compass_course_deg = 20;
    long_note.note = std::string(2100, '"');
    std::ostringstream out;
    try {
        binnacle::write_swing_csv(out, {ok, long_note});
        FAIL() << "written:\n" << out.str().substr(0, 200);
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("observation 2's line would be longer than 4096 bytes"), std::string::npos)
            << e.what();
    }
    EXPECT_TRUE(out.str().empty());
    // 2 000 quotes come out at 4 002 bytes and read back.
    long_note.note = std::string(2000, '"');
    binnacle::write_swing_csv(out, {ok, long_note});
    std::istringstream in(out.str());
    const auto back = binnacle::read_swing_csv(in, "written");
    ASSERT_EQ(back.size(), 2u);
    EXPECT_EQ(back[1].note, long_note.note);
}

TEST(SwingCsv, KeepsTheSourceColumn) {
    const auto obs = read("compass_course,deviation,source,note\n000,1.5E,leading line,swung at dawn\n090,2W,sun,\n");
    ASSERT_EQ(obs.size(), 2u);
    EXPECT_EQ(obs[0].source, "leading line");
    EXPECT_EQ(obs[0].note, "swung at dawn");
    EXPECT_EQ(obs[1].source, "sun");
    EXPECT_EQ(obs[1].note, "");
    expect_refused("compass_course,deviation,source,source\n0,1,a,b\n", 1, "", "twice");
}

TEST(SwingCsv, ByteOrderMarkBeforeTheHeader) {
    const auto obs = read("\xEF\xBB\xBF" "compass_course,deviation\r\n045,1.5E\r\n");
    ASSERT_EQ(obs.size(), 1u);
    EXPECT_EQ(obs[0].compass_course_deg, 45.0);
    EXPECT_EQ(obs[0].line, 2);
    // Only at the very start: a BOM on a later line is text where a number belongs.
    expect_refused("compass_course,deviation\n\xEF\xBB\xBF" "045,1.5E\n", 2, "compass_course");
}

TEST(SwingCsv, HeaderWithoutHkRatio) {
    const auto obs = read("deviation,compass_course\n-2,270\n1.5,90\n");
    ASSERT_EQ(obs.size(), 2u);
    EXPECT_EQ(obs[0].compass_course_deg, 270.0);
    EXPECT_EQ(obs[0].deviation_deg, -2.0);
    EXPECT_FALSE(obs[0].has_hk_ratio);
}

TEST(SwingCsv, LineOfTheMaximumLengthIsAccepted) {
    const std::string line = "0,1" + std::string(binnacle::swing_csv_max_line - 3, ' ');
    ASSERT_EQ(line.size(), 4096u);
    const auto obs = read("compass_course,deviation\n" + line + "\n45,2\n");
    ASSERT_EQ(obs.size(), 2u);
    EXPECT_EQ(obs[0].deviation_deg, 1.0);
    EXPECT_EQ(read("compass_course,deviation\n" + line).size(), 1u);  // also without a final newline
}

TEST(SwingCsv, ExactlyTheMaximumNumberOfRowsIsAccepted) {
    std::string text = "compass_course,deviation\n";
    text.reserve(binnacle::swing_csv_max_rows * 8);
    for (std::size_t i = 0; i < binnacle::swing_csv_max_rows; ++i) text += std::to_string(i % 360) + ",1.5\n";
    const auto obs = read(text);
    ASSERT_EQ(obs.size(), binnacle::swing_csv_max_rows);
    EXPECT_EQ(obs.back().compass_course_deg, static_cast<double>((binnacle::swing_csv_max_rows - 1) % 360));
}

// ---------------------------------------------------------------------------------------------------------
// Hostile input
// ---------------------------------------------------------------------------------------------------------

TEST(SwingCsv, RefusesMissingOrBadHeaders) {
    expect_refused("045,1.5E,0.98\n090,2W,0.99\n", 1, "", "header");
    expect_refused("# comment\n-5,1\n", 2, "", "number");
    expect_refused("compass_course,deviation,speed\n0,1,12\n", 1, "", "speed");
    expect_refused("compass_course,deviation,deviation\n0,1,1\n", 1, "", "twice");
    expect_refused("compass_course,Compass_Course,deviation\n0,0,1\n", 1, "", "twice");
    expect_refused("compass_course,hk_ratio\n0,1\n", 1, "", "deviation");
    expect_refused("deviation\n1\n", 1, "", "compass_course");
    expect_refused("compass_course,,deviation\n0,,1\n", 1, "", "unknown column");
}

TEST(SwingCsv, RefusesWrongFieldCounts) {
    expect_refused(header + "0,1,0.98\n45,1,0.98,7\n", 3, "", "4 fields");
    expect_refused(header + "0,1\n", 2, "", "2 fields");
    expect_refused("compass_course,deviation\n0\n", 2, "", "1 field");
}

TEST(SwingCsv, RefusesTextWhereANumberBelongs) {
    expect_refused(header + "0,1,0.98\n45,abc,0.98\n", 3, "deviation", "abc");
    expect_refused(header + "x12,1,0.98\n", 2, "compass_course", "x12");
    expect_refused(header + "0,1,fast\n", 2, "hk_ratio", "fast");
    expect_refused(header + "0,3.5X,0.98\n", 2, "deviation", "3.5X");
    expect_refused(header + "0,-2W,0.98\n", 2, "deviation", "ambiguous");
    expect_refused(header + "361,1,0.98\n", 2, "compass_course", "361");
    expect_refused(header + "-10,1,0.98\n", 2, "compass_course");
    expect_refused(header + ",1,0.98\n", 2, "compass_course", "empty");
    expect_refused(header + "10,,0.98\n", 2, "deviation", "empty");
    expect_refused(header + "10,1e5,0.98\n", 2, "deviation");
    expect_refused(header + "10,1,0.9x\n", 2, "hk_ratio");
}

TEST(SwingCsv, RefusesNanAndInfinity) {
    for (const char* bad : {"nan", "NaN", "inf", "-inf", "infinity"}) {
        SCOPED_TRACE(bad);
        expect_refused(header + "0," + bad + ",0.98\n", 2, "deviation");
        expect_refused(header + bad + ",1,0.98\n", 2, "compass_course");
        expect_refused(header + "0,1," + bad + "\n", 2, "hk_ratio");
    }
}

TEST(SwingCsv, RefusesImplausibleRatios) {
    expect_refused(header + "0,1,0\n", 2, "hk_ratio", "positive");
    expect_refused(header + "0,1,-0.5\n", 2, "hk_ratio", "positive");
    expect_refused(header + "0,1,0.98\n90,1,-0\n", 3, "hk_ratio");
    expect_refused(header + "0,1,11\n", 2, "hk_ratio");
}

TEST(SwingCsv, RefusesEmptyInput) {
    expect_refused("", 0, "", "empty");
    expect_refused("\n\n  \n", 0, "", "empty");
    expect_refused("# only a comment\n# and another\n", 0, "", "empty");
    expect_refused("\xEF\xBB\xBF", 0, "", "empty");
    expect_refused("compass_course,deviation\n", 0, "", "no observations");
    expect_refused("compass_course,deviation\n# nothing observed\n\n", 0, "", "no observations");
}

TEST(SwingCsv, RefusesAHugeLineQuickly) {
    const auto start = std::chrono::steady_clock::now();
    const std::string huge(10 * 1024 * 1024, '7');
    expect_refused(header + "0," + huge + ",1\n", 2, "", "longer than 4096");
    expect_refused(huge, 1, "", "longer than 4096");
    expect_refused(header + "0,1,1\n" + huge, 3, "", "longer than 4096");  // no final newline
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(seconds, 5.0);
}

TEST(SwingCsv, RefusesALineOneByteOverTheMaximum) {
    const std::string line = "0,1" + std::string(binnacle::swing_csv_max_line - 2, ' ');
    ASSERT_EQ(line.size(), 4097u);
    expect_refused("compass_course,deviation\n" + line + "\n", 2, "", "longer than 4096");
    expect_refused("compass_course,deviation\n" + line, 2, "", "longer than 4096");
}

TEST(SwingCsv, RefusesNulBytes) {
    expect_refused(header + std::string("0,1\0,0.98\n", 10), 2, "", "NUL");
    expect_refused(std::string("compass_\0course,deviation\n0,1\n", 30), 1, "", "NUL");
    expect_refused(header + "0,1,0.98\n" + std::string(100, '\0'), 3, "", "NUL");
}

TEST(SwingCsv, RefusesMoreThanTheMaximumNumberOfRows) {
    std::string text = "compass_course,deviation\n";
    text.reserve((binnacle::swing_csv_max_rows + 1) * 8);
    for (std::size_t i = 0; i <= binnacle::swing_csv_max_rows; ++i) text += std::to_string(i % 360) + ",1.5\n";
    // Header on line 1, observations on lines 2 …: observation 100001 is on line 100002.
    expect_refused(text, static_cast<long>(binnacle::swing_csv_max_rows) + 2, "", "more than 100000");
}

// ---------------------------------------------------------------------------------------------------------
// Writing and reading back
// ---------------------------------------------------------------------------------------------------------

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

Observation ob(double kk, double dev, double hk = 0, bool has_hk = false) {
    Observation o;
    o.compass_course_deg = kk;
    o.deviation_deg = dev;
    o.hk_ratio = hk;
    o.has_hk_ratio = has_hk;
    return o;
}

std::string write(const std::vector<Observation>& obs) {
    std::ostringstream out;
    binnacle::write_swing_csv(out, obs);
    return out.str();
}

TEST(SwingCsv, SimulatedSwingRoundTripsBitExactly) {
    std::mt19937_64 rng(0x5eed0901);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int t = 0; t < 20; ++t) {
        const binnacle::PoissonShip ship{0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng),
                                         0.1 * u(rng), 3000 * u(rng), 3000 * u(rng)};
        std::vector<double> courses;
        for (int k = 0; k < 36; ++k) courses.push_back(10.0 * k + (t % 2 ? 0.123456789 : 0.0));
        auto swing = binnacle::simulate_swing(ship, binnacle::EarthField{}, courses,
                                              {0.3, 0.01, static_cast<std::uint64_t>(t) + 1});
        for (std::size_t i = 0; i < swing.size(); i += 5) swing[i].has_hk_ratio = false;
        const std::string text = write(swing);
        // No exponent anywhere after the header ("3.5E" would read as 3.5° east).
        EXPECT_EQ(text.find_first_of("eE", text.find('\n')), std::string::npos);
        const auto back = read(text);
        ASSERT_EQ(back.size(), swing.size());
        for (std::size_t i = 0; i < swing.size(); ++i) {
            EXPECT_TRUE(same_bits(back[i].compass_course_deg, swing[i].compass_course_deg)) << i;
            if (std::fabs(swing[i].deviation_deg) >= 1e-4) {
                EXPECT_TRUE(same_bits(back[i].deviation_deg, swing[i].deviation_deg))
                    << i << " " << swing[i].deviation_deg << " read " << back[i].deviation_deg;
            } else {  // written fixed to 20 decimals (documented)
                EXPECT_NEAR(back[i].deviation_deg, swing[i].deviation_deg, 1e-20);
            }
            EXPECT_EQ(back[i].has_hk_ratio, swing[i].has_hk_ratio);
            if (swing[i].has_hk_ratio) {
                EXPECT_TRUE(same_bits(back[i].hk_ratio, swing[i].hk_ratio)) << i;
            }
            EXPECT_EQ(back[i].line, static_cast<long>(i) + 2);
        }
    }
}

TEST(SwingCsv, AwkwardValuesRoundTrip) {
    // Values of 1e-4 and more come back to the last bit; smaller ones are written fixed to 20 decimals
    // (the documented contract), so they come back within 1e-20.
    const std::vector<double> big{0.1, 1.0 / 3.0, 2.0 / 3.0, 1e-4, -1e-4, 0.000123456789012345, 123.45678901234567,
                                  179.99999999999997, -179.99999999999997, std::nextafter(45.0, 0.0),
                                  std::nextafter(3.5, 4.0), 0.0001000000000000001};
    const std::vector<double> tiny{1e-5, -3e-7, 7.0167e-15, -1.2345678901234567e-12, 5e-21, 1e-300};
    std::vector<Observation> obs;
    for (double v : big) obs.push_back(ob(0, v, 1.0 + std::fabs(v) / 1000, true));
    for (double v : tiny) obs.push_back(ob(0, v, 1.0, true));
    obs.push_back(ob(359.99999999999994, 0.0, 0.97, true));
    obs.push_back(ob(1e-5, -0.0, 9.999999999999998, true));
    const auto back = read(write(obs));
    ASSERT_EQ(back.size(), obs.size());
    for (std::size_t i = 0; i < big.size(); ++i) {
        EXPECT_TRUE(same_bits(back[i].deviation_deg, big[i])) << big[i] << " read " << back[i].deviation_deg;
        EXPECT_TRUE(same_bits(back[i].hk_ratio, obs[i].hk_ratio)) << obs[i].hk_ratio;
    }
    for (std::size_t i = 0; i < tiny.size(); ++i) {
        const double got = back[big.size() + i].deviation_deg;
        EXPECT_NEAR(got, tiny[i], 1e-20) << tiny[i];
        if (std::fabs(tiny[i]) >= 1e-19) {
            EXPECT_EQ(std::signbit(got), std::signbit(tiny[i])) << tiny[i];
        }
    }
    const auto& north = back[big.size() + tiny.size()];
    EXPECT_TRUE(same_bits(north.compass_course_deg, 359.99999999999994));
    const auto& last = back.back();
    EXPECT_NEAR(last.compass_course_deg, 1e-5, 1e-20);
    EXPECT_EQ(last.deviation_deg, 0.0);
    EXPECT_TRUE(same_bits(last.hk_ratio, 9.999999999999998));
}

// Found by fuzz/fuzz_swing_csv.cpp: a note or source ending in a tab or a carriage return, or beginning
// with a tab, was written unquoted and read back trimmed (the tab) or cut (the CR taken for a CR LF end).
TEST(SwingCsv, TextWithTabsAndCarriageReturnsRoundTrips) {
    const std::vector<std::string> texts{"tab at the end\t", "\ttab first", "a CR\r", "CR\r inside", " both \t"};
    std::vector<Observation> obs;
    for (std::size_t i = 0; i < texts.size(); ++i) {
        Observation o = ob(45.0 * static_cast<double>(i), 1.0);
        o.note = texts[i];
        o.source = texts[texts.size() - 1 - i];
        obs.push_back(o);
    }
    const std::string text = write(obs);
    EXPECT_NE(text.find("\"tab at the end\t\""), std::string::npos) << text;
    EXPECT_NE(text.find("\"a CR\r\""), std::string::npos) << text;
    const auto back = read(text);
    ASSERT_EQ(back.size(), texts.size());
    for (std::size_t i = 0; i < texts.size(); ++i) {
        EXPECT_EQ(back[i].note, texts[i]) << i;
        EXPECT_EQ(back[i].source, texts[texts.size() - 1 - i]) << i;
    }
}

TEST(SwingCsv, WritesHkRatioOnlyWhenObserved) {
    std::vector<Observation> obs{ob(0, 1.5), ob(90, -2)};
    EXPECT_EQ(write(obs), "compass_course,deviation\n0,1.5\n90,-2\n");
    obs[1].has_hk_ratio = true;
    obs[1].hk_ratio = 0.98;
    EXPECT_EQ(write(obs), "compass_course,deviation,hk_ratio\n0,1.5,\n90,-2,0.98\n");
    const auto back = read(write(obs));
    EXPECT_FALSE(back[0].has_hk_ratio);
    EXPECT_TRUE(back[1].has_hk_ratio);
}

}  // namespace

// --- the m_deviation column and appending one observation (binnacle observe --append) ---------------

TEST(SwingCsv, ReadsTheStandardErrorColumn) {
    const auto obs = read("compass_course,deviation,m_deviation\n000,1.5E,0.5\n090,2W,\n");
    ASSERT_EQ(obs.size(), 2u);
    EXPECT_TRUE(obs[0].has_m_deviation);
    EXPECT_DOUBLE_EQ(obs[0].m_deviation_deg, 0.5);
    EXPECT_FALSE(obs[1].has_m_deviation);
}

TEST(SwingCsv, RefusesBadStandardErrors) {
    for (const char* bad : {"0", "-0.5", "nan", "inf", "31", "0.5E", "abc"})
        expect_refused(std::string("compass_course,deviation,m_deviation\n000,1,") + bad + "\n", 2, "m_deviation");
}

TEST(SwingCsv, StandardErrorRoundTrips) {
    Observation o;
    o.compass_course_deg = 45;
    o.deviation_deg = -1.25;
    o.m_deviation_deg = 0.6084;
    o.has_m_deviation = true;
    o.source = "leading line";
    std::ostringstream out;
    binnacle::write_swing_csv(out, {o});
    EXPECT_EQ(out.str(), "compass_course,deviation,m_deviation,source\n45,-1.25,0.6084,leading line\n");
    const auto back = read(out.str());
    ASSERT_EQ(back.size(), 1u);
    EXPECT_EQ(back[0].m_deviation_deg, 0.6084);
    EXPECT_EQ(binnacle::swing_csv_header(o), "compass_course,deviation,m_deviation,source");
    EXPECT_EQ(binnacle::swing_csv_row(o), "45,-1.25,0.6084,leading line");
}

Observation sea_observation(double kk, double dev) {
    Observation o;
    o.compass_course_deg = kk;
    o.deviation_deg = dev;
    o.m_deviation_deg = 0.5;
    o.has_m_deviation = true;
    o.source = "sun";
    o.note = "a, \"quoted\" note";
    return o;
}

TEST(SwingCsv, AppendToNothingWritesHeaderAndLine) {
    EXPECT_EQ(binnacle::append_to_swing_csv("", sea_observation(10, 1), "s.csv"),
              "compass_course,deviation,m_deviation,source,note\n10,1,0.5,sun,\"a, \"\"quoted\"\" note\"\n");
    EXPECT_EQ(binnacle::append_to_swing_csv(" \n", sea_observation(10, 1), "s.csv").substr(0, 14), "compass_course");
}

TEST(SwingCsv, AppendKeepsTheFileAndAddsMissingColumns) {
    const std::string old = "# swing of 2026-05-01\r\ncompass_course,deviation\r\n000,1.5E\r\n\r\n# a comment\r\n090,2W\r\n";
    const std::string now = binnacle::append_to_swing_csv(old, sea_observation(180, -0.5), "s.csv");
    EXPECT_EQ(now,
              "# swing of 2026-05-01\r\ncompass_course,deviation,m_deviation,source,note\r\n000,1.5E,,,\r\n\r\n"
              "# a comment\r\n090,2W,,,\r\n180,-0.5,0.5,sun,\"a, \"\"quoted\"\" note\"\r\n");
    const auto obs = read(now);
    ASSERT_EQ(obs.size(), 3u);
    EXPECT_DOUBLE_EQ(obs[0].deviation_deg, 1.5);
    EXPECT_FALSE(obs[0].has_m_deviation);
    EXPECT_TRUE(obs[2].has_m_deviation);
    EXPECT_EQ(obs[2].note, "a, \"quoted\" note");
}

TEST(SwingCsv, AppendFollowsTheFilesColumnOrder) {
    const std::string old = "note,deviation,compass_course,m_deviation,source,hk_ratio\nx,1,0,0.3,gyro,0.97\n";
    const std::string now = binnacle::append_to_swing_csv(old, sea_observation(90, 2), "s.csv");
    EXPECT_EQ(now, old + "\"a, \"\"quoted\"\" note\",2,90,0.5,sun,\n");
    EXPECT_EQ(read(now).size(), 2u);
}

TEST(SwingCsv, AppendWithoutFinalNewline) {
    EXPECT_EQ(binnacle::append_to_swing_csv("compass_course,deviation,m_deviation,source,note\n0,1,0.5,sun,x",
                                            sea_observation(90, 2), "s.csv"),
              "compass_course,deviation,m_deviation,source,note\n0,1,0.5,sun,x\n90,2,0.5,sun,\"a, \"\"quoted\"\" note\"\n");
}

TEST(SwingCsv, AppendRefusesADamagedFile) {
    for (const char* bad : {"compass_course,deviation\n000,abc\n", "course,dev\n0,1\n", "compass_course,deviation\n0,1,2\n"}) {
        try {
            (void)binnacle::append_to_swing_csv(bad, sea_observation(90, 2), "s.csv");
            ADD_FAILURE() << "accepted " << bad;
        } catch (const InputError& e) {
            EXPECT_EQ(e.source(), "s.csv");
        }
    }
}
