// Reliability of the record on disk: writers SIGKILLed at random (seeded) moments, readers while a
// writer writes, writers racing to create the record.
//
// After every kill the record must open (quick_check ok), every adjustment must be whole (its
// observation_count, the observation rows and what the writer wrote all agree; its correctors all there),
// no row may point at a missing one, and everything the writer reported committed must be there.
#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <mutex>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "binnacle/core/error.hpp"
#include "record_test_util.hpp"

namespace binnacle::rectest {
namespace {

constexpr unsigned kSeed = 20261128;  // the kill moments are drawn from this

std::set<std::string> committed_uids(const std::string& out) {
    std::set<std::string> s;
    std::istringstream in(out);
    std::string word, uid;
    while (in >> word >> uid)
        if (word == "committed") s.insert(uid);
    return s;
}

struct Expect {
    int observations = -1;  ///< every adjustment has this many (CLI swings), or -1: as its note says
    bool paired = false;    ///< an adjustment whose note says act=1 has its actualization (same transaction)
};

/// Checks the record after a kill; returns the number of adjustments. Failures are reported with `where`.
std::int64_t check_record(const fs::path& db, const std::set<std::string>& committed, const Expect& ex,
                          const std::string& where, bool raw_quick_check = true) {
    SCOPED_TRACE(where);
    if (!fs::exists(db)) {
        EXPECT_TRUE(committed.empty()) << "the record is gone";
        return 0;
    }
    // The next writer must be able to open it (recovering the WAL) and so must a reader.
    try {
        Record r(db.string(), Record::Mode::read_write);
        EXPECT_EQ(r.schema_version(), record_schema_version);
    } catch (const std::exception& e) {
        ADD_FAILURE() << "the record does not open after the kill: " << e.what();
        return 0;
    }
    RawDb raw(db);
    // Record's open ran quick_check already; once in a while, check again beneath the library.
    if (raw_quick_check) {
        EXPECT_EQ(raw.text("PRAGMA quick_check"), "ok");
    }
    EXPECT_TRUE(raw.rows("PRAGMA foreign_key_check").empty());
    const auto adj = raw.rows(
        "SELECT a.uid, a.observation_count, "
        "(SELECT count(*) FROM observation o WHERE o.adjustment_id = a.id), "
        "(SELECT coalesce(min(seq), 0) FROM observation o WHERE o.adjustment_id = a.id), "
        "(SELECT coalesce(max(seq), -1) FROM observation o WHERE o.adjustment_id = a.id), "
        "(SELECT count(*) FROM corrector c WHERE c.adjustment_id = a.id), "
        "(SELECT count(*) FROM actualization t WHERE t.adjustment_uid = a.uid), a.note FROM adjustment a");
    int bad = 0;
    std::set<std::string> present;
    for (const auto& row : adj) {
        present.insert(row[0]);
        const long count = std::stol(row[1]), rows = std::stol(row[2]), min_seq = std::stol(row[3]),
                   max_seq = std::stol(row[4]), cors = std::stol(row[5]), acts = std::stol(row[6]);
        int n = -1, cor = -1, act = -1;
        if (ex.observations < 0 && std::sscanf(row[7].c_str(), "obs=%d cor=%d act=%d", &n, &cor, &act) != 3) n = -2;
        const bool whole = rows == count && min_seq == 0 && max_seq == count - 1 &&
                           (ex.observations < 0 ? (n == count && cor == cors && (!ex.paired || act == acts))
                                                : count == ex.observations);
        if (!whole && ++bad <= 5)
            ADD_FAILURE() << "partial adjustment " << row[0] << ": observation_count " << count << ", " << rows
                          << " observation rows (seq " << min_seq << ".." << max_seq << "), " << cors
                          << " correctors, " << acts << " actualizations; written: '" << row[7] << "'";
    }
    EXPECT_EQ(bad, 0) << "partial adjustments";
    EXPECT_EQ(raw.scalar("SELECT count(*) FROM actualization t WHERE NOT EXISTS (SELECT 1 FROM adjustment a WHERE "
                         "a.uid = t.adjustment_uid AND a.compass_id = t.compass_id)"),
              0)
        << "actualizations of missing adjustments";
    EXPECT_EQ(raw.scalar("SELECT count(*) FROM observation o WHERE NOT EXISTS (SELECT 1 FROM adjustment a WHERE a.id "
                         "= o.adjustment_id)"),
              0);
    EXPECT_EQ(raw.scalar("SELECT count(*) FROM corrector o WHERE NOT EXISTS (SELECT 1 FROM adjustment a WHERE a.id = "
                         "o.adjustment_id)"),
              0);
    EXPECT_EQ(raw.scalar("SELECT count(*) FROM compass c WHERE NOT EXISTS (SELECT 1 FROM vessel v WHERE v.id = "
                         "c.vessel_id)"),
              0);
    int lost = 0;
    for (const auto& u : committed)
        if (!present.count(u) && ++lost <= 3) {
            ADD_FAILURE() << "reported committed, but missing: " << u;
        }
    EXPECT_EQ(lost, 0);
    return static_cast<std::int64_t>(adj.size());
}

/// The export, read back by the library, agrees with the raw rows.
void check_export(const fs::path& db) {
    // A writer killed before its first commit leaves no record at all (a new record is published only
    // with its first commit): nothing to export.
    if (!fs::exists(db)) return;
    const json j = parse_json(api_export(db), "export after a kill");
    RawDb raw(db);
    std::size_t adj = 0, obs = 0, act = 0;
    for (const auto& v : j["vessels"])
        for (const auto& c : v["compasses"]) {
            adj += c["adjustments"].size();
            act += c["actualizations"].size();
            for (const auto& a : c["adjustments"]) obs += a["observations"].size();
        }
    EXPECT_EQ(static_cast<std::int64_t>(adj), raw.scalar("SELECT count(*) FROM adjustment"));
    EXPECT_EQ(static_cast<std::int64_t>(obs), raw.scalar("SELECT count(*) FROM observation"));
    EXPECT_EQ(static_cast<std::int64_t>(act), raw.scalar("SELECT count(*) FROM actualization"));
}

void remove_record(const fs::path& db) {
    for (const char* suffix : {"", "-wal", "-shm", "-journal"}) fs::remove(db.string() + suffix);
}

class Kill : public RecordTest {
protected:
    /// Runs `argv` to completion `times` times and returns the median duration in milliseconds.
    double time_run(const std::vector<std::string>& argv, int times = 1) const {
        std::vector<double> t;
        for (int i = 0; i < times; ++i) {
            const ProcResult r = run_process(argv, dir(), dir());
            EXPECT_TRUE(r.exited && r.exit_code == 0) << r.describe();
            t.push_back(r.seconds * 1000.0);
        }
        std::sort(t.begin(), t.end());
        return t[t.size() / 2];
    }
    /// Kill moments drawn uniformly from [lo, hi] (seeded), lo past the start of the process; hi adapts
    /// to the machine's speed of the day: it shrinks when a run finished before its kill and grows when it
    /// was killed.
    struct Moments {
        std::mt19937 rng;
        double lo, hi;
        double next() { return std::uniform_real_distribution<double>(lo, std::max(hi, lo + 1.0))(rng); }
        void killed() { hi *= 1.03; }
        void finished() { hi *= 0.85; }
    };
    struct Stats {
        int kills = 0, finished = 0;
    };
    /// Starts `argv`, SIGKILLs it after `delay_ms` (if it is still running) and returns its result.
    ProcResult run_and_kill(const std::vector<std::string>& argv, double delay_ms, Stats& st) const {
        Child c(argv, dir(), dir());
        c.run_for(delay_ms);
        c.signal(SIGKILL);
        ProcResult r = c.wait();
        if (!r.exited && r.term_signal == SIGKILL) {
            ++st.kills;
        } else {
            ++st.finished;
            EXPECT_TRUE(r.exited && r.exit_code == 0) << "a writer failed on its own: " << r.describe();
        }
        EXPECT_EQ(r.err.find("Sanitizer"), std::string::npos) << r.describe();
        return r;
    }
};

TEST_F(Kill, LibraryWriterKilledMidTransaction) {
    // Each transaction: an adjustment of 8..157 observations, up to 3 correctors, and (half the time) an
    // actualization of it. The writer is killed 150 times at random moments from its start (opening and
    // recovering the record) to well into its writing; a new record is begun every 10 cycles so that the
    // checks stay quick.
    const int target = 150;
    const fs::path db = file("kill.db");
    const double t_one = time_run({writer_path(), db.string(), "tx", "3", "1"});
    remove_record(db);
    std::mt19937 rng(kSeed);
    const double lo = 0.2 * t_one, hi = std::max(lo + 10.0, std::min(t_one, 40.0) + 20.0);
    std::uniform_real_distribution<double> delay(lo, hi);
    Stats st;
    std::set<std::string> committed;
    std::int64_t last = 0;
    for (int cycle = 0; st.kills < target && cycle < 3 * target; ++cycle) {
        if (cycle > 0 && cycle % 10 == 0) {
            remove_record(db);
            committed.clear();
            last = 0;
        }
        const double d = delay(rng);
        const ProcResult r = run_and_kill({writer_path(), db.string(), "tx", "100000", std::to_string(rng())}, d, st);
        const auto now = committed_uids(r.out);
        committed.insert(now.begin(), now.end());
        const std::string where = "cycle " + std::to_string(cycle) + ", killed after " + std::to_string(d) + " ms";
        const std::int64_t n = check_record(db, committed, {-1, true}, where, cycle % 10 == 0);
        EXPECT_GE(n, last) << where;
        last = n;
        if (cycle % 13 == 0) check_export(db);
        if (HasFailure()) break;
    }
    RecordProperty("kills", st.kills);
    std::printf("[ kill     ] library writer: %d kills, %d runs finished first (one run %.0f ms)\n", st.kills, st.finished,
                t_one);
    EXPECT_GE(st.kills, target);
}

TEST_F(Kill, CliWriterKilledDuringSwingRecordAndActualize) {
    const int target = 40;
    const std::string db = file("kill.db").string(), csv = (examples_dir() / "swing.csv").string();
    const std::string& b = exe_path();
    ASSERT_EQ(bn({"vessel", "add", "--name", "Kill", "--db", db}).exit_code, 0);
    ASSERT_EQ(bn({"compass", "add", "--vessel", "Kill", "--db", db}).exit_code, 0);
    const std::vector<std::string> swing{b, "swing", "record", csv, "--vessel", "Kill", "--date", "2026-11-28", "--db", db};
    const std::vector<std::string> act{b, "actualize", "--vessel", "Kill", "--course", "045", "--deviation", "2.9E",
                                       "--hk-ratio", "0.951", "--m-delta", "0.5", "--date", "2027-01-01", "--db", db};
    const double t_swing = time_run(swing, 3), t_act = time_run(act, 3);
    // Kill moments from the end of the program's start-up (as long as most of `binnacle --version`) on.
    const double t0 = 0.8 * time_run({b, "--version"}, 3);
    Moments m_swing{std::mt19937(kSeed + 1), std::min(t0, 0.5 * t_swing), 1.1 * t_swing},
        m_act{std::mt19937(kSeed + 2), std::min(t0, 0.5 * t_act), 1.1 * t_act};
    Stats st;
    std::int64_t last = 0;
    for (int cycle = 0; st.kills < target && cycle < 10 * target; ++cycle) {
        const bool is_swing = cycle % 2 == 0;
        Moments& m = is_swing ? m_swing : m_act;
        const double d = m.next();
        const int kills_before = st.kills;
        run_and_kill(is_swing ? swing : act, d, st);
        if (st.kills > kills_before) {
            m.killed();
        } else {
            m.finished();
        }
        const std::string where = std::string(is_swing ? "swing record" : "actualize") + " killed after " +
                                  std::to_string(d) + " ms (cycle " + std::to_string(cycle) + ")";
        const std::int64_t n = check_record(db, {}, {8, false}, where, cycle % 10 == 0);
        EXPECT_GE(n, last) << where;
        last = n;
        if (HasFailure()) break;
    }
    check_export(db);
    // Still usable by the CLI: the latest adjustment is whole and actualize reads it.
    ASSERT_EQ(bn({"actualize", "--vessel", "Kill", "--course", "045", "--deviation", "2.9E", "--hk-ratio", "0.951",
                  "--date", "2027-01-02", "--db", db})
                  .exit_code,
              0);
    std::printf("[ kill     ] CLI writer: %d kills, %d runs finished first (swing %.0f ms, actualize %.0f ms, "
                "start-up %.0f ms)\n",
                st.kills, st.finished, t_swing, t_act, t0 / 0.8);
    EXPECT_GE(st.kills, target);
}

TEST_F(Kill, CliKilledWhileCreatingTheRecord) {
    const int target = 20;
    const fs::path db = file("new.db");
    const std::vector<std::string> add{exe_path(), "vessel", "add", "--name", "First", "--db", db.string()};
    double t = 0;
    for (int i = 0; i < 3; ++i) {
        remove_record(db);
        t = std::max(t, time_run(add));
    }
    const double t0 = 0.8 * time_run({exe_path(), "--version"}, 3);
    Moments m{std::mt19937(kSeed + 3), std::min(t0, 0.5 * t), 1.1 * t};
    Stats st;
    int empty = 0, whole = 0, zero_length = 0;
    for (int cycle = 0; st.kills < target && cycle < 25 * target; ++cycle) {  // under load many runs finish first
        remove_record(db);
        const double d = m.next();
        const int kills_before = st.kills;
        run_and_kill(add, d, st);
        if (st.kills > kills_before) {
            m.killed();
        } else {
            m.finished();
        }
        if (fs::exists(db) && fs::file_size(db) == 0) {
            // A new record is built under a temporary name and linked into place only when its first
            // transaction commits: a kill must never leave an empty record file behind.
            ++zero_length;
            ADD_FAILURE() << "a zero-length record was left behind by a kill after " << d << " ms";
            break;
        }
        check_record(db, {}, {8, false}, "vessel add on a new record killed after " + std::to_string(d) + " ms");
        if (fs::exists(db)) {
            const Record r(db.string(), Record::Mode::read_only);
            const auto vs = r.vessels();
            // Published only with its first commit: a record that exists holds the vessel.
            ASSERT_EQ(vs.size(), 1u);
            (vs.empty() ? empty : whole)++;
            if (!vs.empty()) {
                EXPECT_EQ(vs[0].name, "First");
            }
        }
        // Whatever was left, the next command works on it.
        ASSERT_EQ(bn({"vessel", "add", "--name", "Second", "--db", db.string()}).exit_code, 0);
        if (HasFailure()) break;
    }
    std::printf("[ kill     ] record creation: %d kills, %d runs finished first (records left: %d without the "
                "vessel, %d with it, %d zero-length files)\n",
                st.kills, st.finished, empty, whole, zero_length);
    EXPECT_GE(st.kills, target);
}

TEST_F(Kill, SingleLibraryCallsAreAtomicWithoutATransaction) {
    const fs::path db = file("bare.db");
    const double t_one = time_run({writer_path(), db.string(), "bare", "1", "1"});
    std::mt19937 rng(kSeed + 4);
    Stats st;
    // Kills that came after at least one adjustment was reported written: without them the test would
    // only show that a record nobody wrote to is fine. On a loaded machine a run may be slower than the
    // timed one and be killed before its first write; the kill moments then stretch (×1.5 after each such
    // cycle, at most ×30) and the cycles go on until some kills came after writes.
    int killed_after_writes = 0;
    double stretch = 1.0;
    for (int cycle = 0; (st.kills < 20 || killed_after_writes < 3) && cycle < 120; ++cycle) {
        const double d = stretch * std::uniform_real_distribution<double>(t_one, 3 * t_one + 100)(rng);
        const int kills_before = st.kills;
        const ProcResult r = run_and_kill({writer_path(), db.string(), "bare", "100000", std::to_string(rng())}, d, st);
        const auto written = committed_uids(r.out);
        if (st.kills > kills_before && !written.empty()) ++killed_after_writes;
        else if (written.empty()) stretch = std::min(stretch * 1.5, 30.0);
        check_record(db, written, {-1, false}, "bare writer killed after " + std::to_string(d) + " ms");
        if (HasFailure()) break;
    }
    std::printf("[ kill     ] bare writer: %d kills (%d after writes), %d runs finished first (one write %.0f ms)\n",
                st.kills, killed_after_writes, st.finished, t_one);
    // Every run writes up to 100000 adjustments, so each one must have ended by the SIGKILL.
    EXPECT_GE(st.kills, 20) << "the writer was not killed (by SIGKILL) as often as it was started";
    EXPECT_EQ(st.finished, 0) << "a writer of 100000 adjustments ended before its kill";
    EXPECT_GE(killed_after_writes, 3) << "hardly a kill came after a write was committed: the test proved little";
}

// ---- readers while a writer writes ------------------------------------------------------------------------

struct ReadLog {
    std::mutex m;
    std::vector<std::string> errors;
    std::atomic<int> reads{0};
    void error(const std::string& e) {
        std::lock_guard<std::mutex> l(m);
        if (errors.size() < 20) errors.push_back(e);
    }
};

/// Checks one export read while the writer writes: each adjustment whole; with `snapshot`, also the
/// relations between rows that the writer commits together.
void check_read(const json& j, bool snapshot, ReadLog& log, const std::string& who) {
    if (!j.is_object() || !j.contains("vessels")) {
        log.error(who + ": not an export");
        return;
    }
    for (const auto& v : j["vessels"])
        for (const auto& c : v["compasses"]) {
            std::set<std::string> uids, paired, actualized;
            for (const auto& a : c["adjustments"]) {
                int n = -1, cor = -1, act = -1;
                const std::string note = a["note"].get<std::string>();
                if (std::sscanf(note.c_str(), "obs=%d cor=%d act=%d", &n, &cor, &act) != 3) continue;
                uids.insert(a["uid"].get<std::string>());
                if (act == 1) paired.insert(a["uid"].get<std::string>());
                if (static_cast<int>(a["observations"].size()) != n || static_cast<int>(a["correctors"].size()) != cor)
                    log.error(who + ": adjustment " + a["uid"].get<std::string>() + " read partially: " +
                              std::to_string(a["observations"].size()) + " observations, '" + note + "'");
            }
            for (const auto& t : c["actualizations"]) {
                const std::string u = t["adjustment_uid"].get<std::string>();
                actualized.insert(u);
                if (snapshot && !uids.count(u))
                    log.error(who + ": an actualization of adjustment " + u + ", which is not in the same export");
            }
            if (snapshot)
                for (const auto& u : paired)
                    if (!actualized.count(u))
                        log.error(who + ": adjustment " + u + " without the actualization committed with it");
        }
}

class Concurrency : public RecordTest {
protected:
    /// A record with a vessel, a compass and `n` adjustments written by the writer.
    void seed_record(const fs::path& db, int n) const {
        const ProcResult r = run_process({writer_path(), db.string(), "tx", std::to_string(n), "7", "40"}, dir(), dir());
        ASSERT_TRUE(r.exited && r.exit_code == 0) << r.describe();
    }

    /// Readers (two threads through the library, one through `binnacle export`) for `seconds` while the
    /// writer adds adjustments; returns what they saw.
    /// The writer keeps writing (up to a minute more) until it has committed `min_written` adjustments.
    void read_while_writing(const fs::path& db, double seconds, bool snapshot, ReadLog& log, int& written,
                            int min_written) const {
        // A steady writer: small adjustments and a short pause after each commit, so that the record stays
        // small enough for many reads.
        Child writer({writer_path(), db.string(), "tx", "100000", "99", "40", sanitized_build() ? "15" : "6"}, dir(), dir());
        std::atomic<bool> stop{false};
        std::vector<std::thread> readers;
        for (int k = 0; k < 2; ++k)
            readers.emplace_back([&, k] {
                const std::string who = "library reader " + std::to_string(k);
                StatusOptions o;
                o.today_days = days_from_iso_date("2026-12-01", "today");
                while (!stop) {
                    try {
                        const Record r(db.string(), Record::Mode::read_only);
                        const auto vs = r.vessels();
                        for (const auto& v : vs) {
                            (void)record_status(r, v.id, o);
                            for (const auto& c : r.compasses(v.id)) (void)r.latest_adjustment(c.id);
                        }
                        check_read(json::parse(r.export_json()), snapshot, log, who);
                        ++log.reads;
                    } catch (const std::exception& e) {
                        log.error(who + ": " + e.what());
                    }
                }
            });
        readers.emplace_back([&] {
            while (!stop) {
                const ProcResult r = run_process({exe_path(), "export", "--db", db.string()}, dir(), dir());
                if (!r.exited || r.exit_code != 0) {
                    log.error("binnacle export: " + r.describe());
                    continue;
                }
                try {
                    check_read(json::parse(r.out), snapshot, log, "binnacle export");
                    ++log.reads;
                } catch (const std::exception& e) {
                    log.error(std::string("binnacle export output: ") + e.what());
                }
            }
        });
        writer.run_for(seconds * 1000.0);
        // On a loaded machine (CI on two cores, sanitizers) the readers may have finished few reads, or the
        // writer committed few adjustments, in that time: keep the writer writing, up to a minute more, until
        // there are enough of both to prove something.
        auto committed_so_far = [&] { return static_cast<int>(committed_uids(writer.out_so_far()).size()); };
        for (int extra = 0; (log.reads.load() < 5 || committed_so_far() < min_written) && extra < 120; ++extra)
            writer.run_for(500.0);
        stop = true;
        for (auto& t : readers) t.join();
        writer.signal(SIGKILL);
        const ProcResult w = writer.wait();
        EXPECT_EQ(w.err.find("binnacle_record_writer:"), std::string::npos) << "the writer failed: " << w.describe();
        // It was still writing (100000 adjustments) when the readers stopped, so the SIGKILL ended it.
        EXPECT_TRUE(!w.exited && w.term_signal == SIGKILL)
            << "the writer was not killed by SIGKILL: it stopped writing while the readers read. " << w.describe();
        written = static_cast<int>(committed_uids(w.out).size());
        check_record(db, committed_uids(w.out), {-1, true}, "after the readers");
    }
};

TEST_F(Concurrency, ReadersWhileAWriterWritesSeeNoErrorsAndWholeAdjustments) {
    const fs::path db = file("shared.db");
    seed_record(db, 30);
    ReadLog log;
    int written = 0;
    read_while_writing(db, sanitized_build() ? 4.0 : 2.5, false, log, written, 5);
    for (const auto& e : log.errors) ADD_FAILURE() << e;
    std::printf("[ readers  ] %d reads while the writer committed %d adjustments\n", log.reads.load(), written);
    EXPECT_GE(log.reads.load(), 5);
    EXPECT_GE(written, 5) << "the writer hardly wrote: the test proved little";
}

TEST_F(Concurrency, AnExportIsOneSnapshot) {
    const fs::path db = file("shared.db");
    seed_record(db, 150);
    ReadLog log;
    int written = 0;
    read_while_writing(db, sanitized_build() ? 5.0 : 3.0, true, log, written, 5);
    for (const auto& e : log.errors) ADD_FAILURE() << e;
    std::printf("[ readers  ] %d snapshot reads while the writer committed %d adjustments\n", log.reads.load(), written);
    EXPECT_GE(log.reads.load(), 5);
    // The snapshot property is only tested when exports were read while transactions were committed.
    EXPECT_GE(written, 5) << "the writer hardly wrote: the test proved little";
}

TEST_F(Concurrency, WritersRacingToCreateTheRecord) {
    for (int round = 0; round < 4; ++round) {
        const std::string db = file("race" + std::to_string(round) + ".db").string();
        std::vector<std::unique_ptr<Child>> cs;
        for (int k = 0; k < 3; ++k)
            cs.push_back(std::make_unique<Child>(
                std::vector<std::string>{exe_path(), "vessel", "add", "--name", "Racer " + std::to_string(k), "--db", db},
                dir(), dir()));
        for (auto& c : cs) {
            const ProcResult r = c->wait();
            EXPECT_TRUE(r.exited && r.exit_code == 0) << r.describe();
        }
        const Record r(db, Record::Mode::read_only);
        EXPECT_EQ(r.vessels().size(), 3u) << db;
        EXPECT_EQ(r.schema_version(), record_schema_version);
    }
}

}  // namespace
}  // namespace binnacle::rectest
