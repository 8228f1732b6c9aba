// "No allocation per sentence": this test binary replaces the global operator new with a counting one,
// then splits and parses a mixed log (every sentence type, bad lines of every kind, long numbers that take
// the std::from_chars path) and checks that not one allocation happened while doing so.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <string>

#include "nmea_test_util.hpp"

namespace {
std::atomic<std::size_t> g_allocations{0};
}  // namespace

// The replacements below pair malloc with free, as they must. With inlining (-O1 and up) GCC 12 sees the
// replaced operator new and delete meet and warns that free() gets a pointer from "operator new"; it is
// this file's own operator new, so the warning is a false positive here.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
    g_allocations.fetch_add(1, std::memory_order_relaxed);
    if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return ::operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace {

using namespace nmea_test;

TEST(NmeaNoAllocation, ParsingAMixedLogAllocatesNothing) {
    std::string log;
    const char* const lines[] = {
        "$HCHDG,45.8,,,0.6,E*16", "$HCHDM,45.8,M*10", "$GPHDT,274.07,T*03", "$GPTHS,123.456,A*30",
        "$HEROT,0.0,A*2B",
        "$GNRMC,001031.00,A,4404.13993,N,12118.86023,W,0.146,,100117,,,A*7B",
        "$GNGGA,001043.00,4404.14036,N,12118.85961,W,1,12,0.98,1113.0,M,-21.3,M,,*47",
        "$GPVTG,220.86,T,,M,2.550,N,4.724,K,A*34", "$GPZDA,160012.71,11,03,2004,-1,00*7D",
        "$HCXDR,A,171,D,PITCH,A,-37,D,ROLL,G,367,,MAGX,G,2420,,MAGY,G,-8984,,MAGZ*41",
        "$GPHDT,274.07,T*04", "$GPHDT,274.07,T", "GPHDT,274.07,T*03", "", "$PGRME,15.0,M,45.0,M,25.0,M*22",
        "$GNRMC,001031.00,A,4404.13993"};
    for (int repeat = 0; repeat < 50; ++repeat) {
        for (const char* l : lines) {
            log += l;
            log += "\r\n";
        }
        log += sentence("HEROT,123.4567890123456789012,A") + "\n";  // the from_chars path
        log += sentence("HEHDT,1e400,T") + "\n";
        log += std::string(200, 'x') + "\n";
    }
    ParseStats stats;
    double sink = 0.0;
    const std::size_t before = g_allocations.load();
    for_each_sentence(log, {}, stats, [&](const Sentence& s) {
        if (const auto* h = std::get_if<Hdt>(&s)) sink += h->heading_deg.value_or(0.0);
    });
    for (int k = 0; k < 1000; ++k) {
        const ParseResult r = parse_sentence("$GPRMC,225446,A,4916.45,N,12311.12,W,000.5,054.7,191194,020.3,E*68");
        sink += r.ok() ? 1.0 : 0.0;
    }
    const std::size_t after = g_allocations.load();
    EXPECT_EQ(after - before, 0U);
    EXPECT_EQ(stats.lines, 50U * 19U);
    EXPECT_EQ(stats.parsed_total(), 50U * 11U);
    EXPECT_GT(sink, 0.0);
    // The counter does count: this test would see an allocation.
    const std::size_t probe = g_allocations.load();
    auto* leak_check = new int(7);
    EXPECT_EQ(g_allocations.load(), probe + 1);
    delete leak_check;
}

}  // namespace
