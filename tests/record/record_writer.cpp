// A writer for the kill and concurrency tests: adds full adjustments with many observations (and
// actualizations of them) to a record in a loop, through the library, until killed or MAX are written.
//
//   binnacle_record_writer DB MODE MAX SEED [MAX_OBS [PAUSE_MS]]
//
// Each adjustment has 8 .. 8+MAX_OBS-1 observations (MAX_OBS default 150); PAUSE_MS (default 0) is a
// pause after each commit.
// MODE tx:   each adjustment, its correctors and (every other one) an actualization of it are one
//            Record::Transaction;
//      bare: the same calls without a Transaction (each library call on its own).
// Each adjustment's note says what was written ("obs=N cor=K act=A"), so that a checker can tell a
// complete adjustment from a partial one. After each commit the uid is printed ("committed UID") and
// flushed: whatever was printed must survive a kill.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <random>
#include <string>
#include <thread>

#include <fmt/format.h>

#include "binnacle/core/error.hpp"
#include "binnacle/record/record.hpp"

using namespace binnacle;

int main(int argc, char** argv) {
    if (argc < 5 || argc > 7) {
        std::fprintf(stderr, "usage: binnacle_record_writer DB tx|bare MAX SEED [MAX_OBS [PAUSE_MS]]\n");
        return 2;
    }
    const unsigned long max_obs = argc > 5 ? std::strtoul(argv[5], nullptr, 10) : 150;
    const long pause_ms = argc > 6 ? std::atol(argv[6]) : 0;
    const std::string db = argv[1], mode = argv[2];
    const long max = std::atol(argv[3]);
    const unsigned seed = static_cast<unsigned>(std::strtoul(argv[4], nullptr, 10));
    const bool tx_mode = mode == "tx";
    try {
        Record r(db, Record::Mode::read_write);
        if (r.vessels().empty()) {
            Record::Transaction tx(r);
            Vessel v;
            v.name = "Writer";
            const auto vid = r.add_vessel(v);
            Compass c;
            c.vessel_id = vid;
            c.name = "standard";
            r.add_compass(c);
            tx.commit();
        }
        const Vessel v = r.find_vessel("Writer");
        const Compass c = r.find_compass(v.id, "standard");
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        for (long i = 0; i < max; ++i) {
            const int n = 8 + static_cast<int>(rng() % (max_obs > 0 ? max_obs : 1));
            const int ncor = static_cast<int>(rng() % 4);
            const bool act = (rng() & 1) != 0;
            Adjustment a;
            a.uid = fmt::format("{:016x}{:016x}", rng(), rng());
            a.compass_id = c.id;
            a.date = fmt::format("2026-{:02d}-{:02d}", 1 + static_cast<int>(rng() % 12), 1 + static_cast<int>(rng() % 28));
            a.place = "kill test";
            a.A = u(rng), a.B = u(rng), a.C = u(rng), a.D = u(rng), a.E = u(rng);
            a.lambda = 0.9 + u(rng) / 20;
            a.M = 0.1, a.N = 0.98, a.U = -0.1, a.V = 0.97;
            a.residual_rms = 0.1;
            a.note = fmt::format("obs={} cor={} act={}", n, ncor, act ? 1 : 0);
            for (int k = 0; k < n; ++k)
                a.observations.push_back({360.0 * k / n, u(rng), 0.92 + u(rng) / 50, "leading line",
                                          fmt::format("observation {} of {}", k + 1, n), u(rng), u(rng) / 10});
            for (int k = 0; k < ncor; ++k)
                a.correctors.push_back({"B magnets", k, "red forward", fmt::format("tray {}", k), ""});
            Actualization t;
            t.uid = fmt::format("{:016x}{:016x}", rng(), rng());
            t.compass_id = c.id;
            t.adjustment_uid = a.uid;
            t.date = "2027-06-01";
            t.compass_course = 45, t.deviation = u(rng);
            t.hk_method = "ratio", t.hk_ratio = 0.95, t.lambda = *a.lambda;
            t.B = u(rng), t.C = u(rng), t.dB = u(rng), t.dC = u(rng), t.B_simplified = t.B, t.C_simplified = t.C;
            t.target_reading = 46, t.target_hk_ratio = 0.95, t.m_dB = 0.5, t.m_dC = 0.5;
            t.note = "of " + a.uid;
            if (tx_mode) {
                Record::Transaction tx(r);
                r.add_adjustment(a);
                if (act) r.add_actualization(t);
                tx.commit();
            } else {
                r.add_adjustment(a);
                if (act) r.add_actualization(t);
            }
            std::printf("committed %s\n", a.uid.c_str());
            std::fflush(stdout);
            if (pause_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(pause_ms));
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "binnacle_record_writer: %s\n", e.what());
        return 1;
    }
    return 0;
}
