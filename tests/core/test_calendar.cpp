// calendar.hpp: the one calendar, against values that do not come from it. The day counts and Unix times
// are GNU date's (`date -u -d 2026-12-22 +%s` / 86400 = 20809, `date -u -d @1000000000000`), the days of
// the year `date +%j`'s; the round trips count the days one by one with the month lengths.
#include <cstdint>
#include <ctime>
#include <ostream>
#include <string>

#include <gtest/gtest.h>

#include "binnacle/core/calendar.hpp"

namespace binnacle::calendar {
/// For gtest's messages: "2026-03-15".
void PrintTo(const CivilDate& d, std::ostream* os) { *os << d.year << '-' << d.month << '-' << d.day; }
}  // namespace binnacle::calendar

namespace {

namespace cal = binnacle::calendar;
using cal::CivilDate;
using cal::DateProblem;

std::int64_t day_number(std::int64_t y, unsigned m, std::int64_t d) {
    return cal::days_from_civil(y, m, d).time_since_epoch().count();
}

TEST(Calendar, PublishedDayNumbers) {
    struct Case {
        std::int64_t y;
        unsigned m, d;
        std::int64_t days;  // GNU date: date -u -d Y-M-D +%s, divided by 86400
    };
    const Case cases[] = {
        {1970, 1, 1, 0},        {1969, 12, 31, -1},     {2000, 3, 1, 11017},     {2026, 12, 22, 20809},
        {2000, 1, 1, 10957},    {1900, 1, 1, -25567},   {2024, 2, 29, 19782},    {2025, 7, 2, 20271},
        {2100, 3, 1, 47541},    {2400, 2, 29, 157113},  {1600, 1, 1, -135140},   {1, 1, 1, -719162},
        {0, 1, 1, -719528},     {9999, 12, 31, 2932896}, {32768, 1, 1, 11248738}, {-32768, 12, 31, -12687429},
    };
    for (const Case& c : cases) {
        EXPECT_EQ(day_number(c.y, c.m, c.d), c.days) << c.y << '-' << c.m << '-' << c.d;
        EXPECT_EQ(cal::civil_from_days(c.days), (CivilDate{c.y, c.m, c.d})) << c.days;
    }
}

TEST(Calendar, LeapYears) {
    for (const std::int64_t y : {2000, 2400, 1600, 2024, 1996, 0, -4, -400})
        EXPECT_TRUE(cal::is_leap_year(y)) << y;
    for (const std::int64_t y : {1900, 2100, 2200, 2300, 2023, 2025, 1, -1, -100})
        EXPECT_FALSE(cal::is_leap_year(y)) << y;
    EXPECT_EQ(cal::days_in_year(2000), 366);
    EXPECT_EQ(cal::days_in_year(1900), 365);
    EXPECT_EQ(cal::days_in_month(2000, 2), 29u);
    EXPECT_EQ(cal::days_in_month(1900, 2), 28u);
    EXPECT_EQ(cal::days_in_month(2100, 2), 28u);
    EXPECT_EQ(cal::days_in_month(2400, 2), 29u);
    EXPECT_EQ(cal::days_in_month(2026, 4), 30u);
    EXPECT_EQ(cal::days_in_month(2026, 12), 31u);
    EXPECT_EQ(cal::days_in_month(2026, 0), 0u);
    EXPECT_EQ(cal::days_in_month(2026, 13), 0u);
    // 1 March comes 29 days after 1 February only in a leap year: the day count agrees with the rule.
    for (const std::int64_t y : {1900, 2000, 2100, 2400, 2023, 2024})
        EXPECT_EQ(day_number(y, 3, 1) - day_number(y, 2, 1), cal::is_leap_year(y) ? 29 : 28) << y;
}

TEST(Calendar, DateProblems) {
    EXPECT_EQ(cal::date_problem(2024, 2, 29), DateProblem::none);
    EXPECT_EQ(cal::date_problem(2000, 2, 29), DateProblem::none);
    EXPECT_EQ(cal::date_problem(2023, 2, 29), DateProblem::day);
    EXPECT_EQ(cal::date_problem(1900, 2, 29), DateProblem::day);
    EXPECT_EQ(cal::date_problem(2026, 4, 31), DateProblem::day);
    EXPECT_EQ(cal::date_problem(2026, 1, 0), DateProblem::day);
    EXPECT_EQ(cal::date_problem(2026, 12, 31), DateProblem::none);
    EXPECT_EQ(cal::date_problem(2026, 13, 1), DateProblem::month);
    EXPECT_EQ(cal::date_problem(2026, 0, 10), DateProblem::month);
    EXPECT_EQ(cal::date_problem(2026, 4294967295u, 1), DateProblem::month);
}

TEST(Calendar, DayPastTheMonthCarriesOn) {
    EXPECT_EQ(day_number(2026, 2, 31), day_number(2026, 3, 3));
    EXPECT_EQ(day_number(2024, 2, 31), day_number(2024, 3, 2));
    EXPECT_EQ(day_number(2026, 3, 0), day_number(2026, 2, 28));
    EXPECT_EQ(day_number(2026, 1, 0), day_number(2025, 12, 31));
}

TEST(Calendar, DayOfYearAndDecimalYear) {
    EXPECT_EQ(cal::day_of_year({2025, 7, 2}), 183);  // date -u -d 2025-07-02 +%j
    EXPECT_EQ(cal::day_of_year({2024, 12, 31}), 366);
    EXPECT_EQ(cal::day_of_year({2023, 12, 31}), 365);
    EXPECT_EQ(cal::day_of_year({2024, 3, 1}), 61);
    EXPECT_EQ(cal::day_of_year({2026, 1, 1}), 1);
    EXPECT_EQ(cal::decimal_year(CivilDate{2025, 1, 1}), 2025.0);
    EXPECT_EQ(cal::decimal_year(CivilDate{2024, 7, 2}), 2024.5);  // day 184 of 366
    EXPECT_EQ(cal::decimal_year(CivilDate{2025, 12, 31}), 2025.0 + 364.0 / 365.0);
    // 2025-07-02T12:00Z: 182.5 days into a year of 365.
    const std::int64_t noon = 1751457600000;  // date -u -d 2025-07-02T12:00Z +%s, in ms
    EXPECT_EQ(cal::decimal_year(noon), 2025.5);
    EXPECT_EQ(cal::decimal_year(std::int64_t{1735689600000}), 2025.0);  // 2025-01-01T00:00Z
    EXPECT_EQ(cal::decimal_year(std::int64_t{1735689600000} - 1), 2024.0 + (366.0 * 86'400'000 - 1) / (366.0 * 86'400'000));
}

TEST(Calendar, UnixTimeAndFields) {
    EXPECT_EQ(cal::unix_seconds(1970, 1, 1, 0, 0, 0), 0.0);
    EXPECT_EQ(cal::unix_seconds(1969, 12, 31, 23, 59, 59), -1.0);
    EXPECT_EQ(cal::unix_seconds(2038, 1, 19, 3, 14, 7), 2147483647.0);
    EXPECT_EQ(cal::unix_seconds(2026, 6, 1, 12, 0, 0.1), 1780315200.0 + 0.1);
    // A leap second as a receiver sends it (23:59:60) is the next day's 00:00:00: Unix time has none.
    EXPECT_EQ(cal::unix_seconds(2016, 12, 31, 23, 59, 60), 1483228800.0);  // date -u -d 2017-01-01 +%s
    EXPECT_EQ(cal::unix_seconds(2016, 12, 31, 23, 59, 60.5), cal::unix_seconds(2017, 1, 1, 0, 0, 0.5));

    EXPECT_EQ(cal::unix_ms(cal::days_from_civil(2026, 6, 1), 12, 0, 100), 1780315200100);
    const cal::UtcFields f = cal::utc_fields(2147483647000);
    EXPECT_EQ(f.date, (CivilDate{2038, 1, 19}));
    EXPECT_EQ(f.hour, 3u);
    EXPECT_EQ(f.minute, 14u);
    EXPECT_EQ(f.second, 7u);
    EXPECT_EQ(f.millisecond, 0u);
    const cal::UtcFields g = cal::utc_fields(-1);
    EXPECT_EQ(g.date, (CivilDate{1969, 12, 31}));
    EXPECT_EQ(g.hour, 23u);
    EXPECT_EQ(g.minute, 59u);
    EXPECT_EQ(g.second, 59u);
    EXPECT_EQ(g.millisecond, 999u);
    EXPECT_EQ(cal::floor_div(-1, 1000), -1);
    EXPECT_EQ(cal::floor_div(-1000, 1000), -1);
    EXPECT_EQ(cal::floor_div(-1001, 1000), -2);
    EXPECT_EQ(cal::floor_div(999, 1000), 0);
}

TEST(Calendar, Formatting) {
    EXPECT_EQ(cal::format_iso_date({2026, 3, 15}), "2026-03-15");
    EXPECT_EQ(cal::format_iso_date({999, 1, 2}), "0999-01-02");
    EXPECT_EQ(cal::format_iso_timestamp_ms(1780315200100), "2026-06-01T12:00:00.100Z");
    EXPECT_EQ(cal::format_iso_timestamp_ms(0), "1970-01-01T00:00:00.000Z");
    EXPECT_EQ(cal::format_iso_timestamp_ms(-500), "1969-12-31T23:59:59.500Z");
    EXPECT_EQ(cal::format_iso_timestamp_ms(951868800000 - 1), "2000-02-29T23:59:59.999Z");
    // Beyond std::chrono::year's ±32767 (a 12-digit Unix time in a log): GNU date, date -u -d @±1e12.
    EXPECT_EQ(cal::format_iso_timestamp_ms(1'000'000'000'000'000), "33658-09-27T01:46:40.000Z");
    EXPECT_EQ(cal::format_iso_timestamp_ms(-1'000'000'000'000'000), "-29719-04-05T22:13:20.000Z");
}

TEST(Calendar, ParseIsoDate) {
    EXPECT_EQ(cal::parse_iso_date("2026-03-15"), (CivilDate{2026, 3, 15}));
    EXPECT_EQ(cal::parse_iso_date("0000-01-01"), (CivilDate{0, 1, 1}));
    EXPECT_EQ(cal::parse_iso_date("2026-13-45"), (CivilDate{2026, 13, 45}));  // read, not checked
    for (const char* bad : {"", "2026-3-15", "2026/03/15", "2026-03-15Z", "20260315", "2026-03-1x", " 2026-03-1",
                            "+026-03-15", "2026- 3-15", "2026-+3-15", "2026-03-+5", "２026-03-15", "2026-03-15 "})
        EXPECT_FALSE(cal::parse_iso_date(bad)) << '"' << bad << '"';
}

/// The next date by the month lengths alone, to count days without the conversions.
CivilDate next_day(CivilDate c) {
    if (c.day < cal::days_in_month(c.year, c.month)) return {c.year, c.month, c.day + 1};
    if (c.month < 12) return {c.year, c.month + 1, 1};
    return {c.year + 1, 1, 1};
}

void count_days(std::int64_t first, std::int64_t count) {
    CivilDate c = cal::civil_from_days(first);
    for (std::int64_t n = first; n < first + count; ++n) {
        const CivilDate got = cal::civil_from_days(n);
        ASSERT_EQ(got, c) << "day " << n;
        ASSERT_EQ(day_number(c.year, c.month, c.day), n) << c.year << '-' << c.month << '-' << c.day;
        c = next_day(c);
    }
}

TEST(Calendar, RoundTripsDayByDay) {
    // 0001-01-01 … 9999-12-31, every day, counted from 0001-01-01 (GNU date's day −719162).
    ASSERT_EQ(cal::civil_from_days(-719162), (CivilDate{1, 1, 1}));
    count_days(-719162, 2932896 + 719162 + 1);
    // Across std::chrono's range and where the 400-year cycles take over, and far beyond.
    for (const std::int64_t around : {-12'000'000LL, 11'000'000LL, -12'687'429LL, 11'248'738LL, 1'000'000'000LL,
                                      -1'000'000'000LL})
        count_days(around - 800, 1600);
}

TEST(Calendar, TodayIsTheSystemClocksDay) {
    const std::int64_t before = static_cast<std::int64_t>(std::time(nullptr)) / 86400;
    const std::int64_t today = cal::today_utc().time_since_epoch().count();
    const std::int64_t after = static_cast<std::int64_t>(std::time(nullptr)) / 86400;
    EXPECT_GE(today, before);
    EXPECT_LE(today, after);
}

}  // namespace
