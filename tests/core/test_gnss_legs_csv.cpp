// write_gnss_legs_csv: what it writes, read back by read_gnss_legs_csv, and what it refuses.
#include <sstream>
#include <vector>

#include <gtest/gtest.h>

#include "binnacle/core/error.hpp"
#include "binnacle/core/gnss_swing.hpp"

namespace binnacle {
namespace {

TEST(GnssLegsCsvWriter, WritesRoundedColumnsTheReaderTakesBack) {
    std::vector<GnssLeg> legs(2);
    legs[0].compass_course_deg = 45, legs[0].cog_deg = 47.126, legs[0].sog_kn = 6.2004, legs[0].n = 120;
    legs[0].cog_sd_deg = 1.5, legs[0].sog_sd_kn = 0.0000001;
    legs[1].compass_course_deg = 90.5, legs[1].cog_deg = 359.996, legs[1].sog_kn = 5.5;
    std::ostringstream out;
    write_gnss_legs_csv(out, legs);
    EXPECT_EQ(out.str(),
              "compass_course,cog,sog,n,cog_sd,sog_sd\n"
              "45,47.13,6.200,120,1.500,0.001\n"
              "90.5,0.00,5.500,1,,\n");
    std::istringstream in(out.str());
    const auto back = read_gnss_legs_csv(in, "t");
    ASSERT_EQ(back.size(), 2u);
    EXPECT_DOUBLE_EQ(back[0].cog_deg, 47.13);
    EXPECT_EQ(back[0].n, 120);
    EXPECT_FALSE(back[1].cog_sd_deg.has_value());
}

TEST(GnssLegsCsvWriter, VariationAndNoteColumnsWhenAnyLegHasThem) {
    std::vector<GnssLeg> legs(2);
    legs[0].sog_kn = legs[1].sog_kn = 6;
    legs[1].variation_deg = -2.5;
    legs[1].note = "wind, \"fresh\"";
    std::ostringstream out;
    write_gnss_legs_csv(out, legs);
    EXPECT_EQ(out.str(),
              "compass_course,cog,sog,n,cog_sd,sog_sd,variation,note\n"
              "0,0.00,6.000,1,,,,\n"
              "0,0.00,6.000,1,,,-2.5,\"wind, \"\"fresh\"\"\"\n");
    std::istringstream in(out.str());
    const auto back = read_gnss_legs_csv(in, "t");
    EXPECT_DOUBLE_EQ(*back[1].variation_deg, -2.5);
    EXPECT_EQ(back[1].note, "wind, \"fresh\"");
}

TEST(GnssLegsCsvWriter, RefusesWhatTheReaderWouldRefuseAndWritesNothing) {
    std::vector<GnssLeg> legs(1);
    legs[0].sog_kn = 0.0004;  // rounds to 0.000
    std::ostringstream out;
    EXPECT_THROW(write_gnss_legs_csv(out, legs), InputError);
    legs[0].sog_kn = 6, legs[0].cog_deg = 360;
    EXPECT_THROW(write_gnss_legs_csv(out, legs), InputError);
    legs[0].cog_deg = 0, legs[0].note = std::string(5000, 'x');
    EXPECT_THROW(write_gnss_legs_csv(out, legs), InputError);
    EXPECT_TRUE(out.str().empty());
}

}  // namespace
}  // namespace binnacle
