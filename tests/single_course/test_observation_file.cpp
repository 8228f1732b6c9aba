// binnacle/single_course/observation_file.hpp: what `binnacle observe` prints, read back (hand-written JSON
// and swing lines), and hostile files refused with the key and the reason.
#include <string>

#include <gtest/gtest.h>

#include "binnacle/core/error.hpp"
#include "binnacle/single_course/observation_file.hpp"

namespace binnacle {
namespace {

std::string caught_json(const std::string& text) {
    try {
        (void)read_observation_json(text, "obs.json");
    } catch (const InputError& e) {
        return e.what();
    }
    return "(accepted)";
}

TEST(ObservationFile, TheJsonOfObserve) {
    const ObservationFile o = read_observation_json(
        R"({"method": "sun", "compass_course": 45.0, "deviation": -2.9, "m_deviation": 0.4, "hk_ratio": 0.951,
            "lat": 54.5, "lon": 18.6667, "source": "sun", "time": "2026-06-21T05:10:00Z", "warnings": []})",
        "obs.json");
    EXPECT_EQ(o.compass_course_deg, 45.0);
    EXPECT_EQ(o.deviation_deg, -2.9);
    EXPECT_EQ(o.m_deviation_deg, 0.4);
    EXPECT_EQ(o.hk_ratio, 0.951);
    EXPECT_EQ(o.lat_deg, 54.5);
    EXPECT_EQ(o.lon_deg, 18.6667);
    EXPECT_EQ(o.source, "sun");
    EXPECT_EQ(o.date, "2026-06-21");
    const ObservationFile d = read_observation_json(R"({"compass_course": 0, "deviation": 1, "date": "2026-01-02",
                                                        "m_deviation": null})",
                                                    "obs.json");
    EXPECT_EQ(d.date, "2026-01-02");
    EXPECT_FALSE(d.m_deviation_deg);
    EXPECT_FALSE(d.hk_ratio);
    EXPECT_TRUE(d.source.empty());
}

TEST(ObservationFile, TheSwingLineOfObserve) {
    const ObservationFile o = read_observation_csv(
        "# binnacle observe gyro\ncompass_course,deviation,m_deviation,source,note,hk_ratio\n045,2.5E,0.3,gyro,,0.96\n",
        "stdin");
    EXPECT_EQ(o.compass_course_deg, 45.0);
    EXPECT_EQ(o.deviation_deg, 2.5);
    EXPECT_EQ(o.m_deviation_deg, 0.3);
    EXPECT_EQ(o.hk_ratio, 0.96);
    EXPECT_EQ(o.source, "gyro");
    EXPECT_TRUE(o.date.empty());
}

TEST(ObservationFile, HostileFilesNameTheKey) {
    EXPECT_EQ(caught_json("[1]"), "obs.json: expected the JSON object of binnacle observe --json");
    EXPECT_EQ(caught_json(R"({"deviation": 1})"),
              "obs.json: field 'compass_course': missing (expected the JSON of binnacle observe --json)");
    EXPECT_EQ(caught_json(R"({"compass_course": 360, "deviation": 1})"),
              "obs.json: field 'compass_course': a compass course lies in [0, 360)");
    EXPECT_EQ(caught_json(R"({"compass_course": "045", "deviation": 1})"), "obs.json: field 'compass_course': not a number");
    EXPECT_EQ(caught_json(R"({"compass_course": 45, "deviation": 181})"),
              "obs.json: field 'deviation': a deviation is at most 180°");
    EXPECT_EQ(caught_json(R"({"compass_course": 45, "deviation": 1, "m_deviation": 31})"),
              "obs.json: field 'm_deviation': a standard error of the deviation lies in [0, 30]°");
    EXPECT_EQ(caught_json(R"({"compass_course": 45, "deviation": 1, "hk_ratio": 0})"),
              "obs.json: field 'hk_ratio': H_k/H lies in (0, 10]");
    EXPECT_EQ(caught_json(R"({"compass_course": 45, "deviation": 1, "lat": 91})"),
              "obs.json: field 'lat': a latitude lies in [−90, 90]");
    EXPECT_EQ(caught_json(R"({"compass_course": 45, "deviation": 1, "lon": -181})"),
              "obs.json: field 'lon': a longitude lies in [−180, 180]");
    EXPECT_EQ(caught_json(R"({"compass_course": 45, "deviation": 1, "source": 3})"), "obs.json: field 'source': not a string");
    EXPECT_EQ(caught_json("{\"compass_course\": 4").rfind("obs.json: not valid JSON: parse error at line 1", 0), 0u);
    try {
        (void)read_observation_csv("compass_course,deviation\n000,1E\n090,2W\n", "two.csv");
        ADD_FAILURE() << "two observations accepted";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(),
                     "two.csv: 2 observations: actualize takes the one on the present course (binnacle observe prints it)");
    }
}

}  // namespace
}  // namespace binnacle
