// The calendar (binnacle/core/calendar.hpp): std::chrono's civil calendar, carried on by 400-year cycles
// beyond the years std::chrono::year holds.
#include "binnacle/core/calendar.hpp"

#include <fmt/format.h>

namespace binnacle::calendar {
namespace {

constexpr std::int64_t days_per_cycle = 146'097;  // 400 Gregorian years
constexpr std::int64_t years_per_cycle = 400;

// Inside these, std::chrono::year (−32767…32767) holds the date and no cycle is taken off. The day bounds
// are well inside the days of −32767-01-01 (−12 687 428) and 32767-12-31 (11 248 737).
constexpr std::int64_t chrono_min_year = -32'000, chrono_max_year = 32'000;
constexpr std::int64_t chrono_min_day = -12'000'000, chrono_max_day = 11'000'000;

bool is_digit(char c) noexcept { return c >= '0' && c <= '9'; }

}  // namespace

std::chrono::sys_days days_from_civil(std::int64_t year, unsigned month, std::int64_t day) noexcept {
    std::int64_t cycles = 0;
    if (year < chrono_min_year || year > chrono_max_year) {
        cycles = floor_div(year, years_per_cycle);
        year -= cycles * years_per_cycle;  // 0…399
    }
    const std::chrono::year_month_day first{std::chrono::year{static_cast<int>(year)}, std::chrono::month{month},
                                            std::chrono::day{1}};
    return std::chrono::sys_days{first} + std::chrono::days{day - 1 + cycles * days_per_cycle};
}

CivilDate civil_from_days(std::chrono::sys_days day) noexcept {
    std::int64_t n = day.time_since_epoch().count();
    std::int64_t cycles = 0;
    if (n < chrono_min_day || n > chrono_max_day) {
        cycles = floor_div(n, days_per_cycle);
        n -= cycles * days_per_cycle;  // 0…146096: 1970-01-01 … 2369-12-31
    }
    const std::chrono::year_month_day ymd{std::chrono::sys_days{std::chrono::days{n}}};
    return {static_cast<int>(ymd.year()) + cycles * years_per_cycle, static_cast<unsigned>(ymd.month()),
            static_cast<unsigned>(ymd.day())};
}

int day_of_year(const CivilDate& date) noexcept {
    return static_cast<int>((days_from_civil(date) - days_from_civil(date.year, 1, 1)).count()) + 1;
}

double decimal_year(const CivilDate& date) noexcept {
    return static_cast<double>(date.year) + (day_of_year(date) - 1) / static_cast<double>(days_in_year(date.year));
}

double decimal_year(std::int64_t unix_ms) noexcept {
    const std::int64_t year = civil_from_days(floor_div(unix_ms, ms_per_day)).year;
    const std::int64_t jan1 = days_from_civil(year, 1, 1).time_since_epoch().count() * ms_per_day;
    const double year_ms = static_cast<double>(days_in_year(year)) * static_cast<double>(ms_per_day);
    return static_cast<double>(year) + static_cast<double>(unix_ms - jan1) / year_ms;
}

UtcFields utc_fields(std::int64_t unix_ms) noexcept {
    const std::int64_t days = floor_div(unix_ms, ms_per_day);
    const auto ms_of_day = static_cast<std::uint64_t>(unix_ms - days * ms_per_day);
    UtcFields f;
    f.date = civil_from_days(days);
    f.hour = static_cast<unsigned>(ms_of_day / 3'600'000);
    f.minute = static_cast<unsigned>(ms_of_day / 60'000 % 60);
    f.second = static_cast<unsigned>(ms_of_day / 1000 % 60);
    f.millisecond = static_cast<unsigned>(ms_of_day % 1000);
    return f;
}

double unix_seconds(std::int64_t year, unsigned month, std::int64_t day, int hour, int minute, double second) noexcept {
    const std::int64_t days = days_from_civil(year, month, day).time_since_epoch().count();
    return static_cast<double>(days) * 86400.0 + hour * 3600.0 + minute * 60.0 + second;
}

std::string format_iso_date(const CivilDate& date) {
    return fmt::format("{:04d}-{:02d}-{:02d}", date.year, date.month, date.day);
}

std::string format_iso_timestamp_ms(std::int64_t unix_ms) {
    const UtcFields f = utc_fields(unix_ms);
    return fmt::format("{:04d}-{:02d}-{:02d}T{:02d}:{:02d}:{:02d}.{:03d}Z", f.date.year, f.date.month, f.date.day,
                       f.hour, f.minute, f.second, f.millisecond);
}

std::optional<CivilDate> parse_iso_date(std::string_view s) noexcept {
    if (s.size() != 10 || s[4] != '-' || s[7] != '-') return std::nullopt;
    for (const std::size_t i : {0u, 1u, 2u, 3u, 5u, 6u, 8u, 9u})
        if (!is_digit(s[i])) return std::nullopt;
    const auto d = [&](std::size_t i) { return static_cast<unsigned>(s[i] - '0'); };
    return CivilDate{d(0) * 1000 + d(1) * 100 + d(2) * 10 + d(3), d(5) * 10 + d(6), d(8) * 10 + d(9)};
}

std::chrono::sys_days today_utc() noexcept {
    return std::chrono::floor<std::chrono::days>(std::chrono::system_clock::now());
}

double now_unix_seconds() noexcept {
    return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace binnacle::calendar
