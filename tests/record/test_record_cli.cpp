// The compass record through the binnacle CLI: the everyday flow, the record file's location, bad input
// that must leave the record exactly as it was, hostile strings.
#include <algorithm>
#include <functional>
#include <string>
#include <vector>

#include "record_test_util.hpp"

namespace binnacle::rectest {
namespace {

class CliRecord : public RecordTest {
protected:
    std::string swing() const { return (examples_dir() / "swing.csv").string(); }

    /// Example (IMO 9074729) with a standard compass, swung 2026-11-28 and actualized 2027-05-01; a tug
    /// without IMO with a compass never swung. Returns the export.
    std::string populate() const {
        bn_ok({"vessel", "add", "--name", "Example", "--imo", "9074729", "--call-sign", "SQXY", "--db", db()});
        bn_ok({"compass", "add", "--vessel", "9074729", "--role", "standard", "--make", "Cassens & Plath", "--db", db()});
        bn_ok({"swing", "record", swing(), "--vessel", "9074729", "--date", "2026-11-28", "--db", db()});
        bn_ok({"actualize", "--vessel", "9074729", "--course", "045", "--deviation", "2.9E", "--hk-ratio", "0.951",
               "--m-delta", "0.5", "--date", "2027-05-01", "--db", db()});
        bn_ok({"vessel", "add", "--name", "Tug", "--db", db()});
        bn_ok({"compass", "add", "--vessel", "Tug", "--db", db()});
        return cli_export(db());
    }

    /// A command refused with exit 2 (by our code: one "binnacle: " line; by the option parser: its
    /// message) that leaves the record's export exactly as `before`.
    void expect_refused_unchanged(const std::vector<std::string>& args0, const std::string& before,
                                  bool option_parser = false) const {
        std::vector<std::string> args = args0;
        args.insert(args.end(), {"--db", db()});
        std::string cmd;
        for (const auto& a : args0) cmd += " " + (a.size() > 60 ? a.substr(0, 60) + "..." : a);
        SCOPED_TRACE("binnacle" + cmd);
        if (option_parser) {
            const ProcResult r = bn(args);
            EXPECT_EQ(r.exit_code, 2) << r.describe();
            EXPECT_FALSE(r.err.empty()) << r.describe();
        } else {
            bn_bad(args);
        }
        EXPECT_EQ(api_export(db()), before) << "the record changed";
        RawDb raw(db());
        EXPECT_EQ(raw.text("PRAGMA quick_check"), "ok");
    }

    /// An export of a new vessel "Fresh" (IMO 9241061): a compass with one adjustment and one actualization.
    json fresh_export() const {
        const fs::path p = file("fresh.db");
        {
            Record r(p.string(), Record::Mode::read_write);
            Record::Transaction tx(r);
            Vessel v;
            v.name = "Fresh";
            v.imo = "9241061";
            const auto vid = r.add_vessel(v);
            Compass c;
            c.vessel_id = vid;
            c.name = "standard";
            const auto cid = r.add_compass(c);
            r.add_adjustment(sample_adjustment(cid, "2026-03-03", 8, true));
            r.add_actualization(sample_actualization(cid, r.latest_adjustment(cid)->uid, "2026-09-09", true));
            tx.commit();
        }
        json j = json::parse(api_export(p));
        fs::remove(p);
        fs::remove(file("fresh.db-wal"));
        fs::remove(file("fresh.db-shm"));
        return j;
    }
};

// ---- the everyday flow ----------------------------------------------------------------------------------

TEST_F(CliRecord, EverydayFlow) {
    const ProcResult va =
        bn_ok({"vessel", "add", "--name", "Example", "--imo", "IMO 9074729", "--call-sign", "SQXY", "--json", "--db", db()});
    const json v = parse_json(va.out, va.describe());
    EXPECT_EQ(v["id"], 1);
    EXPECT_EQ(v["imo"], "9074729");
    EXPECT_EQ(v["call_sign"], "SQXY");
    const ProcResult vl = bn_ok({"vessel", "list", "--db", db()});
    EXPECT_NE(vl.out.find("Example"), std::string::npos) << vl.out;
    EXPECT_NE(vl.out.find("IMO 9074729"), std::string::npos) << vl.out;

    bn_ok({"compass", "add", "--vessel", "9074729", "--role", "standard", "--make", "Cassens & Plath", "--position",
           "monkey island", "--db", db()});
    const ProcResult cl = bn_ok({"compass", "list", "--vessel", "Example", "--json", "--db", db()});
    const json cs = parse_json(cl.out, cl.describe());
    ASSERT_EQ(cs.size(), 1u);
    EXPECT_EQ(cs[0]["name"], "standard");
    EXPECT_EQ(cs[0]["position"], "monkey island");

    // The swing: stored with the coefficients `binnacle analyze` finds.
    const ProcResult sw = bn_ok({"swing", "record", swing(), "--vessel", "9074729", "--date", "2026-11-28", "--place",
                                 "Szczecin", "--adjuster", "J. Kowalski", "--corrector", "B magnets;2;red forward;tray 3",
                                 "--json", "--db", db()});
    const json sj = parse_json(sw.out, sw.describe());
    const ProcResult an = bn_ok({"analyze", swing(), "--json"});
    const json aj = parse_json(an.out, an.describe());
    for (const char* k : {"A", "B", "C", "D", "E"}) EXPECT_EQ(sj["coefficients"][k], aj["coefficients"][k]) << k;
    const json e1 = parse_json(cli_export(db()), "export");
    const json& adj = e1["vessels"][0]["compasses"][0]["adjustments"][0];
    EXPECT_EQ(adj["observations"].size(), 8u);
    EXPECT_EQ(adj["place"], "Szczecin");
    EXPECT_EQ(adj["correctors"][0]["kind"], "B magnets");
    EXPECT_EQ(adj["correctors"][0]["count"], 2);
    EXPECT_EQ(adj["coefficients"]["B"], aj["coefficients"]["B"]);
    EXPECT_EQ(adj["lambda"], aj["lambda"]);
    EXPECT_EQ(adj["lambda_std_error"], aj["lambda_std_error"]);
    EXPECT_EQ(adj["source"], swing());

    // actualize --dry-run computes and stores nothing; without it, it stores.
    const std::vector<std::string> act = {"actualize", "--vessel", "9074729", "--course", "045", "--deviation", "2.9E",
                                          "--hk-ratio", "0.951", "--m-delta", "0.5", "--m-hk", "0.01", "--m-h", "0.01",
                                          "--m-lambda", "0.01", "--date", "2027-05-01", "--observer", "2/O", "--json",
                                          "--db", db()};
    const std::string before_dry = cli_export(db());
    std::vector<std::string> dry = act;
    dry.push_back("--dry-run");
    const ProcResult d = bn_ok(dry);
    const json dj = parse_json(d.out, d.describe());
    EXPECT_FALSE(dj.contains("actualization_id")) << d.out;
    EXPECT_EQ(dj["table"]["B"], aj["coefficients"]["B"]) << "the table read from the record";
    EXPECT_EQ(cli_export(db()), before_dry) << "--dry-run stored something";
    const ProcResult a = bn_ok(act);
    const json ajs = parse_json(a.out, a.describe());
    EXPECT_EQ(ajs["actualization_id"], 1);
    EXPECT_EQ(ajs["B"], dj["B"]);
    const json e2 = parse_json(cli_export(db()), "export");
    const json& t = e2["vessels"][0]["compasses"][0]["actualizations"];
    ASSERT_EQ(t.size(), 1u);
    EXPECT_EQ(t[0]["adjustment_uid"], adj["uid"]);
    EXPECT_EQ(t[0]["B"], ajs["B"]);
    EXPECT_EQ(t[0]["dC"], ajs["dC"]);
    EXPECT_EQ(t[0]["m_dB"], ajs["m_dB"]);
    EXPECT_EQ(t[0]["observer"], "2/O");
    EXPECT_EQ(t[0]["date"], "2027-05-01");

    // History, text and JSON: both events, in date order.
    const ProcResult h = bn_ok({"history", "--vessel", "9074729", "--db", db()});
    const auto p_adj = h.out.find("2026-11-28  full adjustment"), p_act = h.out.find("2027-05-01  actualization");
    ASSERT_NE(p_adj, std::string::npos) << h.out;
    ASSERT_NE(p_act, std::string::npos) << h.out;
    EXPECT_LT(p_adj, p_act) << h.out;
    EXPECT_NE(h.out.find("8 observations"), std::string::npos) << h.out;
    const ProcResult hj = bn_ok({"history", "--vessel", "Example", "--compass", "standard", "--json", "--db", db()});
    const json hjs = parse_json(hj.out, hj.describe());
    const json& ev = hjs["compasses"][0]["history"];
    ASSERT_EQ(ev.size(), 2u) << hj.out;
    EXPECT_EQ(ev[0]["type"], "adjustment");
    EXPECT_EQ(ev[0]["date"], "2026-11-28");
    EXPECT_EQ(ev[0]["observations"], 8);
    EXPECT_EQ(ev[1]["type"], "actualization");
    EXPECT_EQ(ev[1]["date"], "2027-05-01");
    EXPECT_EQ(ev[1]["adjustment_uid"], ev[0]["uid"]);

    // Status.
    const ProcResult s = bn_ok({"status", "--vessel", "9074729", "--date", "2027-06-01", "--json", "--db", db()});
    const json sjs = parse_json(s.out, s.describe());
    ASSERT_EQ(sjs["compasses"].size(), 1u);
    EXPECT_EQ(sjs["compasses"][0]["state"], "prolonged");
    EXPECT_EQ(sjs["compasses"][0]["valid_until"], "2028-04-30");  // 2027-05-01 + 365 days
    EXPECT_EQ(sjs["compasses"][0]["last_actualization"], "2027-05-01");
    const ProcResult st = bn_ok({"status", "--vessel", "9074729", "--date", "2029-01-01", "--db", db()});
    EXPECT_NE(st.out.find("full adjustment due"), std::string::npos) << st.out;

    const ProcResult show = bn_ok({"vessel", "show", "9074729", "--json", "--db", db()});
    EXPECT_EQ(parse_json(show.out, show.describe())["compasses"].size(), 1u);
}

TEST_F(CliRecord, HistoryInDateOrderAcrossAdjustments) {
    bn_ok({"vessel", "add", "--name", "Order", "--db", db()});
    bn_ok({"compass", "add", "--vessel", "Order", "--db", db()});
    const std::vector<std::string> act{"actualize", "--vessel", "Order", "--course", "045", "--deviation", "2.9E",
                                       "--hk-ratio", "0.951", "--db", db(), "--date"};
    bn_ok({"swing", "record", swing(), "--vessel", "Order", "--date", "2026-11-28", "--db", db()});
    auto a1 = act;
    a1.push_back("2027-01-15");
    bn_ok(a1);
    bn_ok({"swing", "record", swing(), "--vessel", "Order", "--date", "2027-06-01", "--db", db()});
    auto a2 = act;
    a2.push_back("2027-06-01");
    bn_ok(a2);
    // An older swing entered late comes first in the history, and is not "the latest".
    bn_ok({"swing", "record", swing(), "--vessel", "Order", "--date", "2025-05-05", "--db", db()});
    const ProcResult h = bn_ok({"history", "--vessel", "Order", "--json", "--db", db()});
    const json ev = parse_json(h.out, h.describe())["compasses"][0]["history"];
    ASSERT_EQ(ev.size(), 5u);
    const std::vector<std::pair<std::string, std::string>> want = {{"adjustment", "2025-05-05"},
                                                                   {"adjustment", "2026-11-28"},
                                                                   {"actualization", "2027-01-15"},
                                                                   {"adjustment", "2027-06-01"},
                                                                   {"actualization", "2027-06-01"}};
    for (std::size_t i = 0; i < want.size(); ++i) {
        EXPECT_EQ(ev[i]["type"], want[i].first) << i;
        EXPECT_EQ(ev[i]["date"], want[i].second) << i;
    }
    EXPECT_EQ(ev[2]["adjustment_uid"], ev[1]["uid"]);
    EXPECT_EQ(ev[4]["adjustment_uid"], ev[3]["uid"]);
    const ProcResult s = bn_ok({"status", "--vessel", "Order", "--date", "2027-07-01", "--json", "--db", db()});
    const json sj = parse_json(s.out, s.describe());
    EXPECT_EQ(sj["compasses"][0]["last_adjustment"], "2027-06-01");
    EXPECT_EQ(sj["compasses"][0]["state"], "prolonged");
}

TEST_F(CliRecord, SwingRecordKeepsTheCorrectorsFile) {
    // A corrector file of our own (every value unlike examples/correctors.json), recorded with the swing:
    // the export gives back, corrector by corrector, what the file says; a swing recorded without it has
    // only its --corrector.
    spit(file("after.json"), R"({
      "note": "after the adjustment",
      "b_magnets": {"count": 3, "depth_m": 0.41, "red_ends": "aft"},
      "c_magnets": {"count": 2, "depth_m": 0.27, "red_ends": "starboard"},
      "spheres": {"placement": "fore_and_aft", "radius_m": 0.0508, "distance_m": 0.29},
      "bar": {"side": "aft", "length_m": 0.2},
      "heeling_magnet": {"count": 0, "depth_m": 0.5, "red_ends": "down"}
    })");
    bn_ok({"vessel", "add", "--name", "Example", "--imo", "9074729", "--db", db()});
    bn_ok({"compass", "add", "--vessel", "9074729", "--role", "standard", "--db", db()});
    bn_ok({"swing", "record", swing(), "--vessel", "9074729", "--date", "2026-11-28", "--correctors-file",
           file("after.json").string(), "--corrector", "heeling magnet;1;red up;bucket 2", "--db", db()});
    bn_ok({"swing", "record", swing(), "--vessel", "9074729", "--date", "2027-11-20", "--corrector",
           "heeling magnet;1;red up;bucket 2", "--db", db()});
    bn_ok({"swing", "record", swing(), "--vessel", "9074729", "--date", "2028-11-20", "--correctors-file",
           (examples_dir() / "correctors.json").string(), "--db", db()});

    const json e = parse_json(cli_export(db()), "export");
    const json& adjs = e["vessels"][0]["compasses"][0]["adjustments"];
    ASSERT_EQ(adjs.size(), 3u) << e.dump(1);
    auto summary = [](const json& correctors) {
        std::vector<std::string> v;
        for (const json& c : correctors)
            v.push_back(c.value("kind", "?") + " | " + (c["count"].is_number() ? c["count"].dump() : "-") + " | " +
                        c.value("side", "?") + " | " + c.value("position", "?"));
        return v;
    };
    const std::vector<std::string> from_file = {
        "B magnets | 3 | red aft | depth 41.0 cm",
        "C magnets | 2 | red starboard | depth 27.0 cm",
        "D spheres | 2 | fore-and-aft | radius 5.08 cm at 29.0 cm",
        "Flinders bar | - | aft | length 0.200 m (7.9 in)",
        "heeling magnet | 0 |  | empty",
    };
    const std::string by_option = "heeling magnet | 1 | red up | bucket 2";
    std::vector<std::string> both = from_file;
    both.push_back(by_option);
    for (const json& a : adjs) {
        SCOPED_TRACE(a.value("date", "?"));
        if (a["date"] == "2026-11-28") EXPECT_EQ(summary(a["correctors"]), both) << "the file's, then --corrector";
        else if (a["date"] == "2027-11-20") EXPECT_EQ(summary(a["correctors"]), std::vector<std::string>{by_option});
        else
            // examples/correctors.json: 2 B magnets red forward at 0.38 m, 1 C red port at 0.33 m, spheres
            // athwartship radius 0.0635 m at 0.33 m, the bar forward 0.15 m, 1 heeling magnet red up at 0.45 m.
            EXPECT_EQ(summary(a["correctors"]),
                      (std::vector<std::string>{"B magnets | 2 | red forward | depth 38.0 cm",
                                                "C magnets | 1 | red port | depth 33.0 cm",
                                                "D spheres | 2 | athwartship | radius 6.35 cm at 33.0 cm",
                                                "Flinders bar | - | forward | length 0.150 m (5.9 in)",
                                                "heeling magnet | 1 | red up | depth 45.0 cm"}));
    }

    // A corrector file that is not one is refused and stores nothing.
    spit(file("bad.json"), R"({"b_magnets": {"count": 3, "depth_m": 0.41, "red_ends": "sideways"}})");
    const std::string before = cli_export(db());
    bn_bad({"swing", "record", swing(), "--vessel", "9074729", "--date", "2029-01-01", "--correctors-file",
            file("bad.json").string(), "--db", db()});
    EXPECT_EQ(cli_export(db()), before);
}

TEST_F(CliRecord, RecordFileFromOptionEnvironmentAndDefault) {
    const std::string env_db = file("env.db").string();
    bn_ok({"vessel", "add", "--name", "From env"}, {{"BINNACLE_DB", env_db}});
    ASSERT_TRUE(fs::exists(env_db));
    const ProcResult l = bn_ok({"vessel", "list", "--json"}, {{"BINNACLE_DB", env_db}});
    EXPECT_EQ(parse_json(l.out, l.describe())[0]["name"], "From env");
    // --db wins over BINNACLE_DB.
    bn_ok({"vessel", "add", "--name", "From option", "--db", db()}, {{"BINNACLE_DB", env_db}});
    EXPECT_EQ(Record(env_db, Record::Mode::read_only).vessels().size(), 1u);
    EXPECT_EQ(Record(db(), Record::Mode::read_only).vessels().size(), 1u);
    // BINNACLE_DB wins over XDG_DATA_HOME, which wins over HOME (the test directory here).
    const fs::path xdg = file("xdg");
    bn_ok({"vessel", "add", "--name", "From XDG"}, {{"XDG_DATA_HOME", xdg.string()}});
    EXPECT_TRUE(fs::exists(xdg / "binnacle" / "binnacle.db"));
    bn_ok({"vessel", "add", "--name", "From HOME"});
    EXPECT_TRUE(fs::exists(file(".local") / "share" / "binnacle" / "binnacle.db"));
    bn_ok({"vessel", "add", "--name", "Env again"}, {{"BINNACLE_DB", env_db}, {"XDG_DATA_HOME", xdg.string()}});
    EXPECT_EQ(Record(env_db, Record::Mode::read_only).vessels().size(), 2u);
    EXPECT_EQ(Record((xdg / "binnacle" / "binnacle.db").string(), Record::Mode::read_only).vessels().size(), 1u);
}

// ---- bad input leaves the record as it was ---------------------------------------------------------------

TEST_F(CliRecord, BadVesselAndCompassCommandsChangeNothing) {
    const std::string before = populate();
    for (const char* imo : {"9074728", "907472", "90747290", "abcdefg", "IMO 9074728", "9074729", "IMO 9074729"})
        expect_refused_unchanged({"vessel", "add", "--name", "Another", "--imo", imo}, before);
    expect_refused_unchanged({"vessel", "add", "--name", "Tug"}, before);  // same name, no IMO
    expect_refused_unchanged({"vessel", "add", "--name", ""}, before);
    expect_refused_unchanged({"vessel", "add", "--name", "Long call sign", "--call-sign", std::string(21, 'X')}, before);
    expect_refused_unchanged({"vessel", "add", "--name", std::string(201, 'n')}, before);
    expect_refused_unchanged({"vessel", "show", "Nobody"}, before);
    expect_refused_unchanged({"compass", "add", "--vessel", "Nobody"}, before);
    expect_refused_unchanged({"compass", "add", "--vessel", "9074729", "--name", "standard"}, before);
    expect_refused_unchanged({"compass", "add", "--vessel", "9074729"}, before);  // named after its role: standard
    expect_refused_unchanged({"compass", "add", "--vessel", "#99", "--name", "x"}, before);
    expect_refused_unchanged({"compass", "add", "--vessel", "Tug", "--name", "x", "--role", "captain"}, before, true);
    expect_refused_unchanged({"compass", "list", "--vessel", "Nobody"}, before);
    EXPECT_EQ(cli_export(db()), before);
}

TEST_F(CliRecord, BadSwingsChangeNothing) {
    const std::string before = populate();
    spit(file("text.csv"), "compass_course,deviation\n000,1E\n045,abc\n090,1E\n");
    spit(file("one_heading.csv"), "compass_course,deviation\n000,1E\n000,1.1E\n000,0.9E\n000,1E\n000,1E\n000,1E\n");
    spit(file("half_circle.csv"), "compass_course,deviation\n000,1E\n030,1E\n060,1E\n090,1E\n120,1E\n150,1E\n");
    spit(file("empty.csv"), "");
    spit(file("header_only.csv"), "compass_course,deviation\n");
    spit(file("nan.csv"), "compass_course,deviation\n000,nan\n045,1\n090,1\n135,1\n180,1\n225,1\n270,1\n315,1\n");
    spit(file("binary.csv"), std::string("\x00\x01\x02\xff\xfe", 5));
    for (const char* f : {"text.csv", "one_heading.csv", "half_circle.csv", "empty.csv", "header_only.csv", "nan.csv",
                          "binary.csv", "missing.csv"})
        expect_refused_unchanged({"swing", "record", file(f).string(), "--vessel", "9074729"}, before);
    expect_refused_unchanged({"swing", "record", swing(), "--vessel", "Nobody"}, before);
    expect_refused_unchanged({"swing", "record", swing(), "--vessel", "9074729", "--compass", "nope"}, before);
    expect_refused_unchanged({"swing", "record", swing(), "--vessel", "9074729", "--date", "2026-02-30"}, before);
    expect_refused_unchanged({"swing", "record", swing(), "--vessel", "9074729", "--date", "yesterday"}, before);
    expect_refused_unchanged({"swing", "record", swing(), "--vessel", "9074729", "--corrector", ";2;x"}, before);
    expect_refused_unchanged({"swing", "record", swing(), "--vessel", "9074729", "--corrector", "B;many"}, before);
    expect_refused_unchanged({"swing", "record", swing(), "--vessel", "9074729", "--place", std::string(201, 'p')}, before);
    expect_refused_unchanged({"swing", "record", swing(), "--vessel", "9074729", "--lat", "91"}, before, true);
    expect_refused_unchanged({"swing", "record", swing(), "--vessel", "9074729", "--h-nt", "-5"}, before, true);
    EXPECT_EQ(cli_export(db()), before);
}

TEST_F(CliRecord, BadActualizationsChangeNothing) {
    const std::string before = populate();
    const std::vector<std::string> base{"actualize", "--vessel", "9074729", "--course", "045", "--deviation", "2.9E",
                                        "--date", "2027-06-01"};
    auto with = [&](std::vector<std::string> extra) {
        std::vector<std::string> a = base;
        a.insert(a.end(), extra.begin(), extra.end());
        return a;
    };
    for (const char* hk : {"-1", "0", "nan", "1e9", "inf"})
        expect_refused_unchanged(with({"--hk-ratio", hk}), before);
    expect_refused_unchanged(with({"--hk-ratio", "abc"}), before, true);
    expect_refused_unchanged(with({}), before);  // no directive force at all
    expect_refused_unchanged(with({"--hk-ratio", "0.95", "--date", "2026-01-01"}), before);  // before the swing
    expect_refused_unchanged(with({"--hk-ratio", "0.95", "--compass", "nope"}), before);
    expect_refused_unchanged(with({"--hk-ratio", "0.95", "--coefficients", "0.3,1,-1.1,1.3,0.35"}), before);
    expect_refused_unchanged(with({"--hk-ratio", "0.95", "--observer", std::string(201, 'o')}), before);
    expect_refused_unchanged({"actualize", "--vessel", "Tug", "--course", "045", "--deviation", "2.9E", "--hk-ratio",
                              "0.95"},
                             before);  // a compass without a full adjustment
    expect_refused_unchanged({"actualize", "--vessel", "Nobody", "--course", "045", "--deviation", "2.9E", "--hk-ratio",
                              "0.95"},
                             before);
    expect_refused_unchanged({"actualize", "--vessel", "9074729", "--course", "045", "--deviation", "2.9X",
                              "--hk-ratio", "0.95"},
                             before);
    EXPECT_EQ(cli_export(db()), before);
}

TEST_F(CliRecord, BadImportsChangeNothing) {
    const std::string before = populate();
    const json fresh = fresh_export();
    // The fresh file itself is fine (checked at the end, after all the refusals).
    auto imp = [&](const std::string& name, const std::string& text) {
        spit(file(name), text);
        SCOPED_TRACE(name);
        expect_refused_unchanged({"import", file(name).string()}, before);
    };
    auto mutate = [&](const std::string& name, const std::function<void(json&)>& f) {
        json j = fresh;
        f(j);
        imp(name, j.dump(1));
    };
    imp("invalid.json", "{\"format\": \"binnacle-record\", \"format_version\": 1, \"vessels\": [");
    imp("empty.json", "");
    imp("not_json.json", "vessel,imo\nExample,9074729\n");
    imp("array.json", "[]");
    auto replace_value = [&](const std::string& key, const std::string& raw) {
        std::string s = fresh.dump();  // compact: "key":value,
        const auto at = s.find("\"" + key + "\":") + key.size() + 3;
        return s.replace(at, s.find_first_of(",}", at) - at, raw);
    };
    imp("nan_literal.json", replace_value("B", "NaN"));
    imp("infinity_literal.json", replace_value("B", "Infinity"));
    // 1e999 overflows a double: refused as not finite (or as invalid JSON).
    imp("overflow.json", replace_value("A", "1e999"));
    imp("negative_overflow.json", replace_value("M", "-1e400"));
    mutate("wrong_format.json", [](json& j) { j["format"] = "binnacle-table"; });
    mutate("format_version.json", [](json& j) { j["format_version"] = 2; });
    mutate("format_version_text.json", [](json& j) { j["format_version"] = "1"; });
    mutate("unknown_top.json", [](json& j) { j["extra"] = true; });
    mutate("unknown_vessel.json", [](json& j) { j["vessels"][0]["flag"] = "PL"; });
    mutate("unknown_adjustment.json", [](json& j) { j["vessels"][0]["compasses"][0]["adjustments"][0]["F"] = 1.0; });
    mutate("unknown_coefficient.json",
           [](json& j) { j["vessels"][0]["compasses"][0]["adjustments"][0]["coefficients"]["F"] = 1.0; });
    mutate("missing_vessels.json", [](json& j) { j.erase("vessels"); });
    mutate("missing_format.json", [](json& j) { j.erase("format"); });
    mutate("missing_name.json", [](json& j) { j["vessels"][0].erase("name"); });
    mutate("missing_compasses.json", [](json& j) { j["vessels"][0].erase("compasses"); });
    mutate("missing_coefficients.json",
           [](json& j) { j["vessels"][0]["compasses"][0]["adjustments"][0].erase("coefficients"); });
    mutate("missing_deviation.json", [](json& j) {
        j["vessels"][0]["compasses"][0]["adjustments"][0]["observations"][3].erase("deviation");
    });
    mutate("missing_adjustment_uid.json",
           [](json& j) { j["vessels"][0]["compasses"][0]["actualizations"][0].erase("adjustment_uid"); });
    mutate("no_observations.json",
           [](json& j) { j["vessels"][0]["compasses"][0]["adjustments"][0]["observations"] = json::array(); });
    mutate("string_number.json",
           [](json& j) { j["vessels"][0]["compasses"][0]["adjustments"][0]["coefficients"]["B"] = "1.02"; });
    mutate("nan_string.json",
           [](json& j) { j["vessels"][0]["compasses"][0]["adjustments"][0]["coefficients"]["B"] = "NaN"; });
    mutate("null_number.json", [](json& j) { j["vessels"][0]["compasses"][0]["adjustments"][0]["M"] = nullptr; });
    mutate("bool_number.json", [](json& j) { j["vessels"][0]["compasses"][0]["actualizations"][0]["dB"] = true; });
    mutate("number_name.json", [](json& j) { j["vessels"][0]["name"] = 42; });
    mutate("bad_role.json", [](json& j) { j["vessels"][0]["compasses"][0]["role"] = "captain"; });
    mutate("bad_date.json", [](json& j) { j["vessels"][0]["compasses"][0]["adjustments"][0]["date"] = "2026-02-30"; });
    mutate("bad_uid.json", [](json& j) { j["vessels"][0]["compasses"][0]["adjustments"][0]["uid"] = "XYZ"; });
    mutate("bad_imo.json", [](json& j) { j["vessels"][0]["imo"] = "9241062"; });
    mutate("float_count.json", [](json& j) {
        j["vessels"][0]["compasses"][0]["adjustments"][0]["correctors"] =
            json::array({{{"kind", "B magnets"}, {"count", 1.5}}});
    });
    mutate("negative_count.json", [](json& j) {
        j["vessels"][0]["compasses"][0]["adjustments"][0]["correctors"] =
            json::array({{{"kind", "B magnets"}, {"count", -1}}});
    });
    // A vessel already in the record: the record's own export, and a file that holds a new vessel and then
    // an existing one (nothing of it may be imported).
    imp("same_export.json", before);
    mutate("dup_imo.json", [](json& j) { j["vessels"][0]["imo"] = "9074729"; });
    mutate("dup_imo_spelling.json", [](json& j) { j["vessels"][0]["imo"] = "IMO 9074729"; });
    mutate("dup_name.json", [](json& j) {
        j["vessels"][0]["name"] = "Tug";
        j["vessels"][0]["imo"] = "";
    });
    mutate("new_then_existing.json", [&](json& j) { j["vessels"].push_back(json::parse(before)["vessels"][1]); });
    mutate("twice_in_file.json", [](json& j) {
        json v = j["vessels"][0];
        j["vessels"].push_back(v);
    });
    mutate("dup_uid.json", [](json& j) {
        auto& adj = j["vessels"][0]["compasses"][0]["adjustments"];
        json second = adj[0];
        second["date"] = "2026-04-04";
        adj.push_back(second);
    });
    mutate("dup_uid_across_kinds.json", [](json& j) {
        auto& c = j["vessels"][0]["compasses"][0];
        c["actualizations"][0]["uid"] = c["adjustments"][0]["uid"];
    });
    mutate("uid_in_record.json", [&](json& j) {
        j["vessels"][0]["compasses"][0]["adjustments"][0]["uid"] =
            json::parse(before)["vessels"][0]["compasses"][0]["adjustments"][0]["uid"];
        j["vessels"][0]["compasses"][0]["actualizations"][0]["adjustment_uid"] =
            j["vessels"][0]["compasses"][0]["adjustments"][0]["uid"];
    });
    mutate("missing_adjustment.json", [](json& j) {
        j["vessels"][0]["compasses"][0]["actualizations"][0]["adjustment_uid"] = std::string(32, '0');
    });
    mutate("other_compass_adjustment.json", [](json& j) {
        json c = j["vessels"][0]["compasses"][0];
        c["name"] = "steering";
        c["adjustments"] = json::array();
        c["actualizations"][0]["uid"] = std::string(32, 'a');
        j["vessels"][0]["compasses"].push_back(c);
    });
    mutate("actualization_before_adjustment.json",
           [](json& j) { j["vessels"][0]["compasses"][0]["actualizations"][0]["date"] = "2026-01-01"; });
    mutate("dup_compass.json", [](json& j) {
        json c = j["vessels"][0]["compasses"][0];
        c["adjustments"] = json::array();
        c["actualizations"] = json::array();
        j["vessels"][0]["compasses"].push_back(c);
    });
    EXPECT_EQ(cli_export(db()), before);

    // And the good file goes in, once.
    spit(file("fresh.json"), fresh.dump(2));
    bn_ok({"import", file("fresh.json").string(), "--db", db()});
    const json after = parse_json(cli_export(db()), "export");
    ASSERT_EQ(after["vessels"].size(), 3u);
    EXPECT_EQ(after["vessels"][2], fresh["vessels"][0]);
    bn_bad({"import", file("fresh.json").string(), "--db", db()});
}

// ---- hostile strings -----------------------------------------------------------------------------------------

const std::vector<std::string> kHostileGood = {
    "O'Brien's \"Quoted\" ship",
    "'; DROP TABLE vessel; --",
    "Robert'); DROP TABLE compass;--",
    "back\\slash\\\\ and \\n",
    "\xF0\x9F\xA7\xAD Kompas \xE2\x9A\x93 \xC5\xBB\xC3\xB3\xC5\x82\xC4\x87 \xE6\x97\xA5\xE6\x9C\xAC\xE4\xB8\xB8",
    "%s %n {} ${HOME} `id` $(id) | & ; > <",
    "  spaces around  ",
};

TEST_F(CliRecord, HostileStringsStoredUnchanged) {
    int k = 0;
    for (const std::string& s : kHostileGood) {
        SCOPED_TRACE(s);
        ++k;
        const ProcResult v = bn_ok({"vessel", "add", "--name", s, "--note", s + "\n" + s, "--json", "--db", db()});
        EXPECT_EQ(parse_json(v.out, v.describe())["name"], s);
        const ProcResult sh = bn_ok({"vessel", "show", s, "--json", "--db", db()});
        const json sj = parse_json(sh.out, sh.describe());
        EXPECT_EQ(sj["name"], s);
        EXPECT_EQ(sj["note"], s + "\n" + s);
        bn_ok({"compass", "add", "--vessel", s, "--name", s, "--make", s, "--serial", s, "--position", s, "--db", db()});
        bn_ok({"swing", "record", swing(), "--vessel", s, "--compass", s, "--date", "2026-11-28", "--place", s,
               "--adjuster", s, "--note", s, "--correctors-text", s, "--source", s, "--db", db()});
        bn_ok({"actualize", "--vessel", s, "--compass", s, "--course", "045", "--deviation", "2.9E", "--hk-ratio",
               "0.951", "--date", "2027-01-01", "--observer", s, "--deviation-source", s, "--corrector-moves", s,
               "--note", s, "--db", db()});
        const ProcResult cl = bn_ok({"compass", "list", "--vessel", s, "--json", "--db", db()});
        const json cj = parse_json(cl.out, cl.describe());
        ASSERT_EQ(cj.size(), 1u);
        EXPECT_EQ(cj[0]["name"], s);
        EXPECT_EQ(cj[0]["make"], s);
        const ProcResult h = bn_ok({"history", "--vessel", s, "--compass", s, "--json", "--db", db()});
        const json hj = parse_json(h.out, h.describe());
        EXPECT_EQ(hj["compasses"][0]["history"][0]["place"], s);
        EXPECT_EQ(hj["compasses"][0]["history"][0]["adjuster"], s);
        EXPECT_EQ(hj["compasses"][0]["history"][1]["observer"], s);
        const ProcResult t = bn_ok({"history", "--vessel", s, "--db", db()});
        EXPECT_NE(t.out.find(s), std::string::npos) << t.out;
    }
    const std::string e1 = cli_export(db());
    const json j = parse_json(e1, "export");
    ASSERT_EQ(j["vessels"].size(), kHostileGood.size());
    for (std::size_t i = 0; i < kHostileGood.size(); ++i) {
        const json& v = j["vessels"][i];
        EXPECT_EQ(v["name"], kHostileGood[i]);
        EXPECT_EQ(v["compasses"][0]["serial"], kHostileGood[i]);
        EXPECT_EQ(v["compasses"][0]["adjustments"][0]["note"], kHostileGood[i]);
        EXPECT_EQ(v["compasses"][0]["adjustments"][0]["observations"][0]["source"], kHostileGood[i]);
        EXPECT_EQ(v["compasses"][0]["actualizations"][0]["corrector_moves"], kHostileGood[i]);
    }
    // export → import → export, through files.
    spit(file("e1.json"), e1);
    const std::string copy = file("copy.db").string();
    bn_ok({"import", file("e1.json").string(), "--db", copy});
    EXPECT_EQ(cli_export(copy), e1);
    bn_ok({"export", "-o", file("e2.json").string(), "--db", copy});
    EXPECT_EQ(slurp(file("e2.json")), e1);
    // One vessel by its hostile name.
    const ProcResult one = bn_ok({"export", "--vessel", kHostileGood[1], "--db", db()});
    const json oj = parse_json(one.out, one.describe());
    ASSERT_EQ(oj["vessels"].size(), 1u);
    EXPECT_EQ(oj["vessels"][0]["name"], kHostileGood[1]);
    RawDb raw(db());
    for (const char* table : {"vessel", "compass", "adjustment", "observation", "actualization", "corrector"})
        EXPECT_TRUE(raw.has_table(table)) << table;
}

TEST_F(CliRecord, HostileStringsRefusedOnTheCommandLine) {
    const std::string before = populate();
    const std::vector<std::pair<std::string, std::string>> bad = {
        {"SOH", "a\x01z"},
        {"ESC sequence", "red \x1b[31m"},
        {"DEL", "a\x7f"},
        {"CR", "a\rb"},
        {"newline in a name", "two\nlines"},
        {"overlong '/'", "a\xC0\xAF"},
        {"overlong 3-byte", "\xE0\x80\xAF"},
        {"lone continuation", "a\x80z"},
        {"truncated sequence", "abc\xE2\x82"},
        {"truncated 4-byte", "\xF0\x9F\x98"},
        {"encoded surrogate", "\xED\xA0\x80"},
        {"above U+10FFFF", "\xF4\x90\x80\x80"},
        {"byte FF", "\xFF"},
        {"Latin-1", "Gda\xF1sk"},
        {"100 kB", std::string(100000, 'n')},
    };
    // Each string as a vessel name, and in one more place, taking the places in turn (every place gets
    // several of the strings).
    std::size_t turn = 0;
    for (const auto& [what, s] : bad) {
        SCOPED_TRACE(what);
        expect_refused_unchanged({"vessel", "add", "--name", s}, before);
        const bool name_only = what == "newline in a name" || what == "100 kB";
        switch (turn++ % (name_only ? 1 : 5)) {
            case 0:
                expect_refused_unchanged({"compass", "add", "--vessel", "Tug", "--name", s}, before);
                break;
            case 1:
                expect_refused_unchanged({"vessel", "add", "--name", "Noted", "--note", s}, before);
                break;
            case 2:
                expect_refused_unchanged({"compass", "add", "--vessel", "Tug", "--name", "x", "--make", s}, before);
                break;
            case 3:
                expect_refused_unchanged({"swing", "record", swing(), "--vessel", "9074729", "--place", s}, before);
                break;
            default:
                expect_refused_unchanged({"actualize", "--vessel", "9074729", "--course", "045", "--deviation", "2.9E",
                                          "--hk-ratio", "0.95", "--date", "2027-06-01", "--observer", s},
                                         before);
        }
    }
    // A note of more than 64 KiB.
    expect_refused_unchanged({"vessel", "add", "--name", "Big note", "--note", std::string(70000, 'n')}, before);
    EXPECT_EQ(cli_export(db()), before);
}

// ---- names that lie (issue 15, item 8) ----------------------------------------------------------------------

TEST_F(CliRecord, BidiControlRefusedNamingTheFieldAndShowingItEscaped) {
    const std::string before = populate();
    const ProcResult r = bn({"vessel", "add", "--name", "Exa\xE2\x80\xAEmple", "--db", db()});
    EXPECT_EQ(r.exit_code, 2) << r.describe();
    EXPECT_TRUE(r.out.empty()) << r.describe();
    EXPECT_EQ(r.err, "binnacle: field 'name': contains a bidirectional control (\\u202e) at byte 4: it would show "
                     "the text in another order than the one stored\n");
    EXPECT_EQ(cli_export(db()), before);
    expect_refused_unchanged({"compass", "add", "--vessel", "Tug", "--name", "wing \xE2\x81\xA6x"}, before);
    expect_refused_unchanged({"swing", "record", swing(), "--vessel", "9074729", "--adjuster", "\xE2\x80\x8FJ. K."}, before);
    // And in an import.
    json j = fresh_export();
    j["vessels"][0]["compasses"][0]["name"] = "std\xE2\x80\xAE";
    spit(file("bidi.json"), j.dump());
    const ProcResult i = bn({"import", file("bidi.json").string(), "--db", db()});
    EXPECT_EQ(i.exit_code, 2) << i.describe();
    EXPECT_NE(i.err.find("field 'vessels[0].compasses[0].name': contains a bidirectional control (\\u202e)"), std::string::npos) << i.describe();
    EXPECT_EQ(i.err.find("\xE2\x80\xAE"), std::string::npos) << i.describe();
    EXPECT_EQ(cli_export(db()), before);
}

TEST_F(CliRecord, StoredTextWithControlsIsPrintedEscaped) {
    // A record written by another program (or an older binnacle): raw U+202E, ESC and 0xFF stored
    // through SQLite itself, past the library's input check.
    populate();
    {
        RawDb raw(db(), true);
        raw.exec("UPDATE vessel SET name = CAST(X'457861E280AE6D706C65' AS TEXT), "  // Exa U+202E mple
                 "note = CAST(X'6E6F74651B5B324A' AS TEXT) WHERE imo = '9074729'");  // note ESC [2J
        raw.exec("UPDATE compass SET make = CAST(X'43FF50' AS TEXT), "               // C 0xFF P
                 "position = CAST(X'E281A7626F78' AS TEXT) WHERE vessel_id = "         // U+2067 box
                 "(SELECT id FROM vessel WHERE imo = '9074729')");
        raw.exec("UPDATE adjustment SET place = CAST(X'5363E280AE7A' AS TEXT), adjuster = CAST(X'4A1B5D303B78' AS TEXT)");
        raw.exec("UPDATE actualization SET observer = CAST(X'322F4FC29B' AS TEXT)");  // 2/O U+009B
    }
    auto expect_clean = [](const ProcResult& p, const std::vector<std::string>& shown) {
        EXPECT_EQ(p.exit_code, 0) << p.describe();
        for (const auto& s : shown) EXPECT_NE(p.out.find(s), std::string::npos) << "no " << s << " in\n" << p.out;
        for (const std::string raw : {"\xE2\x80\xAE", "\xE2\x81\xA7", "\x1b", "\xFF", "\xC2\x9B"})
            EXPECT_EQ(p.out.find(raw), std::string::npos) << "a raw control in\n" << p.out;
    };
    expect_clean(bn({"vessel", "list", "--db", db()}), {"Exa\\u202emple"});
    expect_clean(bn({"vessel", "show", "9074729", "--db", db()}),
                 {"#1 Exa\\u202emple, IMO 9074729", "note\\x1b[2J", "C\\xffP", "\\u2067box"});
    expect_clean(bn({"compass", "list", "--vessel", "9074729", "--db", db()}), {"C\\xffP", "\\u2067box"});
    expect_clean(bn({"history", "--vessel", "9074729", "--db", db()}),
                 {"Exa\\u202emple (IMO 9074729)", " at Sc\\u202ez", "by J\\x1b]0;x", "by 2/O\\u009b"});
    expect_clean(bn({"status", "--vessel", "9074729", "--date", "2027-06-01", "--db", db()}), {"Exa\\u202emple — status"});
    // The JSON keeps the stored text exactly (JSON escapes the control characters itself).
    const ProcResult js = bn({"vessel", "show", "9074729", "--json", "--db", db()});
    EXPECT_EQ(js.exit_code, 0) << js.describe();
    EXPECT_EQ(parse_json(js.out, js.describe())["name"], "Exa\xE2\x80\xAEmple");
}

TEST_F(CliRecord, ExportRefusesStoredTextThatIsNotUtf8NamingIt) {
    // JSON cannot carry a byte that is not UTF-8: the export fails (exit 1), naming the text and the byte,
    // and writes nothing, rather than replace or drop a byte of the record.
    populate();
    {
        RawDb raw(db(), true);
        raw.exec("UPDATE compass SET make = CAST(X'43FF50' AS TEXT) WHERE vessel_id = "  // C 0xFF P
                 "(SELECT id FROM vessel WHERE imo = '9074729')");
    }
    spit(file("old.json"), "old\n");
    const ProcResult r = bn({"export", "--db", db(), "-o", file("old.json")});
    EXPECT_EQ(r.exit_code, 1) << r.describe();
    EXPECT_TRUE(r.out.empty()) << r.describe();
    EXPECT_NE(r.err.find("not UTF-8 at vessels["), std::string::npos) << r.describe();
    EXPECT_NE(r.err.find("].compasses[0].make (byte 1: \\xff)"), std::string::npos) << r.describe();
    EXPECT_EQ(r.err.find("json.exception"), std::string::npos) << r.describe();
    EXPECT_TRUE(file_holds(file("old.json"), "old\n"));
}

TEST_F(CliRecord, HostileStringsRefusedInAnImport) {
    const std::string before = populate();
    const json fresh = fresh_export();
    auto refused = [&](const std::string& name, const std::function<void(json&)>& f) {
        json j = fresh;
        f(j);
        spit(file(name), j.dump());
        SCOPED_TRACE(name);
        expect_refused_unchanged({"import", file(name).string()}, before);
    };
    for (const auto& [tag, s] : std::vector<std::pair<std::string, std::string>>{
             {"nul", std::string("a\0b", 3)}, {"soh", "a\x01"}, {"esc", "\x1b[2J"}, {"1mb", std::string(1 << 20, 'm')}}) {
        refused("vessel_name_" + tag + ".json", [&](json& j) { j["vessels"][0]["name"] = s; });
        refused("vessel_note_" + tag + ".json", [&](json& j) {
            j["vessels"][0]["note"] = tag == "1mb" ? s : "note " + s;
        });
        refused("compass_name_" + tag + ".json", [&](json& j) { j["vessels"][0]["compasses"][0]["name"] = s; });
        refused("observation_note_" + tag + ".json", [&](json& j) {
            j["vessels"][0]["compasses"][0]["adjustments"][0]["observations"][7]["note"] = tag == "1mb" ? s : "n " + s;
        });
        refused("observer_" + tag + ".json",
                [&](json& j) { j["vessels"][0]["compasses"][0]["actualizations"][0]["observer"] = s; });
        refused("corrector_" + tag + ".json", [&](json& j) {
            j["vessels"][0]["compasses"][0]["adjustments"][0]["correctors"] = json::array({{{"kind", s}}});
        });
    }
    // Raw invalid UTF-8 in the file is not JSON.
    {
        std::string s = fresh.dump();
        s.replace(s.find("Fresh"), 5, "Fr\xC0\xAFsh");
        spit(file("raw_overlong.json"), s);
        expect_refused_unchanged({"import", file("raw_overlong.json").string()}, before);
        s = fresh.dump();
        s.replace(s.find("Fresh"), 5, "Fr\xED\xA0\x80sh");
        spit(file("raw_surrogate.json"), s);
        expect_refused_unchanged({"import", file("raw_surrogate.json").string()}, before);
        s = fresh.dump();
        s.replace(s.find("Fresh"), 5, "Fr\\ud800sh");
        spit(file("escaped_lone_surrogate.json"), s);
        expect_refused_unchanged({"import", file("escaped_lone_surrogate.json").string()}, before);
    }
    EXPECT_EQ(cli_export(db()), before);
}

TEST_F(CliRecord, ImportMessageDoesNotBlameADuplicateForOtherFaults) {
    populate();
    json j = fresh_export();
    j["vessels"][0]["imo"] = "9241062";
    spit(file("bad_imo.json"), j.dump());
    const ProcResult r = bn_bad({"import", file("bad_imo.json").string(), "--db", db()});
    EXPECT_NE(r.err.find("not a valid IMO number"), std::string::npos) << r.describe();
    EXPECT_EQ(r.err.find("already"), std::string::npos) << r.describe();
    j = fresh_export();
    j["vessels"][0]["name"] = "a\x01";
    spit(file("ctl.json"), j.dump());
    const ProcResult c = bn_bad({"import", file("ctl.json").string(), "--db", db()});
    EXPECT_EQ(c.err.find("already"), std::string::npos) << c.describe();
}

TEST_F(CliRecord, ImportChecksEveryStoredString) {
    const std::string before = populate();
    const json fresh = fresh_export();
    int k = 0;
    for (const std::string& s : {std::string("0.1\0.0", 6), std::string("0.1\x1b[2J"), std::string(1 << 20, 'v')}) {
        for (const char* key : {"software_version", "recorded_utc"}) {
            json j = fresh;
            j["vessels"][0]["compasses"][0]["adjustments"][0][key] = s;
            const std::string f = file("sv" + std::to_string(++k) + ".json").string();
            spit(f, j.dump());
            expect_refused_unchanged({"import", f}, before);
            j = fresh;
            j["vessels"][0]["compasses"][0]["actualizations"][0][key] = s;
            spit(f, j.dump());
            expect_refused_unchanged({"import", f}, before);
        }
    }
}

TEST_F(CliRecord, RefusedCommandCreatesNoRecord) {
    const std::string p = file("new.db").string();
    spit(file("bad.json"), "{");
    for (const auto& args : std::vector<std::vector<std::string>>{
             {"vessel", "add", "--name", "a\x01"},
             {"vessel", "add", "--name", "X", "--imo", "9074728"},
             {"compass", "add", "--vessel", "Nobody"},
             {"import", file("bad.json").string()},
             {"actualize", "--vessel", "Nobody", "--course", "045", "--deviation", "1E", "--hk-ratio", "0.95"}}) {
        std::vector<std::string> a = args;
        a.insert(a.end(), {"--db", p});
        bn_bad(a);
        EXPECT_FALSE(fs::exists(p)) << args[0] << " " << args[1];
        fs::remove(p);
    }
}

}  // namespace
}  // namespace binnacle::rectest
