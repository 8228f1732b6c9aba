// The monitor's state file (state.hpp): observations read back bit for bit, a monitor resumed from the
// state of the first half of a simulated voyage and fed the second half agreeing with one fed the whole
// voyage, a torn last line forgiven, garbage refused with its line and field, another adjustment's state
// moved aside untouched.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "binnacle/core/error.hpp"
#include "binnacle/monitor/monitor.hpp"
#include "binnacle/monitor/state.hpp"
#include "voyage.hpp"

namespace binnacle {
namespace state_test {

namespace fs = std::filesystem;
using testing::Voyage;
using testing::VoyageSetup;

const EarthField field{17500, 46000};
constexpr double lambda = 0.92;

std::string read_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void write_text(const fs::path& p, const std::string& text) {
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out << text;
}

/// A directory of its own per test, removed at the end.
struct TempDir {
    fs::path path;
    TempDir() {
        path = fs::temp_directory_path() /
               ("binnacle_state_test_" + std::to_string(::getpid()) + "_" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TempDir() { fs::remove_all(path); }
};

// The ship's B and C 2° and 1.5° off the table's: the drift and B alarms raise within the voyage.
const Coefficients ship_coefficients = from_degrees({0.3, 3.0, -2.0, 1.2, 0.4});
CompassTable table_of_record() {
    CompassTable t{ship_coefficients, lambda};
    t.coefficients.B = deg_to_rad(1.0);
    t.coefficients.C = deg_to_rad(-0.5);
    return t;
}

MonitorOptions options() {
    MonitorOptions o;
    o.variation_source = VariationSource::fixed;
    o.fixed_variation_deg = -3.5;
    return o;
}

struct Timed {
    double t;
    nmea::Sentence s;
};

/// 45°, 160°, 280° True for 40 min each, with 30 s without any sentence in the middle of the 160° leg
/// (what a restart's outage looks like: the window in progress is broken by the gap in both runs, and the
/// next begins at the first pair after it); `gap_start` is where it begins.
std::vector<Timed> voyage(double& gap_start) {
    VoyageSetup s;
    s.ship = testing::ship_with(ship_coefficients, lambda, field);
    s.field = field;
    s.variation_deg = -3.5;
    s.seed = 7;
    Voyage v(s);
    std::vector<Timed> all;
    v.sail(testing::legs_on({45, 160, 280}, 2400), [&](double t, const nmea::Sentence& x) { all.push_back({t, x}); });
    gap_start = all.front().t + 2400 + 1200 + 0.5;
    std::vector<Timed> kept;
    for (auto& x : all)
        if (!(x.t >= gap_start && x.t < gap_start + 30)) kept.push_back(std::move(x));
    return kept;
}

MonitorStateIdentity identity(const CompassTable& t, const std::string& uid = "0123456789abcdef0123456789abcdef") {
    MonitorStateIdentity id = monitor_state_identity(t, options());
    id.vessel_id = 1;
    id.vessel_name = "Example";
    id.vessel_imo = "9074729";
    id.compass_id = 1;
    id.compass_name = "standard";
    id.adjustment_uid = uid;
    id.adjustment_date = "2026-05-30";
    return id;
}

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }
bool same_bits(const std::optional<double>& a, const std::optional<double>& b) {
    return a.has_value() == b.has_value() && (!a || same_bits(*a, *b));
}

void expect_same(const MonitorObservation& a, const MonitorObservation& b) {
    EXPECT_TRUE(same_bits(a.time_s, b.time_s)) << a.time_s << " " << b.time_s;
    EXPECT_TRUE(same_bits(a.duration_s, b.duration_s));
    EXPECT_EQ(a.samples, b.samples);
    EXPECT_TRUE(same_bits(a.compass_course_deg, b.compass_course_deg));
    EXPECT_TRUE(same_bits(a.true_heading_deg, b.true_heading_deg));
    EXPECT_TRUE(same_bits(a.deviation_deg, b.deviation_deg)) << a.deviation_deg << " " << b.deviation_deg;
    EXPECT_TRUE(same_bits(a.std_error_deg, b.std_error_deg));
    EXPECT_TRUE(same_bits(a.sd_deg, b.sd_deg));
    EXPECT_TRUE(same_bits(a.rate_of_turn_deg_per_min, b.rate_of_turn_deg_per_min));
    EXPECT_TRUE(same_bits(a.heading_sd_deg, b.heading_sd_deg));
    EXPECT_TRUE(same_bits(a.speed_knots, b.speed_knots));
    EXPECT_TRUE(same_bits(a.latitude_deg, b.latitude_deg));
    EXPECT_TRUE(same_bits(a.longitude_deg, b.longitude_deg));
    EXPECT_TRUE(same_bits(a.variation_deg, b.variation_deg));
    EXPECT_EQ(a.variation_source, b.variation_source);
    EXPECT_EQ(a.source, b.source);
    EXPECT_TRUE(same_bits(a.hk_ratio, b.hk_ratio));
}

std::string state_text(const MonitorStateIdentity& id, const std::vector<MonitorObservation>& obs) {
    std::string s = monitor_state_header(id, 1780286400.0) + "\n";
    for (const auto& o : obs) s += monitor_state_line(o) + "\n";
    return s;
}

MonitorObservation awkward() {
    MonitorObservation o;
    o.time_s = 1780286430.0 + 0.1 + 0.2;       // not a short decimal
    o.duration_s = 59.900000000000006;
    o.samples = 600;
    o.compass_course_deg = std::nextafter(360.0, 0.0);  // the largest double below 360
    o.true_heading_deg = 1e-7;                  // exact_decimal writes it without an exponent
    o.deviation_deg = -std::nextafter(2.0 / 3.0, 1.0);
    o.std_error_deg = 5e-324;                   // the smallest subnormal
    o.sd_deg = 0.30000000000000004;
    o.rate_of_turn_deg_per_min = -0.0;
    o.heading_sd_deg = 1.0 / 3.0;
    o.speed_knots = std::nullopt;
    o.latitude_deg = -54.123456789012345;
    o.longitude_deg = 18.6;
    o.variation_deg = -3.5;
    o.variation_source = VariationSource::hdg_field;
    o.source = "HCHDG/HEHDT, variation \"from HDG\"";
    o.hk_ratio = 0.9123456789012345;
    return o;
}

TEST(MonitorState, ObservationsAndTheHeaderReadBackBitForBit) {
    double gap = 0;
    const std::vector<Timed> feed = voyage(gap);
    DeviationMonitor m(table_of_record(), options());
    for (const auto& x : feed) m.feed(x.t, x.s);
    std::vector<MonitorObservation> obs(m.observations().begin(), m.observations().end());
    ASSERT_GT(obs.size(), 100u);
    obs.push_back(awkward());

    const MonitorStateIdentity id = identity(table_of_record());
    const MonitorStateFile f = read_monitor_state(state_text(id, obs), "state.jsonl");
    EXPECT_FALSE(f.torn_line);
    ASSERT_EQ(f.observations.size(), obs.size());
    for (std::size_t i = 0; i < obs.size(); ++i) expect_same(f.observations[i], obs[i]);
    EXPECT_TRUE(f.identity.same_as(id));
    EXPECT_TRUE(same_bits(f.identity.table.coefficients.B, id.table.coefficients.B));
    EXPECT_TRUE(same_bits(f.identity.table.lambda, lambda));
    EXPECT_EQ(f.identity.vessel_id, 1);
    EXPECT_EQ(f.identity.vessel_name, "Example");
    EXPECT_EQ(f.identity.vessel_imo, "9074729");
    EXPECT_EQ(f.identity.compass_name, "standard");
    EXPECT_EQ(f.identity.adjustment_uid, "0123456789abcdef0123456789abcdef");
    EXPECT_EQ(f.identity.adjustment_date, "2026-05-30");
    // The awkward values as the file writes them: no exponent, the shortest exact digits.
    const std::string line = monitor_state_line(awkward());
    EXPECT_NE(line.find("\"true_heading\":0.0000001,"), std::string::npos) << line;
    EXPECT_NE(line.find("\"speed_knots\":null,"), std::string::npos) << line;
    EXPECT_NE(line.find("\"longitude\":18.6,"), std::string::npos) << line;
}

TEST(MonitorState, ResumedFromTheFirstHalfAndFedTheSecondGivesTheWholeVoyagesEstimateAndAlarms) {
    double gap = 0;
    const std::vector<Timed> feed = voyage(gap);
    const CompassTable table = table_of_record();

    DeviationMonitor whole(table, options());
    for (const auto& x : feed) whole.feed(x.t, x.s);
    whole.flush();
    const MonitorReport w = whole.report();

    // The first run: up to the middle of the outage, each observation appended to the state as it closes.
    TempDir dir;
    const std::string path = (dir.path / "state.jsonl").string();
    const MonitorStateIdentity id = identity(table);
    {
        DeviationMonitor first(table, options());
        const MonitorStateResume r0 = resume_monitor_state(path, id, first, 1780286400.0);
        EXPECT_FALSE(r0.existed);
        EXPECT_EQ(r0.resumed, 0u);
        std::uint64_t seen = 0;
        for (const auto& x : feed) {
            if (x.t >= gap + 15) break;
            first.feed(x.t, x.s);
            if (first.counts().observations > seen) {
                seen = first.counts().observations;
                append_monitor_state(path, first.observations().back());
            }
        }
        // Stopped in the outage (systemctl restart): the pair pending before it resolved, as the whole
        // voyage's monitor resolves it at the first sentence after the outage.
        first.flush();
        if (first.counts().observations > seen) append_monitor_state(path, first.observations().back());
    }
    // 40 min on 045° and 20 min on 160°, one observation a minute, less the windows of the turn.
    const MonitorStateFile saved = read_monitor_state(read_text(path), path);
    EXPECT_GE(saved.observations.size(), 50u);
    EXPECT_LE(saved.observations.size(), 60u);

    DeviationMonitor resumed(table, options());
    const MonitorStateResume r = resume_monitor_state(path, id, resumed, 1780300000.0);
    EXPECT_TRUE(r.existed);
    EXPECT_EQ(r.resumed, saved.observations.size());
    EXPECT_EQ(r.faded, 0u);
    EXPECT_TRUE(r.moved_aside.empty());
    ASSERT_TRUE(r.first_time_s && r.last_time_s);
    EXPECT_EQ(*r.first_time_s, saved.observations.front().time_s);
    EXPECT_EQ(*r.last_time_s, saved.observations.back().time_s);
    for (const auto& x : feed)
        if (x.t >= gap + 15) resumed.feed(x.t, x.s);
    resumed.flush();
    const MonitorReport g = resumed.report();

    EXPECT_EQ(g.counts.observations, w.counts.observations);
    EXPECT_GT(w.counts.observations, 100u);
    auto near = [](const CoefficientsDeg& a, const CoefficientsDeg& b) {
        EXPECT_NEAR(a.A, b.A, 1e-9);
        EXPECT_NEAR(a.B, b.B, 1e-9);
        EXPECT_NEAR(a.C, b.C, 1e-9);
        EXPECT_NEAR(a.D, b.D, 1e-9);
        EXPECT_NEAR(a.E, b.E, 1e-9);
    };
    near(g.single_course.coefficients, w.single_course.coefficients);
    near(g.single_course.std_errors, w.single_course.std_errors);
    near(g.full.coefficients, w.full.coefficients);
    near(g.full.std_errors, w.full.std_errors);
    EXPECT_EQ(g.mode, w.mode);
    EXPECT_NEAR(g.max_drift_deg, w.max_drift_deg, 1e-9);
    EXPECT_EQ(g.recommendation, w.recommendation);
    // The alarms raised in the first half (restored) and the second, at the same times.
    ASSERT_EQ(g.events.size(), w.events.size());
    ASSERT_FALSE(w.events.empty());
    for (std::size_t i = 0; i < w.events.size(); ++i) {
        EXPECT_EQ(g.events[i].kind, w.events[i].kind);
        EXPECT_EQ(g.events[i].raised, w.events[i].raised);
        EXPECT_EQ(g.events[i].time_s, w.events[i].time_s);
        EXPECT_NEAR(g.events[i].value_deg, w.events[i].value_deg, 1e-9);
    }
    bool some_raised_in_first_half = false;
    for (const auto& e : w.events) some_raised_in_first_half |= e.raised && e.time_s < gap;
    EXPECT_TRUE(some_raised_in_first_half);
    ASSERT_EQ(g.alarms.size(), w.alarms.size());
    for (std::size_t i = 0; i < w.alarms.size(); ++i) {
        EXPECT_EQ(g.alarms[i].active, w.alarms[i].active);
        EXPECT_NEAR(g.alarms[i].value_deg, w.alarms[i].value_deg, 1e-9);
    }
    // The drifted B shows: the ship's 3.0° against the table's 1.0°.
    EXPECT_NEAR(w.single_course.coefficients.B, 3.0, 0.3);
}

TEST(MonitorState, ATornLastLineIsDroppedAndReportedAndTheFileCompacted) {
    const MonitorStateIdentity id = identity(table_of_record());
    MonitorObservation a = awkward(), b = awkward();
    b.time_s += 60;
    const std::string whole_b = monitor_state_line(b);
    const std::string text = state_text(id, {a}) + whole_b.substr(0, whole_b.size() / 2);  // killed mid-write
    const MonitorStateFile f = read_monitor_state(text, "s.jsonl");
    ASSERT_EQ(f.observations.size(), 1u);
    EXPECT_EQ(f.torn_line, 3);

    // A complete last line whose newline did not make it is an observation.
    const MonitorStateFile g = read_monitor_state(state_text(id, {a}) + whole_b, "s.jsonl");
    EXPECT_EQ(g.observations.size(), 2u);
    EXPECT_FALSE(g.torn_line);

    TempDir dir;
    const fs::path path = dir.path / "state.jsonl";
    write_text(path, text);
    DeviationMonitor m(table_of_record(), options());
    const MonitorStateResume r = resume_monitor_state(path.string(), id, m, 1780300000.0);
    EXPECT_EQ(r.resumed, 1u);
    EXPECT_EQ(r.torn_line, 3);
    EXPECT_NE(monitor_state_notice(r).find("state.jsonl:3: the last line was torn"), std::string::npos) << monitor_state_notice(r);
    EXPECT_EQ(m.counts().observations, 1u);
    // Rewritten without it, the header kept (its creation time too).
    const std::string after = read_text(path);
    EXPECT_EQ(after, state_text(id, {a}));
}

TEST(MonitorState, GarbageAnywhereElseIsAnErrorNamingTheFileTheLineAndTheField) {
    const MonitorStateIdentity id = identity(table_of_record());
    const MonitorObservation a = awkward();
    auto error_of = [](const std::string& text) -> std::string {
        try {
            (void)read_monitor_state(text, "state.jsonl");
        } catch (const InputError& e) {
            return e.what();
        }
        return "no error";
    };
    const std::string head = monitor_state_header(id, 1780286400.0) + "\n";
    const std::string line = monitor_state_line(a);
    // A line of garbage between two observations.
    EXPECT_NE(error_of(head + line + "\nthis is not json\n" + line + "\n").find("state.jsonl:3: not valid JSON"), std::string::npos)
        << error_of(head + line + "\nthis is not json\n" + line + "\n");
    // A garbage last line that did end with its newline was written whole: not torn.
    EXPECT_NE(error_of(head + line + "\n{\"time\":1\n").find("state.jsonl:3:"), std::string::npos);
    // A field of the wrong type, a misspelt key, a deviation out of range.
    std::string bad = line;
    bad.replace(bad.find("\"samples\":600"), 13, "\"samples\":\"600\"");
    EXPECT_EQ(error_of(head + bad + "\n"), "state.jsonl:2: field 'samples': not an integer");
    std::string misspelt = line;
    misspelt.replace(misspelt.find("\"sd\":"), 5, "\"sdd\":");
    EXPECT_NE(error_of(head + misspelt + "\n").find("state.jsonl:2: field 'sdd': unknown key"), std::string::npos)
        << error_of(head + misspelt + "\n");
    MonitorObservation far = a;
    far.deviation_deg = 95;
    EXPECT_NE(error_of(head + monitor_state_line(far) + "\n").find("state.jsonl:2: field 'deviation': 95 is out of range"),
              std::string::npos);
    // Not a state at all; a newer format; a header with a bad table.
    EXPECT_NE(error_of("$HCHDG,45.0,,,,*00\n").find("state.jsonl:1:"), std::string::npos);
    EXPECT_NE(error_of("{\"format\":\"binnacle-monitor\"}\n").find("state.jsonl:1: field 'format': not a binnacle monitor state"),
              std::string::npos);
    std::string v2 = head;
    v2.replace(v2.find("\"format_version\":1"), 18, "\"format_version\":2");
    EXPECT_NE(error_of(v2).find("state.jsonl:1: field 'format_version': version 2"), std::string::npos) << error_of(v2);
    std::string no_lambda = head;
    no_lambda.replace(no_lambda.find(",\"lambda\":"), 10, ",\"lambda_\":");
    EXPECT_NE(error_of(no_lambda).find("state.jsonl:1: field 'table.lambda_': unknown key"), std::string::npos)
        << error_of(no_lambda);
    // The file is left as it was and the monitor untouched when resume refuses it.
    TempDir dir;
    const fs::path path = dir.path / "state.jsonl";
    const std::string garbage = head + "garbage\n" + line + "\n";
    write_text(path, garbage);
    DeviationMonitor m(table_of_record(), options());
    EXPECT_THROW((void)resume_monitor_state(path.string(), id, m, 1780300000.0), InputError);
    EXPECT_EQ(read_text(path), garbage);
    EXPECT_EQ(m.counts().observations, 0u);
}

TEST(MonitorState, AStateOfAnotherAdjustmentOrTableIsMovedAsideUntouchedAndTheMonitorStartsFresh) {
    const CompassTable table = table_of_record();
    const MonitorStateIdentity old_id = identity(table, "00000000000000000000000000000001");
    const std::string old_text = state_text(old_id, {awkward()});
    TempDir dir;
    const fs::path path = dir.path / "state.jsonl";
    write_text(path, old_text);

    const MonitorStateIdentity new_id = identity(table, "00000000000000000000000000000002");
    DeviationMonitor m(table, options());
    const double now = 1780300000.0;  // 2026-06-01T07:46:40Z
    const MonitorStateResume r = resume_monitor_state(path.string(), new_id, m, now);
    EXPECT_EQ(r.resumed, 0u);
    EXPECT_EQ(m.counts().observations, 0u);
    EXPECT_EQ(r.moved_aside, path.string() + ".superseded-20260601T074640Z");
    EXPECT_EQ(read_text(r.moved_aside), old_text);
    EXPECT_NE(monitor_state_notice(r).find("moved aside to " + r.moved_aside), std::string::npos);
    EXPECT_NE(r.moved_aside_because.find("adjustment 00000000000000000000000000000001"), std::string::npos) << r.moved_aside_because;
    // The new file: the new identity's header alone.
    const MonitorStateFile f = read_monitor_state(read_text(path), path.string());
    EXPECT_TRUE(f.identity.same_as(new_id));
    EXPECT_TRUE(f.observations.empty());

    // The same adjustment uid but a table one ulp off (a plain table given anew): aside too, a second name.
    MonitorStateIdentity nudged = new_id;
    nudged.table.coefficients.B = std::nextafter(nudged.table.coefficients.B, 1.0);
    write_text(path, state_text(new_id, {awkward()}));
    DeviationMonitor m2(nudged.table, options());
    const MonitorStateResume r2 = resume_monitor_state(path.string(), nudged, m2, now);
    EXPECT_EQ(r2.moved_aside, path.string() + ".superseded-20260601T074640Z-2");
    EXPECT_NE(r2.moved_aside_because.find("another table"), std::string::npos) << r2.moved_aside_because;
    EXPECT_EQ(m2.counts().observations, 0u);
}

TEST(MonitorState, ObservationsWhoseWeightHasFadedAreDropped) {
    // Half-life 1 day: an observation 20 half-lives older than the newest weighs 2^-20 ≈ 0.95e-6 < 1e-6;
    // one 19 half-lives older weighs 1.9e-6 and stays.
    MonitorOptions o = options();
    o.half_life_s = 86400;
    const MonitorStateIdentity id = identity(table_of_record());
    MonitorObservation newest = awkward(), older = awkward(), oldest = awkward();
    oldest.time_s = newest.time_s - 20 * 86400.0;
    older.time_s = newest.time_s - 19 * 86400.0;
    TempDir dir;
    const fs::path path = dir.path / "state.jsonl";
    write_text(path, state_text(id, {oldest, older, newest}));
    DeviationMonitor m(table_of_record(), o);
    const MonitorStateResume r = resume_monitor_state(path.string(), id, m, 1780300000.0);
    EXPECT_EQ(r.faded, 1u);
    EXPECT_EQ(r.resumed, 2u);
    EXPECT_EQ(*r.first_time_s, older.time_s);
    EXPECT_EQ(read_monitor_state(read_text(path), "s").observations.size(), 2u);
}

TEST(MonitorState, RestoreRefusesAMonitorAlreadyFed) {
    DeviationMonitor m(table_of_record(), options());
    m.add_observation(awkward());
    EXPECT_THROW(m.restore({awkward()}), std::logic_error);
}

}  // namespace state_test
}  // namespace binnacle
