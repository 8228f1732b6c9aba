// The compass record through its library API: IMO numbers, hostile strings, schema migration, the
// export → import → export round trip.
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "binnacle/core/error.hpp"
#include "record_test_util.hpp"

namespace binnacle::rectest {
namespace {

// ---- IMO numbers ---------------------------------------------------------------------------------

TEST(Imo, ValidNumbersWithAndWithoutPrefix) {
    EXPECT_TRUE(valid_imo("9074729"));
    EXPECT_TRUE(valid_imo("IMO 9074729"));
    // Checked by hand with the rule (weights 7..2 on the first six digits; the sum's last digit is the 7th):
    // Emma Mærsk 9321483: 63+18+10+4+12+16 = 123 → 3.
    EXPECT_TRUE(valid_imo("9321483"));
    // Ever Given 9811000: 63+48+5+4+0+0 = 120 → 0.
    EXPECT_TRUE(valid_imo("9811000"));
    EXPECT_TRUE(valid_imo("IMO 9811000"));
    // Queen Mary 2 9241061: 63+12+20+4+0+12 = 111 → 1.
    EXPECT_TRUE(valid_imo("9241061"));
    EXPECT_EQ(normalize_imo("IMO 9074729"), "9074729");
    EXPECT_EQ(normalize_imo("9241061"), "9241061");
}

TEST(Imo, InvalidNumbers) {
    for (const char* bad : {"9074728", "907472", "90747290", "abcdefg", "", "IMO", "IMO 907472", "9O74729", "9074729 ",
                            "9074729\n", "IMO 9074728", "9321484", "9811001", "+907472", "-9074729", "907 4729"}) {
        EXPECT_FALSE(valid_imo(bad)) << '"' << bad << '"';
        EXPECT_THROW((void)normalize_imo(bad), InputError) << '"' << bad << '"';
    }
}

TEST(Imo, ExactlyOneCheckDigitFitsEachPrefix) {
    std::mt19937 rng(20261128);
    for (int trial = 0; trial < 500; ++trial) {
        std::string p;
        int sum = 0;
        for (int i = 0; i < 6; ++i) {
            const int d = static_cast<int>(rng() % 10);
            p += static_cast<char>('0' + d);
            sum += d * (7 - i);
        }
        int fits = 0;
        for (char c = '0'; c <= '9'; ++c) {
            const bool ok = valid_imo(p + c);
            fits += ok ? 1 : 0;
            EXPECT_EQ(ok, c - '0' == sum % 10) << p << c;
        }
        EXPECT_EQ(fits, 1) << p;
    }
}

// ---- hostile strings through the API -----------------------------------------------------------------

const std::vector<std::string>& hostile_good() {
    static const std::vector<std::string> v = {
        "O'Brien's \"Quoted\" ship",
        "'; DROP TABLE vessel; --",
        "\"); DELETE FROM adjustment; --",
        "back\\slash \\n \\0 \\\\ end\\",
        "Kompas \xF0\x9F\xA7\xAD \xE2\x9A\x93 \xC5\xBB\xC3\xB3\xC5\x82\xC4\x87 \xE6\x97\xA5\xE6\x9C\xAC\xE4\xB8\xB8 "
        "\xD9\x85\xD8\xB1\xD8\xAD\xD8\xA8\xD8\xA7",  // 🧭 ⚓ Żółć 日本丸 مرحبا
        "e\xCC\x81 combining, \xEF\xBB\xBF BOM inside, \xF4\x8F\xBF\xBF max",
        "%s %n %d {} {0} ${HOME} `id` $(id)",
        "NULL",
        "   leading and trailing spaces   ",
    };
    return v;
}

struct BadText {
    std::string what, text;
};

const std::vector<BadText>& hostile_bad() {
    static const std::vector<BadText> v = {
        {"embedded NUL", std::string("abc\0def", 7)},
        // The bidirectional controls: they would show the text in another order than the one stored.
        {"RLO (U+202E)", "Exa\xE2\x80\xAEmple"},
        {"LRE, RLE, PDF, LRO (U+202A-D)", "\xE2\x80\xAA\xE2\x80\xAB\xE2\x80\xAC\xE2\x80\xAD"},
        {"LRI (U+2066)", "a\xE2\x81\xA6z"},
        {"RLI (U+2067)", "a\xE2\x81\xA7z"},
        {"FSI (U+2068)", "a\xE2\x81\xA8z"},
        {"PDI (U+2069)", "a\xE2\x81\xA9z"},
        {"LRM (U+200E)", "a\xE2\x80\x8Ez"},
        {"RLM (U+200F)", "a\xE2\x80\x8Fz"},
        {"ALM (U+061C)", "a\xD8\x9Cz"},
        {"NUL only", std::string(1, '\0')},
        {"SOH", "a\x01z"},
        {"ESC sequence", "red \x1b[31m text"},
        {"DEL", "a\x7fz"},
        {"carriage return", "a\rb"},
        {"bell", "\a"},
        {"overlong '/' (C0 AF)", "a\xC0\xAFz"},
        {"overlong 3-byte (E0 80 AF)", "a\xE0\x80\xAFz"},
        {"overlong 4-byte (F0 80 80 AF)", "a\xF0\x80\x80\xAFz"},
        {"lone continuation byte", "a\x80z"},
        {"continuation bytes only", "\xBF\xBF"},
        {"truncated 3-byte at end", "abc\xE2\x82"},
        {"truncated 4-byte at end", "abc\xF0\x9F\x98"},
        {"truncated 2-byte mid-string", "a\xC3z"},
        {"UTF-16 surrogate encoded (ED A0 80)", "a\xED\xA0\x80z"},
        {"low surrogate encoded (ED BF BF)", "a\xED\xBF\xBFz"},
        {"above U+10FFFF (F4 90 80 80)", "a\xF4\x90\x80\x80z"},
        {"byte FF", "a\xFFz"},
        {"byte FE", "\xFE"},
        {"Latin-1 e-acute", "caf\xE9"},
        {"1 MB", std::string(1 << 20, 'x')},
    };
    return v;
}

struct ApiRecord {
    explicit ApiRecord(const std::string& p) : r(p, Record::Mode::read_write) {
        Record::Transaction tx(r);
        Vessel v;
        v.name = "Base";
        v.imo = "9074729";
        vessel = r.add_vessel(v);
        Compass c;
        c.vessel_id = vessel;
        c.name = "standard";
        compass = r.add_compass(c);
        Adjustment a = sample_adjustment(compass, "2026-11-28", 8, true);
        r.add_adjustment(a);
        adj_uid = r.latest_adjustment(compass)->uid;
        r.add_actualization(sample_actualization(compass, adj_uid, "2027-05-01", true));
        tx.commit();
    }
    Record r;
    std::int64_t vessel = 0, compass = 0;
    std::string adj_uid;
};

class HostileApi : public RecordTest {};

TEST_F(HostileApi, StoredAndReturnedUnchanged) {
    ApiRecord base(db());
    Record& r = base.r;
    int k = 0;
    for (const std::string& s : hostile_good()) {
        SCOPED_TRACE(s);
        ++k;
        Vessel v;
        v.name = s;
        v.call_sign = "S'\"\\\xE2\x9A\x93" + std::to_string(k);  // S'"\⚓k
        v.note = s + "\n\tsecond line " + s;
        std::int64_t vid = 0, cid = 0;
        {
            Record::Transaction tx(r);
            vid = r.add_vessel(v);
            Compass c;
            c.vessel_id = vid;
            c.name = s;
            c.make = s, c.serial = s, c.position = s;
            c.role = CompassRole::steering;
            cid = r.add_compass(c);
            Adjustment a = sample_adjustment(cid, "2026-11-28", 8, true, static_cast<unsigned>(k));
            a.place = s, a.adjuster = s, a.correctors_text = s + "\n" + s, a.note = s, a.source = s;
            a.observations[0].source = s, a.observations[0].note = s;
            a.correctors.push_back({s, 2, s, s, s});
            r.add_adjustment(a);
            const auto uid = r.latest_adjustment(cid)->uid;
            Actualization t = sample_actualization(cid, uid, "2027-01-01", true);
            t.deviation_source = s, t.hk_method = s, t.hk_detail = s, t.observer = s, t.corrector_moves = s, t.note = s;
            r.add_actualization(t);
            tx.commit();
        }
        // Found by name, returned unchanged.
        const Vessel got = r.find_vessel(s);
        EXPECT_EQ(got.id, vid);
        EXPECT_EQ(got.name, s);
        EXPECT_EQ(got.call_sign, v.call_sign);
        EXPECT_EQ(got.note, v.note);
        const Compass gc = r.find_compass(vid, s);
        EXPECT_EQ(gc.id, cid);
        EXPECT_EQ(gc.make, s);
        EXPECT_EQ(gc.serial, s);
        EXPECT_EQ(gc.position, s);
        const auto adj = r.adjustments(cid);
        ASSERT_EQ(adj.size(), 1u);
        EXPECT_EQ(adj[0].place, s);
        EXPECT_EQ(adj[0].adjuster, s);
        EXPECT_EQ(adj[0].correctors_text, s + "\n" + s);
        EXPECT_EQ(adj[0].note, s);
        EXPECT_EQ(adj[0].source, s);
        EXPECT_EQ(adj[0].observations[0].source, s);
        EXPECT_EQ(adj[0].observations[0].note, s);
        ASSERT_EQ(adj[0].correctors.size(), 1u);
        EXPECT_EQ(adj[0].correctors[0].kind, s);
        EXPECT_EQ(adj[0].correctors[0].side, s);
        const auto act = r.actualizations(cid);
        ASSERT_EQ(act.size(), 1u);
        EXPECT_EQ(act[0].observer, s);
        EXPECT_EQ(act[0].hk_detail, s);
        EXPECT_EQ(act[0].corrector_moves, s);
    }
    // The SQL-looking names did nothing: all tables and the base data are there.
    EXPECT_EQ(r.vessels().size(), hostile_good().size() + 1);
    EXPECT_EQ(r.vessels()[0].name, "Base");
    EXPECT_EQ(r.adjustments(base.compass).size(), 1u);
    {
        RawDb raw(db());
        for (const char* t : {"vessel", "compass", "adjustment", "observation", "actualization", "corrector"})
            EXPECT_TRUE(raw.has_table(t)) << t;
        EXPECT_EQ(raw.scalar("SELECT count(*) FROM adjustment"), static_cast<std::int64_t>(hostile_good().size() + 1));
    }
    // Export → import into an empty record → export: the same bytes, the strings intact in the JSON.
    const std::string e1 = r.export_json();
    const json j = parse_json(e1, "export");
    ASSERT_TRUE(j.is_object());
    for (std::size_t i = 0; i < hostile_good().size(); ++i)
        EXPECT_EQ(j["vessels"][i + 1]["name"].get<std::string>(), hostile_good()[i]);
    Record other(file("copy.db").string(), Record::Mode::read_write);
    EXPECT_EQ(other.import_json(e1, "export.json"), static_cast<int>(hostile_good().size() + 1));
    EXPECT_EQ(other.export_json(), e1);
}

TEST_F(HostileApi, RefusedWithInputErrorAndNothingWritten) {
    ApiRecord base(db());
    Record& r = base.r;
    const std::string before = r.export_json();
    auto counts = [&] {
        RawDb raw(db());
        std::string s;
        for (const char* t : {"vessel", "compass", "adjustment", "observation", "actualization", "corrector"})
            s += std::to_string(raw.scalar(std::string("SELECT count(*) FROM ") + t)) + " ";
        return s;
    };
    const std::string counts_before = counts();

    using Setter = std::function<void(const std::string&)>;
    const std::vector<std::pair<std::string, Setter>> fields = {
        {"vessel name",
         [&](const std::string& s) {
             Vessel v;
             v.name = s;
             r.add_vessel(v);
         }},
        {"vessel note",
         [&](const std::string& s) {
             Vessel v;
             v.name = "note test";
             v.note = s;
             r.add_vessel(v);
         }},
        {"vessel call sign",
         [&](const std::string& s) {
             Vessel v;
             v.name = "call sign test";
             v.call_sign = s;
             r.add_vessel(v);
         }},
        {"compass name",
         [&](const std::string& s) {
             Compass c;
             c.vessel_id = base.vessel;
             c.name = s;
             r.add_compass(c);
         }},
        {"compass make",
         [&](const std::string& s) {
             Compass c;
             c.vessel_id = base.vessel;
             c.name = "make test";
             c.make = s;
             r.add_compass(c);
         }},
        {"adjustment place",
         [&](const std::string& s) {
             Adjustment a = sample_adjustment(base.compass, "2027-01-01", 12, true);
             a.place = s;
             r.add_adjustment(a);
         }},
        {"adjustment note",
         [&](const std::string& s) {
             Adjustment a = sample_adjustment(base.compass, "2027-01-01", 12, true);
             a.note = s;
             r.add_adjustment(a);
         }},
        {"observation note (the last of 12)",
         [&](const std::string& s) {
             Adjustment a = sample_adjustment(base.compass, "2027-01-01", 12, true);
             a.observations.back().note = s;
             r.add_adjustment(a);
         }},
        {"corrector kind",
         [&](const std::string& s) {
             Adjustment a = sample_adjustment(base.compass, "2027-01-01", 12, true);
             a.correctors.push_back({s, 1, "", "", ""});
             r.add_adjustment(a);
         }},
        {"actualization observer",
         [&](const std::string& s) {
             Actualization t = sample_actualization(base.compass, base.adj_uid, "2027-06-01", true);
             t.observer = s;
             r.add_actualization(t);
         }},
        {"actualization note",
         [&](const std::string& s) {
             Actualization t = sample_actualization(base.compass, base.adj_uid, "2027-06-01", true);
             t.note = s;
             r.add_actualization(t);
         }},
    };
    for (const auto& [fname, set] : fields) {
        for (const auto& bad : hostile_bad()) {
            SCOPED_TRACE(fname + ": " + bad.what);
            try {
                set(bad.text);
                ADD_FAILURE() << "accepted";
            } catch (const InputError& e) {
                EXPECT_FALSE(std::string(e.what()).empty());
                EXPECT_EQ(std::string(e.what()).find('\0'), std::string::npos);
                EXPECT_LT(std::strlen(e.what()), 400u) << "the message should not echo a 1 MB input";
            } catch (const std::exception& e) {
                ADD_FAILURE() << "not an InputError: " << e.what();
            }
        }
    }
    // Newline and tab are fine in notes, not in names.
    for (const std::string s : {"two\nlines", "tab\there"}) {
        Vessel v;
        v.name = s;
        EXPECT_THROW(r.add_vessel(v), InputError) << s;
        Compass c;
        c.vessel_id = base.vessel;
        c.name = s;
        EXPECT_THROW(r.add_compass(c), InputError) << s;
    }
    // Nor the refused ones inside a transaction.
    {
        Record::Transaction tx(r);
        Vessel v;
        v.name = "ok in a failing transaction";
        r.add_vessel(v);
        Vessel w;
        w.name = std::string("bad\0name", 8);
        EXPECT_THROW(r.add_vessel(w), InputError);
        // Not committed: rolled back when tx goes out of scope.
    }
    EXPECT_EQ(r.export_json(), before);
    EXPECT_EQ(counts(), counts_before);
    RawDb raw(db());
    EXPECT_EQ(raw.text("PRAGMA quick_check"), "ok");
}

TEST_F(HostileApi, BidiControlRefusedNamingTheFieldAndTheCharacter) {
    ApiRecord base(db());
    Record& r = base.r;
    const std::string before = r.export_json();
    Vessel v;
    v.name = "Exa\xE2\x80\xAEmple";
    try {
        r.add_vessel(v);
        ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "name");
        EXPECT_EQ(e.reason(), "contains a bidirectional control (\\u202e) at byte 4: it would show the text in "
                              "another order than the one stored");
    }
    Actualization a = sample_actualization(base.compass, base.adj_uid, "2027-06-01", true);
    a.observer = "2/O \xE2\x81\xA7";
    try {
        r.add_actualization(a);
        ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "observer");
        EXPECT_NE(e.reason().find("(\\u2067) at byte 5"), std::string::npos) << e.what();
    }
    Vessel w;
    w.name = "Ctl";
    w.note = "ok\nline \x1b[2J";
    try {
        r.add_vessel(w);
        ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "note");
        EXPECT_EQ(e.reason(), "contains a control character (\\x1b) at byte 9");
    }
    EXPECT_EQ(r.export_json(), before);
}

TEST_F(HostileApi, C1ControlCharactersRefused) {
    Record r(db(), Record::Mode::read_write);
    for (const std::string s : {"a\xC2\x9B""31mred", "a\xC2\x85z", "\xC2\x80", "\xC2\x9F"}) {
        Vessel v;
        v.name = s;
        EXPECT_THROW(r.add_vessel(v), InputError);
    }
    EXPECT_TRUE(r.vessels().empty());
}

TEST_F(HostileApi, EmptyNamesAndNonFiniteNumbersRefused) {
    ApiRecord base(db());
    Record& r = base.r;
    const std::string before = r.export_json();
    Vessel v;
    EXPECT_THROW(r.add_vessel(v), InputError);
    Compass c;
    c.vessel_id = base.vessel;
    EXPECT_THROW(r.add_compass(c), InputError);
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    for (double bad : {nan, inf, -inf}) {
        Adjustment a = sample_adjustment(base.compass, "2027-01-01", 10, true);
        a.B = bad;
        EXPECT_THROW(r.add_adjustment(a), InputError);
        a = sample_adjustment(base.compass, "2027-01-01", 10, true);
        a.observations[9].deviation = bad;
        EXPECT_THROW(r.add_adjustment(a), InputError);
        a = sample_adjustment(base.compass, "2027-01-01", 10, true);
        a.lambda = bad;
        EXPECT_THROW(r.add_adjustment(a), InputError);
        Actualization t = sample_actualization(base.compass, base.adj_uid, "2027-06-01", true);
        t.dC = bad;
        EXPECT_THROW(r.add_actualization(t), InputError);
        t = sample_actualization(base.compass, base.adj_uid, "2027-06-01", true);
        t.m_dB = bad;
        EXPECT_THROW(r.add_actualization(t), InputError);
    }
    Adjustment a = sample_adjustment(base.compass, "2027-01-01", 10, true);
    a.observations.clear();
    EXPECT_THROW(r.add_adjustment(a), InputError);
    a = sample_adjustment(base.compass, "2027-02-30", 10, true);
    EXPECT_THROW(r.add_adjustment(a), InputError);
    a = sample_adjustment(base.compass, "2027-01-01", 10, true);
    a.latitude = 91;
    EXPECT_THROW(r.add_adjustment(a), InputError);
    // An actualization of an adjustment that does not exist, or dated before it.
    Actualization t = sample_actualization(base.compass, std::string(32, 'f'), "2027-06-01", true);
    EXPECT_THROW(r.add_actualization(t), InputError);
    t = sample_actualization(base.compass, base.adj_uid, "2026-01-01", true);
    EXPECT_THROW(r.add_actualization(t), InputError);
    EXPECT_EQ(r.export_json(), before);
}

// ---- migration --------------------------------------------------------------------------------------

class Migration : public RecordTest {};

TEST_F(Migration, Version1FileMigratesToCurrent) {
    const std::string p = db();
    create_record_at_schema(p, 1);
    {
        RawDb raw(p);
        EXPECT_EQ(raw.scalar("PRAGMA user_version"), 1);
        EXPECT_EQ(raw.scalar("PRAGMA application_id"), 0x42494E4E);
        EXPECT_TRUE(raw.has_table("adjustment"));
        EXPECT_FALSE(raw.has_table("corrector"));
    }
    {
        Record r(p, Record::Mode::read_write);
        EXPECT_EQ(r.schema_version(), record_schema_version);
    }
    RawDb raw(p);
    EXPECT_EQ(raw.scalar("PRAGMA user_version"), record_schema_version);
    EXPECT_TRUE(raw.has_table("corrector"));
    EXPECT_EQ(raw.text("PRAGMA quick_check"), "ok");
    // Opening again changes nothing.
    {
        Record r(p, Record::Mode::read_write);
        EXPECT_EQ(r.schema_version(), record_schema_version);
    }
}

TEST_F(Migration, CreateAtEachVersionAndRefusals) {
    for (int v = 1; v <= record_schema_version; ++v) {
        const std::string p = file(std::string("v").append(std::to_string(v)).append(".db")).string();
        create_record_at_schema(p, v);
        RawDb raw(p);
        EXPECT_EQ(raw.scalar("PRAGMA user_version"), v);
        EXPECT_THROW(create_record_at_schema(p, v), InputError) << "an existing file";
    }
    EXPECT_THROW(create_record_at_schema(file("v0.db").string(), 0), InputError);
    EXPECT_THROW(create_record_at_schema(file("v99.db").string(), record_schema_version + 1), InputError);
    EXPECT_FALSE(fs::exists(file("v0.db")));
    EXPECT_FALSE(fs::exists(file("v99.db")));
}

/// A version-1 record with one vessel, compass, adjustment of 8 observations and an actualization, all
/// written with raw SQL as binnacle 0.0 would have written them.
void fill_version1(const std::string& p) {
    create_record_at_schema(p, 1);
    RawDb raw(p, true);
    raw.exec("BEGIN");
    raw.exec("INSERT INTO vessel (id, name, imo, call_sign, note, software_version, recorded_utc) VALUES "
             "(1, 'Old Ship', '9074729', 'SQXY', 'kept since v1', '0.0.1', '2025-01-01T00:00:00Z')");
    raw.exec("INSERT INTO compass (id, vessel_id, name, role, make, serial, position, software_version, recorded_utc) "
             "VALUES (1, 1, 'standard', 'standard', 'Cassens & Plath', 'S/N 1', 'monkey island', '0.0.1', "
             "'2025-01-01T00:00:00Z')");
    raw.exec("INSERT INTO adjustment (id, uid, compass_id, date, place, latitude, longitude, adjuster, h_nt, z_nt, a, b, "
             "c, d, e, se_a, se_b, se_c, se_d, se_e, lambda, lambda_mean, lambda_se, m, n, u, v, residual_rms, sigma, "
             "correctors_text, note, source, observation_count, software_version, recorded_utc) VALUES (1, "
             "'0123456789abcdef0123456789abcdef', 1, '2025-03-01', 'Gdynia', 54.5, 18.55, 'A. Nowak', 17400, 45000, "
             "0.3, 1.1, -1.2, 1.3, 0.4, 0.07, 0.1, 0.1, 0.1, 0.1, 0.92, 0.921, 0.004, 0.5, 0.98, -0.3, 0.97, 0.12, "
             "0.2, 'B magnets 2 red forward tray 3', 'v1 note', 'swing.csv', 8, '0.0.1', '2025-03-01T10:00:00Z')");
    for (int k = 0; k < 8; ++k)
        raw.exec("INSERT INTO observation (adjustment_id, seq, compass_course, deviation, hk_ratio, source, note, fitted, "
                 "residual) VALUES (1, " +
                 std::to_string(k) + ", " + std::to_string(45 * k) + ".0, 0.5, 0.93, 'leading line', '', 0.45, 0.05)");
    raw.exec("INSERT INTO actualization (uid, compass_id, adjustment_uid, date, compass_course, deviation, "
             "deviation_source, hk_method, hk_detail, hk_ratio, m_hk, m_h, lambda, b, c, db, dc, b_simplified, "
             "c_simplified, target_reading, target_hk_ratio, m_db, m_dc, observer, corrector_moves, note, "
             "software_version, recorded_utc) VALUES ('fedcba9876543210fedcba9876543210', 1, "
             "'0123456789abcdef0123456789abcdef', '2026-03-01', 45, 2.9, 'sun', 'ratio', '', 0.95, 0.01, 0.01, "
             "0.92, 2.5, -0.6, 1.4, 0.6, 2.51, -0.61, 46.4, 0.95, 0.8, 0.8, '2/O', '', '', '0.0.1', "
             "'2026-03-01T10:00:00Z')");
    raw.exec("COMMIT");
}

void expect_version1_data(const Record& r) {
    const auto vs = r.vessels();
    ASSERT_EQ(vs.size(), 1u);
    EXPECT_EQ(vs[0].name, "Old Ship");
    EXPECT_EQ(vs[0].imo, "9074729");
    EXPECT_EQ(vs[0].note, "kept since v1");
    const auto cs = r.compasses(vs[0].id);
    ASSERT_EQ(cs.size(), 1u);
    EXPECT_EQ(cs[0].make, "Cassens & Plath");
    const auto adj = r.adjustments(cs[0].id);
    ASSERT_EQ(adj.size(), 1u);
    EXPECT_EQ(adj[0].uid, "0123456789abcdef0123456789abcdef");
    EXPECT_EQ(adj[0].place, "Gdynia");
    EXPECT_EQ(adj[0].B, 1.1);
    EXPECT_EQ(adj[0].lambda, 0.92);
    EXPECT_EQ(adj[0].correctors_text, "B magnets 2 red forward tray 3");
    ASSERT_EQ(adj[0].observations.size(), 8u);
    EXPECT_EQ(adj[0].observations[7].compass_course, 315.0);
    EXPECT_TRUE(adj[0].correctors.empty());
    const auto act = r.actualizations(cs[0].id);
    ASSERT_EQ(act.size(), 1u);
    EXPECT_EQ(act[0].adjustment_uid, adj[0].uid);
    EXPECT_EQ(act[0].m_dB, 0.8);
}

TEST_F(Migration, Version1DataSurvivesMigration) {
    const std::string p = db();
    fill_version1(p);
    {
        Record r(p, Record::Mode::read_write);
        EXPECT_EQ(r.schema_version(), record_schema_version);
        expect_version1_data(r);
        // And the migrated record takes new data, correctors included.
        const auto cid = r.compasses(r.vessels()[0].id)[0].id;
        Adjustment a = sample_adjustment(cid, "2027-03-01", 8, true);
        a.correctors.push_back({"Flinders bar", std::nullopt, "forward", "150 mm", ""});
        r.add_adjustment(a);
        ASSERT_EQ(r.latest_adjustment(cid)->correctors.size(), 1u);
        const json j = parse_json(r.export_json(), "export");
        EXPECT_EQ(j["vessels"][0]["compasses"][0]["adjustments"].size(), 2u);
    }
    RawDb raw(p);
    EXPECT_EQ(raw.text("PRAGMA quick_check"), "ok");
    EXPECT_EQ(raw.scalar("SELECT count(*) FROM observation"), 16);
    EXPECT_EQ(raw.scalar("SELECT observation_count FROM adjustment WHERE id = 1"), 8);
}

TEST_F(Migration, Version1RecordReadableReadOnly) {
    const std::string p = db();
    fill_version1(p);
    const std::string bytes = slurp(p);
    {
        const Record r(p, Record::Mode::read_only);
        EXPECT_EQ(r.schema_version(), 1);
        expect_version1_data(r);
        EXPECT_NO_THROW((void)r.export_json());
        StatusOptions o;
        o.today_days = days_from_iso_date("2026-04-01", "today");
        EXPECT_NO_THROW((void)record_status(r, r.vessels()[0].id, o));
    }
    EXPECT_TRUE(file_holds(p, bytes)) << "a read-only open must not migrate the file";
}

// ---- export → import → export --------------------------------------------------------------------------

class RoundTrip : public RecordTest {};

/// Two vessels, four compasses, adjustments with and without λ, with 5 observations (no standard errors),
/// correctors with and without a count, actualizations with and without m_dB, awkward doubles.
void fill_rich(Record& r) {
    Record::Transaction tx(r);
    Vessel v1;
    v1.name = "Example";
    v1.imo = "IMO 9074729";
    v1.call_sign = "SQXY";
    v1.note = "m/v Example\nbuilt 1995";
    const auto a = r.add_vessel(v1);
    Vessel v2;
    v2.name = "Nameless Tug";
    const auto b = r.add_vessel(v2);
    std::vector<std::int64_t> cs;
    for (const auto& [vid, name, role] : {std::tuple{a, "standard", CompassRole::standard},
                                          std::tuple{a, "steering", CompassRole::steering},
                                          std::tuple{a, "bridge wing", CompassRole::spare},
                                          std::tuple{b, "standard", CompassRole::standard}}) {
        Compass c;
        c.vessel_id = vid;
        c.name = name;
        c.role = role;
        c.make = "Cassens & Plath";
        c.serial = std::string("S/N ") + name;
        c.position = "monkey island";
        cs.push_back(r.add_compass(c));
    }
    // Compass 0: two full adjustments, λ in the first, none in the second; the second has only 5
    // observations (no standard errors, no σ) and correctors.
    Adjustment x = sample_adjustment(cs[0], "2025-06-01", 8, true, 11);
    x.A = 0.1 + 0.2;
    x.B = 1e-300;
    x.C = -0.0;
    x.D = 5e-324;
    x.E = -1.7976931348623157e308 / 1e10;
    x.H_nT = 17500.123456789012;
    x.observations[3].deviation = 1.0 / 3.0;
    x.observations[4].hk_ratio = std::nullopt;
    r.add_adjustment(x);
    Adjustment y = sample_adjustment(cs[0], "2026-11-28", 5, false, 12);
    y.latitude = std::nullopt, y.longitude = std::nullopt, y.H_nT = std::nullopt, y.Z_nT = std::nullopt;
    y.correctors = {{"B magnets", 2, "red forward", "tray 3", ""},
                    {"D spheres", std::nullopt, "port and starboard", "120 mm", "7 inch"},
                    {"Flinders bar", 0, "", "", "removed"}};
    r.add_adjustment(y);
    const auto adj = r.adjustments(cs[0]);
    r.add_actualization(sample_actualization(cs[0], adj[0].uid, "2025-12-01", true, 0.1 + 0.2, -1e-300, 0.61));
    r.add_actualization(sample_actualization(cs[0], adj[1].uid, "2027-01-15", false));
    Actualization z = sample_actualization(cs[0], adj[1].uid, "2027-06-15", true, 2.5, -0.1, 1.2);
    z.latitude = -33.9, z.longitude = 151.2;
    z.m_dC = std::nullopt;
    z.corrector_moves = "B magnets: one pair moved to tray 4";
    r.add_actualization(z);
    // Compass 1: one adjustment, no actualization. Compass 2: nothing. Compass 3 (the tug): one of each.
    r.add_adjustment(sample_adjustment(cs[1], "2026-02-02", 16, true, 13));
    const auto t = sample_adjustment(cs[3], "2024-05-05", 36, true, 14);
    r.add_adjustment(t);
    r.add_actualization(sample_actualization(cs[3], r.latest_adjustment(cs[3])->uid, "2025-05-05", true));
    tx.commit();
}

TEST_F(RoundTrip, ExportImportExportIsByteIdentical) {
    std::string e1;
    {
        Record r(db(), Record::Mode::read_write);
        fill_rich(r);
        e1 = r.export_json();
    }
    {
        Record empty(file("copy.db").string(), Record::Mode::read_write);
        EXPECT_EQ(empty.import_json(e1, "e1.json"), 2);
        EXPECT_EQ(empty.export_json(), e1);
    }
    // Doubles exact, nulls kept.
    const json j = parse_json(e1, "export");
    ASSERT_EQ(j["format"], "binnacle-record");
    ASSERT_EQ(j["vessels"].size(), 2u);
    EXPECT_EQ(j["vessels"][0]["imo"], "9074729");
    EXPECT_EQ(j["vessels"][1]["imo"], "");
    const json& c0 = j["vessels"][0]["compasses"][0];
    ASSERT_EQ(j["vessels"][0]["compasses"].size(), 3u);
    ASSERT_EQ(j["vessels"][1]["compasses"].size(), 1u);
    const json& x = c0["adjustments"][0];
    EXPECT_EQ(x["coefficients"]["A"].get<double>(), 0.1 + 0.2);
    EXPECT_NE(x["coefficients"]["A"].get<double>(), 0.3);
    EXPECT_EQ(x["coefficients"]["B"].get<double>(), 1e-300);
    EXPECT_EQ(x["coefficients"]["C"].get<double>(), 0.0);  // -0.0 or 0.0: SQLite keeps the value, not the sign
    EXPECT_EQ(x["coefficients"]["D"].get<double>(), 5e-324);
    EXPECT_EQ(x["coefficients"]["E"].get<double>(), -1.7976931348623157e308 / 1e10);
    EXPECT_EQ(x["H_nT"].get<double>(), 17500.123456789012);
    EXPECT_EQ(x["observations"][3]["deviation"].get<double>(), 1.0 / 3.0);
    EXPECT_TRUE(x["observations"][4]["hk_ratio"].is_null());
    EXPECT_EQ(x["lambda"].get<double>(), 0.922);
    const json& y = c0["adjustments"][1];
    EXPECT_TRUE(y["lambda"].is_null());
    EXPECT_TRUE(y["sigma"].is_null());
    for (const char* k : {"A", "B", "C", "D", "E"}) EXPECT_TRUE(y["std_errors"][k].is_null()) << k;
    EXPECT_EQ(y["observations"].size(), 5u);
    ASSERT_EQ(y["correctors"].size(), 3u);
    EXPECT_TRUE(y["correctors"][1]["count"].is_null());
    EXPECT_EQ(y["correctors"][2]["count"], 0);
    ASSERT_EQ(c0["actualizations"].size(), 3u);
    EXPECT_EQ(c0["actualizations"][0]["dB"].get<double>(), 0.1 + 0.2);
    EXPECT_EQ(c0["actualizations"][0]["dC"].get<double>(), -1e-300);
    EXPECT_TRUE(c0["actualizations"][1]["m_dB"].is_null());
    EXPECT_TRUE(c0["actualizations"][2]["m_dC"].is_null());
    EXPECT_EQ(c0["actualizations"][2]["m_dB"].get<double>(), 1.2);
    EXPECT_EQ(c0["actualizations"][0]["adjustment_uid"], x["uid"]);
    EXPECT_EQ(c0["actualizations"][1]["adjustment_uid"], y["uid"]);
    EXPECT_TRUE(j["vessels"][0]["compasses"][2]["adjustments"].empty());
    // The library reads back what it stored, exactly.
    const Record back(file("copy.db").string(), Record::Mode::read_only);
    const auto cs = back.compasses(back.find_vessel("9074729").id);
    const auto adj = back.adjustments(cs[0].id);
    ASSERT_EQ(adj.size(), 2u);
    EXPECT_EQ(adj[0].A, 0.1 + 0.2);
    EXPECT_EQ(adj[0].D, 5e-324);
    EXPECT_EQ(adj[0].observations[3].deviation, 1.0 / 3.0);
    EXPECT_FALSE(adj[1].se_A.has_value());
}

TEST_F(RoundTrip, OneVesselExport) {
    std::string one, all;
    std::int64_t tug = 0;
    {
        Record r(db(), Record::Mode::read_write);
        fill_rich(r);
        tug = r.find_vessel("Nameless Tug").id;
        one = r.export_json(tug);
        all = r.export_json();
        EXPECT_THROW((void)r.export_json(tug + 100), InputError);
    }
    const json j = parse_json(one, "one-vessel export");
    ASSERT_EQ(j["vessels"].size(), 1u);
    EXPECT_EQ(j["vessels"][0]["name"], "Nameless Tug");
    EXPECT_NE(one, all);
    Record copy(file("copy.db").string(), Record::Mode::read_write);
    EXPECT_EQ(copy.import_json(one, "one.json"), 1);
    EXPECT_EQ(copy.export_json(), one);
    // The rest can follow: the whole export now clashes with the tug only.
    EXPECT_THROW(copy.import_json(all, "all.json"), InputError);
    EXPECT_EQ(copy.export_json(), one);
}

TEST_F(RoundTrip, ImportRefusesDuplicatesAndKeepsTheRecord) {
    std::string e1;
    {
        Record r(db(), Record::Mode::read_write);
        fill_rich(r);
        e1 = r.export_json();
        EXPECT_THROW(r.import_json(e1, "e1.json"), InputError) << "the same vessels again";
        EXPECT_EQ(r.export_json(), e1);
    }
    // A file whose vessels are new but whose uids are already in the record.
    json j = json::parse(e1);
    j["vessels"][0]["name"] = "Renamed";
    j["vessels"][0]["imo"] = "9241061";
    j["vessels"][1]["name"] = "Renamed tug";
    Record r(db(), Record::Mode::read_write);
    try {
        r.import_json(j.dump(), "renamed.json");
        ADD_FAILURE() << "duplicate uids accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("renamed.json"), std::string::npos) << e.what();
    }
    EXPECT_EQ(r.export_json(), e1);
}

}  // namespace
}  // namespace binnacle::rectest
