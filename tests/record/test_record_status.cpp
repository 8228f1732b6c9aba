// Validity of a compass's table: record_status() with a chosen "today", and `binnacle status`.
#include <string>
#include <vector>

#include "binnacle/core/error.hpp"
#include "record_test_util.hpp"

namespace binnacle::rectest {
namespace {

long day(const char* iso) { return days_from_iso_date(iso, "test"); }

bool has_warning(const CompassStatus& s, const std::string& part) {
    for (const auto& w : s.warnings)
        if (w.find(part) != std::string::npos) return true;
    return false;
}

std::string warnings_of(const CompassStatus& s) {
    std::string t;
    for (const auto& w : s.warnings) t += "  " + w + "\n";
    return t;
}

/// One vessel "Status Ship" with a compass in each state on 2026-06-01 (default options):
///   none       no adjustment                                             → no table
///   fresh      adjusted 2026-01-10                                       → valid until 2027-01-10
///   prolonged  adjusted 2025-01-10, actualized 2025-12-01 (m 0.6, dB 0.4) → prolonged until 2026-12-01
///   stale      adjusted 2025-01-10, never actualized                     → actualization due (ran out 2026-01-10)
///   old        adjusted 2023-01-10, actualized 2024-06-01                → full adjustment due (2025-01-09)
///   drifting   adjusted 2025-09-01 without λ, actualized 2026-03-01 with dB 2.5, m_dB 1.2 → prolonged, warnings
///   unstated   adjusted 2025-09-01, actualized 2026-05-20 without accuracy → prolonged, warning
///   readjusted adjusted 2024-01-01 and actualized 2025-01-01, adjusted again 2026-02-01 → valid (the old
///              actualization does not count)
std::int64_t fill_status(Record& r) {
    Record::Transaction tx(r);
    Vessel v;
    v.name = "Status Ship";
    v.imo = "9321483";
    const auto vid = r.add_vessel(v);
    auto compass = [&](const char* name) {
        Compass c;
        c.vessel_id = vid;
        c.name = name;
        c.role = CompassRole::spare;
        return r.add_compass(c);
    };
    auto adjust = [&](std::int64_t cid, const char* date, bool lambda = true) {
        r.add_adjustment(sample_adjustment(cid, date, 8, lambda));
        return r.latest_adjustment(cid)->uid;
    };
    compass("none");
    adjust(compass("fresh"), "2026-01-10");
    const auto p = compass("prolonged");
    r.add_actualization(sample_actualization(p, adjust(p, "2025-01-10"), "2025-12-01", true, 0.4, -0.3, 0.6));
    adjust(compass("stale"), "2025-01-10");
    const auto o = compass("old");
    r.add_actualization(sample_actualization(o, adjust(o, "2023-01-10"), "2024-06-01", true));
    const auto d = compass("drifting");
    r.add_actualization(sample_actualization(d, adjust(d, "2025-09-01", false), "2026-03-01", true, 2.5, -0.5, 1.2));
    const auto u = compass("unstated");
    r.add_actualization(sample_actualization(u, adjust(u, "2025-09-01"), "2026-05-20", false));
    const auto ra = compass("readjusted");
    r.add_actualization(sample_actualization(ra, adjust(ra, "2024-01-01"), "2025-01-01", true));
    adjust(ra, "2026-02-01");
    tx.commit();
    return vid;
}

const CompassStatus& by_name(const std::vector<CompassStatus>& st, const std::string& name) {
    for (const auto& s : st)
        if (s.compass.name == name) return s;
    throw std::runtime_error("no compass " + name);
}

class Status : public RecordTest {};

TEST_F(Status, StatesValidUntilAndWarnings) {
    Record r(db(), Record::Mode::read_write);
    const auto vid = fill_status(r);
    StatusOptions o;
    o.today_days = day("2026-06-01");
    const auto st = record_status(r, vid, o);
    ASSERT_EQ(st.size(), 8u);

    const auto& none = by_name(st, "none");
    EXPECT_EQ(none.state, "no table");
    EXPECT_EQ(none.valid_until, "");
    EXPECT_FALSE(none.last_adjustment);
    EXPECT_FALSE(none.adjustment_age_years);
    EXPECT_TRUE(has_warning(none, "no full adjustment")) << warnings_of(none);

    const auto& fresh = by_name(st, "fresh");
    EXPECT_EQ(fresh.state, "valid");
    EXPECT_EQ(fresh.valid_until, "2027-01-10");
    ASSERT_TRUE(fresh.last_adjustment);
    EXPECT_EQ(fresh.last_adjustment->date, "2026-01-10");
    EXPECT_TRUE(fresh.last_adjustment->observations.empty()) << "status carries the adjustment without observations";
    EXPECT_FALSE(fresh.last_actualization);
    ASSERT_TRUE(fresh.adjustment_age_years);
    EXPECT_NEAR(*fresh.adjustment_age_years, static_cast<double>(day("2026-06-01") - day("2026-01-10")) / 365.2425, 1e-12);
    EXPECT_TRUE(fresh.warnings.empty()) << warnings_of(fresh);

    const auto& pro = by_name(st, "prolonged");
    EXPECT_EQ(pro.state, "prolonged");
    EXPECT_EQ(pro.valid_until, "2026-12-01");
    ASSERT_TRUE(pro.last_actualization);
    EXPECT_EQ(pro.last_actualization->date, "2025-12-01");
    ASSERT_TRUE(pro.actualization_age_years);
    EXPECT_NEAR(*pro.actualization_age_years, static_cast<double>(day("2026-06-01") - day("2025-12-01")) / 365.2425, 1e-12);
    EXPECT_TRUE(pro.warnings.empty()) << warnings_of(pro);

    const auto& stale = by_name(st, "stale");
    EXPECT_EQ(stale.state, "actualization due");
    EXPECT_EQ(stale.valid_until, "2026-01-10");
    EXPECT_TRUE(has_warning(stale, "2026-01-10")) << warnings_of(stale);

    const auto& old = by_name(st, "old");
    EXPECT_EQ(old.state, "full adjustment due");
    EXPECT_EQ(old.valid_until, "2025-01-09");  // 2023-01-10 + 730 days (2024 is a leap year)
    EXPECT_TRUE(has_warning(old, "2025-01-09")) << warnings_of(old);

    const auto& dr = by_name(st, "drifting");
    EXPECT_EQ(dr.state, "prolonged");
    EXPECT_EQ(dr.valid_until, "2027-03-01");
    EXPECT_TRUE(has_warning(dr, "drifted by 2.5")) << warnings_of(dr);
    EXPECT_TRUE(has_warning(dr, "accurate to only 1.20")) << warnings_of(dr);
    EXPECT_TRUE(has_warning(dr, "no \xCE\xBB")) << warnings_of(dr);  // no λ
    EXPECT_EQ(dr.warnings.size(), 3u) << warnings_of(dr);

    const auto& un = by_name(st, "unstated");
    EXPECT_EQ(un.state, "prolonged");
    EXPECT_EQ(un.valid_until, "2027-05-20");
    EXPECT_TRUE(has_warning(un, "no stated accuracy")) << warnings_of(un);
    EXPECT_EQ(un.warnings.size(), 1u) << warnings_of(un);

    const auto& ra = by_name(st, "readjusted");
    EXPECT_EQ(ra.state, "valid");
    EXPECT_EQ(ra.valid_until, "2027-02-01");
    EXPECT_FALSE(ra.last_actualization) << "an actualization of the previous adjustment";
    EXPECT_EQ(ra.last_adjustment->date, "2026-02-01");
}

TEST_F(Status, BoundariesAndLimits) {
    Record r(db(), Record::Mode::read_write);
    const auto vid = fill_status(r);
    StatusOptions o;
    // "fresh" is valid to the last day, with a warning a month before, and due the day after.
    o.today_days = day("2027-01-10");
    EXPECT_EQ(by_name(record_status(r, vid, o), "fresh").state, "valid");
    EXPECT_TRUE(has_warning(by_name(record_status(r, vid, o), "fresh"), "runs out in 0 days"));
    o.today_days = day("2026-12-11");
    EXPECT_TRUE(has_warning(by_name(record_status(r, vid, o), "fresh"), "runs out in 30 days"));
    o.today_days = day("2026-12-10");
    EXPECT_TRUE(by_name(record_status(r, vid, o), "fresh").warnings.empty());
    o.today_days = day("2027-01-11");
    EXPECT_EQ(by_name(record_status(r, vid, o), "fresh").state, "actualization due");
    // Two years after the adjustment (730 days) the full adjustment is due, actualized or not.
    o.today_days = day("2027-01-10");
    EXPECT_EQ(by_name(record_status(r, vid, o), "prolonged").state, "actualization due");
    o.today_days = day("2027-01-11");
    EXPECT_EQ(by_name(record_status(r, vid, o), "prolonged").state, "full adjustment due");

    // Other periods and limits.
    StatusOptions p;
    p.today_days = day("2026-06-01");
    p.actualization_period_years = 0.25;  // 91 days
    p.adjustment_period_years = 10;
    p.max_prolongation_years = 1.5;  // 547 days
    p.drift_limit_deg = 3;
    p.accuracy_limit_deg = 1.5;
    const auto st = record_status(r, vid, p);
    EXPECT_EQ(by_name(st, "fresh").state, "actualization due");
    EXPECT_EQ(by_name(st, "fresh").valid_until, "2026-04-11");
    EXPECT_EQ(by_name(st, "prolonged").state, "actualization due");
    EXPECT_EQ(by_name(st, "prolonged").valid_until, "2026-03-02");
    EXPECT_EQ(by_name(st, "stale").state, "actualization due");
    EXPECT_EQ(by_name(st, "stale").valid_until, "2025-04-11");
    EXPECT_EQ(by_name(st, "old").state, "full adjustment due");
    EXPECT_EQ(by_name(st, "old").valid_until, "2024-07-10");  // 2023-01-10 + 547 days
    const auto& dr = by_name(st, "drifting");
    EXPECT_EQ(dr.state, "actualization due");
    EXPECT_EQ(dr.valid_until, "2026-05-31");
    EXPECT_TRUE(has_warning(dr, "ran out on 2026-05-31")) << warnings_of(dr);
    EXPECT_FALSE(has_warning(dr, "drifted")) << warnings_of(dr);
    EXPECT_FALSE(has_warning(dr, "accurate to only")) << warnings_of(dr);
    StatusOptions q = p;
    q.today_days = day("2026-05-01");
    const auto st2 = record_status(r, vid, q);
    EXPECT_EQ(by_name(st2, "drifting").state, "prolonged");
    EXPECT_TRUE(has_warning(by_name(st2, "drifting"), "runs out in 30 days")) << warnings_of(by_name(st2, "drifting"));

    // A record with no compasses, and a vessel id that has none.
    EXPECT_TRUE(record_status(r, vid + 1000, o).empty());
}

TEST_F(Status, DatesConvert) {
    EXPECT_EQ(day("1970-01-01"), 0);
    EXPECT_EQ(day("2026-11-28"), 20785);
    EXPECT_EQ(iso_date_from_days(20785), "2026-11-28");
    EXPECT_EQ(iso_date_from_days(day("2024-02-29")), "2024-02-29");
    for (const char* bad : {"2026-02-29", "2026-13-01", "2026-1-01", "26-11-28", "2026/11/28", "2026-11-28x", "",
                            "1899-12-31", "2026-00-10", "2026-11-00"})
        EXPECT_THROW((void)day(bad), InputError) << bad;
}

TEST_F(Status, CliStatusJsonMatchesTheLibrary) {
    std::int64_t vid = 0;
    {
        Record r(db(), Record::Mode::read_write);
        vid = fill_status(r);
    }
    const ProcResult res = bn_ok({"status", "--vessel", "9321483", "--date", "2026-06-01", "--json", "--db", db()});
    const json j = parse_json(res.out, res.describe());
    ASSERT_TRUE(j.is_object());
    EXPECT_EQ(j["date"], "2026-06-01");
    EXPECT_EQ(j["vessel"]["name"], "Status Ship");
    const Record r(db(), Record::Mode::read_only);
    StatusOptions o;
    o.today_days = day("2026-06-01");
    const auto st = record_status(r, vid, o);
    ASSERT_EQ(j["compasses"].size(), st.size());
    for (std::size_t i = 0; i < st.size(); ++i) {
        const json& c = j["compasses"][i];
        SCOPED_TRACE(st[i].compass.name);
        EXPECT_EQ(c["name"], st[i].compass.name);
        EXPECT_EQ(c["state"], st[i].state);
        if (st[i].valid_until.empty()) {
            EXPECT_TRUE(c["valid_until"].is_null());
        } else {
            EXPECT_EQ(c["valid_until"], st[i].valid_until);
        }
        EXPECT_EQ(c["warnings"].size(), st[i].warnings.size());
        if (st[i].last_adjustment) {
            EXPECT_EQ(c["last_adjustment"], st[i].last_adjustment->date);
        } else {
            EXPECT_TRUE(c["last_adjustment"].is_null());
        }
        if (st[i].last_actualization) {
            EXPECT_EQ(c["last_actualization"], st[i].last_actualization->date);
        } else {
            EXPECT_TRUE(c["last_actualization"].is_null());
        }
    }
    EXPECT_EQ(j["compasses"][1]["valid_until"], "2027-01-10");
    EXPECT_EQ(j["compasses"][4]["state"], "full adjustment due");

    // The periods as options; the text form names every state.
    const ProcResult p = bn_ok({"status", "--vessel", "Status Ship", "--date", "2026-06-01", "--json",
                                "--actualization-period", "0.25", "--adjustment-period", "10", "--max-prolongation",
                                "1.5", "--drift-limit", "3", "--accuracy-limit", "1.5", "--db", db()});
    const json jp = parse_json(p.out, p.describe());
    EXPECT_EQ(jp["compasses"][1]["state"], "actualization due");
    EXPECT_EQ(jp["compasses"][1]["valid_until"], "2026-04-11");
    const ProcResult t = bn_ok({"status", "--vessel", "#1", "--date", "2026-06-01", "--db", db()});
    for (const char* s : {"no table", "valid", "prolonged", "actualization due", "full adjustment due", "2027-01-10",
                          "drifted"})
        EXPECT_NE(t.out.find(s), std::string::npos) << s << "\n" << t.out;

    // Bad input.
    bn_bad({"status", "--vessel", "Nobody", "--date", "2026-06-01", "--db", db()});
    bn_bad({"status", "--vessel", "9321483", "--date", "2026-02-30", "--db", db()});
    bn_bad({"status", "--vessel", "9321483", "--actualization-period", "-1", "--db", db()});
}

}  // namespace
}  // namespace binnacle::rectest
