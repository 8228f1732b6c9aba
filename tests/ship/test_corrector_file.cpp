// The corrector files (binnacle/ship/corrector_file.hpp), in-process: the corrector state and the binnacle
// geometry read to the values written here by hand, written back in the same form and read again to the
// same values, the library's errors attributed to the right file, and hostile files refused with an
// InputError naming the file, the key and the reason.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "binnacle/core/error.hpp"
#include "binnacle/ship/corrector_file.hpp"

namespace {

using namespace binnacle;

/// examples/correctors.json, with permanent moments in the spheres.
const char* const correctors_text = R"({
  "note": "as found",
  "b_magnets": {"count": 2, "depth_m": 0.38, "red_ends": "forward"},
  "c_magnets": {"count": 1, "depth_m": 0.33, "red_ends": "port"},
  "spheres": {"placement": "athwartship", "radius_m": 0.0635, "distance_m": 0.33,
              "permanent_moment_Am2": [[0.1, 0, -0.2], [0, 0.05, 0]]},
  "bar": {"side": "forward", "length_m": 0.15},
  "heeling_magnet": {"count": 1, "depth_m": 0.45, "red_ends": "down"}
})";

/// examples/binnacle_geometry.json.
const char* const geometry_text = R"({
  "magnet_moment_Am2": 1.0, "heeling_magnet_moment_Am2": 2.0, "sphere_kappa": 0.97,
  "bar_distance_m": 0.28, "bar_constant_m2": 0.005, "bar_max_length_m": 0.6,
  "b_tray": {"min_depth_m": 0.12, "max_depth_m": 0.55, "max_count": 12},
  "c_tray": {"min_depth_m": 0.10, "max_depth_m": 0.50, "max_count": 12},
  "heeling_tray": {"min_depth_m": 0.15, "max_depth_m": 0.60, "max_count": 6},
  "spheres": {"min_clearance_m": 0.13, "max_distance_m": 0.42, "radii_m": [0.0508, 0.0635], "fore_and_aft": true}
})";

void expect_correctors_as_written(const CorrectorSettings& s) {
    EXPECT_EQ(s.b_magnets.tray.count, 2);
    EXPECT_EQ(s.b_magnets.tray.depth_m, 0.38);
    EXPECT_EQ(s.b_magnets.red_ends, ForeAftRedEnds::forward);
    EXPECT_EQ(s.c_magnets.tray.count, 1);
    EXPECT_EQ(s.c_magnets.tray.depth_m, 0.33);
    EXPECT_EQ(s.c_magnets.red_ends, AthwartshipRedEnds::port);
    EXPECT_EQ(s.spheres.placement, SpherePlacement::athwartship);
    EXPECT_EQ(s.spheres.radius_m, 0.0635);
    EXPECT_EQ(s.spheres.distance_m, 0.33);
    EXPECT_EQ(s.spheres.permanent_moment_Am2[0][0], 0.1);
    EXPECT_EQ(s.spheres.permanent_moment_Am2[0][2], -0.2);
    EXPECT_EQ(s.spheres.permanent_moment_Am2[1][1], 0.05);
    EXPECT_EQ(s.bar.side, BarSide::forward);
    EXPECT_EQ(s.bar.length_m, 0.15);
    EXPECT_EQ(s.heeling_magnet.tray.count, 1);
    EXPECT_EQ(s.heeling_magnet.tray.depth_m, 0.45);
    EXPECT_EQ(s.heeling_magnet.red_ends, VerticalRedEnds::down);
}

void expect_geometry_as_written(const BinnacleGeometry& g) {
    EXPECT_EQ(g.geometry.magnet_moment_Am2, 1.0);
    EXPECT_EQ(g.geometry.heeling_magnet_moment_Am2, 2.0);
    EXPECT_EQ(g.geometry.sphere_kappa, 0.97);
    EXPECT_EQ(g.geometry.bar_distance_m, 0.28);
    EXPECT_EQ(g.geometry.bar_constant_m2, 0.005);
    ASSERT_TRUE(g.limits.bar_max_length_m);
    EXPECT_EQ(*g.limits.bar_max_length_m, 0.6);
    ASSERT_TRUE(g.limits.b_tray && g.limits.c_tray && g.limits.heeling_tray && g.limits.spheres);
    EXPECT_EQ(g.limits.b_tray->min_depth_m, 0.12);
    EXPECT_EQ(g.limits.b_tray->max_depth_m, 0.55);
    EXPECT_EQ(g.limits.b_tray->max_count, 12);
    EXPECT_EQ(g.limits.c_tray->min_depth_m, 0.10);
    EXPECT_EQ(g.limits.heeling_tray->max_count, 6);
    EXPECT_EQ(g.limits.spheres->min_clearance_m, 0.13);
    EXPECT_EQ(g.limits.spheres->max_distance_m, 0.42);
    EXPECT_EQ(g.limits.spheres->radii_m, (std::vector<double>{0.0508, 0.0635}));
    EXPECT_TRUE(g.limits.spheres->fore_and_aft_allowed);
}

TEST(CorrectorFile, TheCorrectorStateIsReadAsWrittenAndWrittenBackTheSame) {
    const CorrectorSettings s = parse_corrector_settings(correctors_text, "correctors.json");
    expect_correctors_as_written(s);
    const std::string written = corrector_settings_json(s).dump(2);
    expect_correctors_as_written(parse_corrector_settings(written, "written.json"));
    // The written form: every section, in this order, the red ends as words.
    const auto j = nlohmann::ordered_json::parse(written);
    std::vector<std::string> keys;
    for (const auto& [k, v] : j.items()) keys.push_back(k);
    EXPECT_EQ(keys, (std::vector<std::string>{"b_magnets", "c_magnets", "spheres", "bar", "heeling_magnet"}));
    EXPECT_EQ(j["c_magnets"]["red_ends"], "port");
    EXPECT_EQ(j["heeling_magnet"]["red_ends"], "down");
}

TEST(CorrectorFile, NothingFittedIsTheDefaultStateAndIsWrittenAsSuch) {
    const CorrectorSettings s = parse_corrector_settings("{}", "c.json");
    EXPECT_EQ(s.b_magnets.tray.count, 0);
    EXPECT_EQ(s.spheres.radius_m, 0.0);
    EXPECT_EQ(s.bar.side, BarSide::none);
    EXPECT_EQ(corrector_settings_json(s).dump(),
              R"({"b_magnets":{"count":0},"c_magnets":{"count":0},"spheres":{"radius_m":0.0},"bar":{"side":"none"},)"
              R"("heeling_magnet":{"count":0}})");
    // A bar of no length is written as no bar.
    CorrectorSettings no_length;
    no_length.bar.side = BarSide::aft;
    EXPECT_EQ(corrector_settings_json(no_length)["bar"].dump(), R"({"side":"none"})");
}

TEST(CorrectorFile, TheGeometryIsReadAsWrittenAndWrittenBackTheSame) {
    const BinnacleGeometry g = parse_binnacle_geometry(geometry_text, "geo.json");
    expect_geometry_as_written(g);
    expect_geometry_as_written(parse_binnacle_geometry(binnacle_geometry_json(g).dump(2), "written.json"));
    // Absent keys: no magnets, κ = 1, no limits.
    const BinnacleGeometry e = parse_binnacle_geometry("{}", "geo.json");
    EXPECT_EQ(e.geometry.magnet_moment_Am2, 0.0);
    EXPECT_EQ(e.geometry.sphere_kappa, 1.0);
    EXPECT_FALSE(e.limits.b_tray || e.limits.spheres || e.limits.bar_max_length_m);
}

std::string correctors_error(const std::string& text) {
    try {
        (void)parse_corrector_settings(text, "bad.json");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

std::string geometry_error(const std::string& text) {
    try {
        (void)parse_binnacle_geometry(text, "geo.json");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(CorrectorFile, HostileCorrectorFilesNameTheFileTheKeyAndTheReason) {
    EXPECT_EQ(correctors_error(R"({"b_magnets": {"count": "two"}})"), "bad.json: field 'b_magnets.count': must be a whole number");
    EXPECT_EQ(correctors_error(R"({"b_magnets": {"count": 2.5}})"), "bad.json: field 'b_magnets.count': must be a whole number");
    EXPECT_EQ(correctors_error(R"({"b_magnets": {"count": 101}})"),
              "bad.json: field 'b_magnets.count': must be a whole number from 0 to 100");
    EXPECT_EQ(correctors_error(R"({"b_magnets": {"depth_m": 0.3}})"), "bad.json: field 'b_magnets.count': missing");
    EXPECT_EQ(correctors_error(R"({"b_magnets": {"count": 2, "red_ends": "forward"}})"),
              "bad.json: field 'b_magnets.depth_m': missing");
    EXPECT_EQ(correctors_error(R"({"b_magnets": {"count": 2, "depth_m": 0.3}})"),
              "bad.json: field 'b_magnets.red_ends': missing (count > 0)");
    EXPECT_EQ(correctors_error(R"({"b_magnets": {"count": 2, "depth_m": 0.3, "red_ends": "north"}})"),
              "bad.json: field 'b_magnets.red_ends': \"north\" is not one of \"forward\", \"aft\"");
    EXPECT_EQ(correctors_error(R"({"c_magnets": {"count": 1, "depth_m": -0.3, "red_ends": "port"}})"),
              "bad.json: field 'c_magnets.depth_m': must be a number from 0 to 5 m");
    EXPECT_EQ(correctors_error(R"({"c_magnets": {"count": 1, "depth_m": 0, "red_ends": "port"}})"),
              "bad.json: field 'c_magnets.depth_m': a tray with magnets must be below the card (> 0 m)");
    EXPECT_EQ(correctors_error(R"({"spheres": {"radius_m": 0.06, "placement": "athwartship", "distance_m": 0.05}})"),
              "bad.json: field 'spheres.distance_m': a sphere's centre must be farther from the card's centre than "
              "its radius (0.06 m)");
    EXPECT_EQ(correctors_error(R"({"spheres": {"radius_m": 0, "permanent_moment_Am2": [[1, 0, 0], [0, 0, 0]]}})"),
              "bad.json: field 'spheres.permanent_moment_Am2': a permanent moment needs spheres (radius_m > 0)");
    EXPECT_EQ(correctors_error(R"({"spheres": {"radius_m": 0.06, "placement": "athwartship", "distance_m": 0.3,
                                               "permanent_moment_Am2": [[1, 0], [0, 0, 0]]}})"),
              "bad.json: field 'spheres.permanent_moment_Am2': each sphere's moment must be [x, y, z] (A·m², ship's frame)");
    EXPECT_EQ(correctors_error(R"({"bar": {"side": "forward", "length_m": "long"}})"), "bad.json: field 'bar.length_m': must be a number");
    EXPECT_EQ(correctors_error(R"({"bar": {"side": "forward", "length_m": 3.5}})"),
              "bad.json: field 'bar.length_m': must be a number from 0 to 3 m");
    EXPECT_EQ(correctors_error(R"({"bar": {"side": "forward", "length_m": 1e400}})"),
              "bad.json: not valid JSON (number overflow parsing '1e400')");
    EXPECT_EQ(correctors_error(R"({"bar": {"side": "none", "length_m": 0.2}})"),
              "bad.json: field 'bar.length_m': a bar of non-zero length must be \"forward\" or \"aft\"");
    EXPECT_EQ(correctors_error(R"({"heeling_magnet": {"count": 1, "depth_m": 0.4, "red_ends": "up", "extra": 1}})"),
              "bad.json: field 'heeling_magnet.extra': unknown key (expected count, depth_m, red_ends)");
    EXPECT_EQ(correctors_error(R"({"b_magnets": {"count": 1, "count": 2}})"),
              "bad.json: field 'count': the key is given twice in one object");
    EXPECT_EQ(correctors_error(R"({"note": 5})"), "bad.json: field 'note': must be a text of at most 10000 characters");
    EXPECT_EQ(correctors_error(R"({"b_magnets": 3})"), "bad.json: field 'b_magnets': must be a JSON object { … }");
    EXPECT_EQ(correctors_error("[1, 2]"), "bad.json: expected a JSON object { … }");
    EXPECT_EQ(correctors_error(std::string(100, '[') + std::string(100, ']')),
              "bad.json: nested deeper than 16 levels: not a corrector file");
    for (const std::string& text : {std::string(R"({"b_magnets": {"count": 2, "depth_m": 0.3)"),
                                    std::string(R"({"bar": {"side": "aft", "length_m": NaN}})"),
                                    std::string("\x00\x01\xfe\xff", 4), std::string()}) {
        SCOPED_TRACE(text);
        EXPECT_EQ(correctors_error(text).rfind("bad.json: not valid JSON (", 0), 0u) << correctors_error(text);
    }
}

TEST(CorrectorFile, HostileGeometryFilesNameTheFileTheKeyAndTheReason) {
    EXPECT_EQ(geometry_error(R"({"magnet_moment_Am2": "one"})"), "geo.json: field 'magnet_moment_Am2': must be a number");
    EXPECT_EQ(geometry_error(R"({"sphere_kappa": 1.5})"), "geo.json: field 'sphere_kappa': must be a number from 0 to 1");
    EXPECT_EQ(geometry_error(R"({"sphere_kappa": 0})"),
              "geo.json: field 'sphere_kappa': κ = (μr − 1)/(μr + 2) of the sphere iron must be in (0, 1]");
    EXPECT_EQ(geometry_error(R"({"b_tray": {"min_depth_m": 0.5, "max_depth_m": 0.2, "max_count": 3}})"),
              "geo.json: field 'b_tray.max_depth_m': must be below min_depth_m (0.5 m)");
    EXPECT_EQ(geometry_error(R"({"b_tray": {"min_depth_m": 0.1, "max_depth_m": 0.2, "max_count": 0}})"),
              "geo.json: field 'b_tray.max_count': must be a whole number from 1 to 100");
    EXPECT_EQ(geometry_error(R"({"b_tray": {"min_depth_m": 0.1, "max_depth_m": 0.2}})"),
              "geo.json: field 'b_tray.max_count': missing");
    EXPECT_EQ(geometry_error(R"({"spheres": {"min_clearance_m": 0.1, "max_distance_m": 0.4, "radii_m": [0.05, "big"]}})"),
              "geo.json: field 'spheres.radii_m': a radius must be a number of metres");
    EXPECT_EQ(geometry_error(R"({"spheres": {"min_clearance_m": 0.1, "max_distance_m": 0.4, "fore_and_aft": "yes"}})"),
              "geo.json: field 'spheres.fore_and_aft': must be true or false");
    EXPECT_EQ(geometry_error(R"({"bar_max_length_m": 0})"),
              "geo.json: field 'bar_max_length_m': the longest bar the holder takes must be > 0 m");
    EXPECT_EQ(geometry_error(R"({"bar_constant_m2": 2})"), "geo.json: field 'bar_constant_m2': must be a number from 0 to 1 m²");
    EXPECT_EQ(geometry_error(R"({"bar_constant_m2": 1e999})"),
              "geo.json: not valid JSON (number overflow parsing '1e999')");
    EXPECT_EQ(geometry_error(R"({"wrong": 1})").rfind("geo.json: field 'wrong': unknown key (expected magnet_moment_Am2, ", 0), 0u);
    EXPECT_EQ(geometry_error(R"({"b_tray": {"max_count": 1}, "b_tray": {"max_count": 2}})"),
              "geo.json: field 'b_tray': the key is given twice in one object");
}

TEST(CorrectorFile, TheLibrarysErrorsAreAttributedToTheFileTheirKeyIsIn) {
    const InputError g = attribute_to_files(InputError("no sphere limits", {}, 0, "limits.spheres"), "c.json", "g.json");
    EXPECT_STREQ(g.what(), "g.json: field 'spheres': no sphere limits");
    const InputError m = attribute_to_files(InputError("too deep", {}, 0, "geometry.magnet_moment_Am2"), "c.json", "g.json");
    EXPECT_STREQ(m.what(), "g.json: field 'magnet_moment_Am2': too deep");
    const InputError c = attribute_to_files(InputError("full", {}, 0, "b_magnets.count"), "c.json", "g.json");
    EXPECT_STREQ(c.what(), "c.json: field 'b_magnets.count': full");
    const InputError bar = attribute_to_files(InputError("no bar", {}, 0, "bar"), "c.json", "g.json");
    EXPECT_STREQ(bar.what(), "c.json: field 'bar': no bar");
    // Another field, or an error that already names its source, is unchanged.
    EXPECT_STREQ(attribute_to_files(InputError("x", {}, 0, "target_B"), "c.json", "g.json").what(), "field 'target_B': x");
    EXPECT_STREQ(attribute_to_files(InputError("x", "--lambda"), "c.json", "g.json").what(), "--lambda: x");
    EXPECT_STREQ(attribute_to_files(InputError("x", {}, 0, "barrel"), "c.json", "g.json").what(), "field 'barrel': x");
}

}  // namespace
