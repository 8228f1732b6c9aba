// The corrected heading out (binnacle/nmea/heading_output.hpp): HDG and HDT checked against published
// sentences and their checksums (computed independently, by XOR in Python), read back by the project's
// parser; Signal K deltas with their paths and radians.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "binnacle/core/error.hpp"
#include "binnacle/nmea/heading_output.hpp"
#include "binnacle/nmea/nmea.hpp"

namespace binnacle::nmea {
namespace {

TEST(HeadingOutput, HdgAsPublished) {
    // The common example of HDG (e.g. the NMEA 0183 reference of gpsd): $HCHDG,98.3,0.0,E,12.6,W*57.
    EXPECT_EQ(format_hdg("HC", 98.3, 0.0, -12.6), "$HCHDG,98.3,0.0,E,12.6,W*57\r\n");
    EXPECT_EQ(format_hdt("HE", 271.1), "$HEHDT,271.1,T*2A\r\n");
    EXPECT_EQ(checksum("HEHDT,271.1,T"), 0x2A);
}

TEST(HeadingOutput, ReadBackByTheParser) {
    for (double h : {0.0, 0.04, 359.96, 360.0, -10.0, 725.3, 123.45})
        for (double dev : {-3.25, 0.0, 2.5})
            for (double var : {-6.9, 0.04, 12.0}) {
                const std::string s = format_hdg("HC", h, dev, var);
                const ParseResult r = parse_sentence(std::string_view(s).substr(0, s.size() - 2));
                ASSERT_TRUE(r.ok()) << s;
                const Hdg* g = r.get_if<Hdg>();
                ASSERT_NE(g, nullptr);
                double want = std::fmod(std::round(h * 10) / 10, 360.0);
                if (want < 0) want += 360;
                EXPECT_NEAR(*g->heading_deg, want, 1e-9) << s;
                EXPECT_LT(*g->heading_deg, 360.0) << s;
                EXPECT_NEAR(*g->deviation_deg, std::round(dev * 10) / 10, 1e-9) << s;
                EXPECT_NEAR(*g->variation_deg, std::round(var * 10) / 10, 1e-9) << s;
            }
    const std::string s = format_hdg("HC", 10, std::nullopt, std::nullopt);
    EXPECT_EQ(s, "$HCHDG,10.0,,,,*73\r\n");  // checksum by XOR in Python
    const ParseResult r = parse_sentence(std::string_view(s).substr(0, s.size() - 2));
    ASSERT_TRUE(r.ok()) << s;
    EXPECT_FALSE(r.get_if<Hdg>()->deviation_deg) << "null fields, never 0.0";
}

TEST(HeadingOutput, HdgSentBackKeepsTheReceivedHeadingDigits) {
    // The heading field goes back with the characters it came with; deviation and variation at 0.1°.
    // Checksums by XOR in Python.
    const auto received = [](std::string_view line) { return *parse_sentence(line).get_if<Hdg>(); };
    const Hdg h123 = received("$HCHDG,123.456,,,7.1,W*3A");
    ASSERT_EQ(h123.heading_text.view(), "123.456");
    EXPECT_EQ(format_hdg("HC", h123, 1.5, -7.1), "$HCHDG,123.456,1.5,E,7.1,W*55\r\n");
    // 360.0 stays 360.0 (the numeric form reduces it to 0.0).
    const Hdg h360 = received("$HCHDG,360.0,,,,*47");
    EXPECT_EQ(format_hdg("HC", h360, 0.0, std::nullopt), "$HCHDG,360.0,0.0,E,,*2C\r\n");
    EXPECT_EQ(format_hdg("HC", 360.0, 0.0, std::nullopt), "$HCHDG,0.0,0.0,E,,*29\r\n");
    // Signal K's "$INHDG,180,5,E,10,W*7F": 180 stays 180, no decimal added.
    EXPECT_EQ(format_hdg("HC", received("$INHDG,180,5,E,10,W*7F"), -2.0, -10.0), "$HCHDG,180,2.0,W,10.0,W*66\r\n");
    // The text was not kept (padded beyond FieldText::capacity): the shortest text of the same number.
    Hdg padded;
    padded.heading_deg = 274.07;
    EXPECT_EQ(format_hdg("HC", padded, std::nullopt, std::nullopt), "$HCHDG,274.07,,,,*74\r\n");
    padded.heading_deg = 0.00001;
    EXPECT_EQ(format_hdg("HC", padded, std::nullopt, std::nullopt), "$HCHDG,0.00001,,,,*43\r\n");
    // No heading, or a hand-made text that is not a number: refused.
    EXPECT_THROW(format_hdg("HC", Hdg{}, 0.0, 0.0), InputError);
    Hdg junk = h123;
    junk.heading_text.chars[0] = '*';
    EXPECT_THROW(format_hdg("HC", junk, 0.0, 0.0), InputError);
    EXPECT_THROW(format_hdg("hc", h123, 0.0, 0.0), InputError);
    // The HDT computed keeps its own rounding: 0.1°, in [0, 360).
    EXPECT_EQ(format_hdt("HC", 125.94), "$HCHDT,125.9,T*26\r\n");
    EXPECT_EQ(format_hdt("HC", 360.0 + 0.1), "$HCHDT,0.1,T*28\r\n");
}

TEST(HeadingOutput, RefusesNonsense) {
    EXPECT_THROW(format_hdg("hc", 1, 0, 0), InputError);
    EXPECT_THROW(format_hdg("HCX", 1, 0, 0), InputError);
    EXPECT_THROW(format_hdg("HC", NAN, 0, 0), InputError);
    EXPECT_THROW(format_hdg("HC", 1, INFINITY, 0), InputError);
    EXPECT_THROW(format_hdg("HC", 1, 0, 200), InputError);
    EXPECT_THROW(format_hdt("HE", INFINITY), InputError);
}

TEST(HeadingOutput, SignalKDelta) {
    SignalKHeading v;
    v.heading_magnetic_deg = 90.0;
    v.heading_true_deg = 365.0;
    v.magnetic_deviation_deg = -2.0;
    v.magnetic_variation_deg = 6.9;
    const nlohmann::json j = nlohmann::json::parse(signalk_delta(v, "2026-06-01T12:00:00.100Z"));
    EXPECT_EQ(j.at("context"), "vessels.self");
    const auto& u = j.at("updates").at(0);
    EXPECT_EQ(u.at("timestamp"), "2026-06-01T12:00:00.100Z");
    // Signal K's schemas/definitions.json, "source": an object with the strings `label` and `type`
    // required, and for NMEA 0183 the strings `talker` (the talker id) and `sentence` (the sentence type),
    // as in the specification's example {"type":"NMEA0183","label":"NMEA0183-1","talker":"GP","sentence":"RMC"}.
    const auto& src = u.at("source");
    for (const char* key : {"label", "type", "talker", "sentence"}) {
        ASSERT_TRUE(src.contains(key)) << key;
        EXPECT_TRUE(src.at(key).is_string()) << key;
    }
    EXPECT_EQ(src.at("label"), "binnacle");
    EXPECT_EQ(src.at("type"), "NMEA0183");
    EXPECT_EQ(src.at("talker"), "HC") << "binnacle's default output talker";
    EXPECT_EQ(src.at("sentence"), "HDG");
    EXPECT_EQ(src.size(), 4u);
    SignalKSource other;
    other.talker = "II";
    EXPECT_EQ(nlohmann::json::parse(signalk_delta(v, "", other)).at("updates").at(0).at("source").at("talker"), "II");
    other.talker = "hc";
    EXPECT_THROW(signalk_delta(v, "", other), InputError) << "a talker is two upper-case letters or digits";
    std::map<std::string, double> got;
    for (const auto& p : u.at("values")) got[p.at("path").get<std::string>()] = p.at("value").get<double>();
    const double r = std::numbers::pi / 180;
    EXPECT_NEAR(got.at("navigation.headingMagnetic"), 90 * r, 1e-12);
    EXPECT_NEAR(got.at("navigation.headingTrue"), 5 * r, 1e-12) << "headings in [0, 2π)";
    EXPECT_NEAR(got.at("navigation.magneticDeviation"), -2 * r, 1e-12);
    EXPECT_NEAR(got.at("navigation.magneticVariation"), 6.9 * r, 1e-12);
    const nlohmann::json only = nlohmann::json::parse(signalk_delta(SignalKHeading{}, ""));
    EXPECT_TRUE(only.at("updates").at(0).at("values").empty());
    EXPECT_FALSE(only.at("updates").at(0).contains("timestamp"));
}

TEST(HeadingOutput, IsoTimes) {
    EXPECT_EQ(iso8601_utc(1780315200.1), "2026-06-01T12:00:00.100Z");
    EXPECT_EQ(iso8601_utc(951868799.9996), "2000-03-01T00:00:00.000Z");
    EXPECT_EQ(iso8601_utc(0), "1970-01-01T00:00:00.000Z");
    EXPECT_EQ(iso8601_utc(-0.5), "1969-12-31T23:59:59.500Z");
    EXPECT_THROW(iso8601_utc(NAN), InputError);
}

}  // namespace
}  // namespace binnacle::nmea
