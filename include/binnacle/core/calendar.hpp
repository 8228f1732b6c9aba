// binnacle/core/calendar.hpp -- the one calendar of the library: days from a civil date and back, leap
// years, the day of the year, the decimal year, Unix time ↔ Y-M-D h:m:s, ISO 8601 dates and timestamps.
//
// The calendar is the proleptic Gregorian calendar in UTC, without leap seconds (a day is 86 400 s), as
// std::chrono::sys_days counts it: day 0 is 1970-01-01. The conversions are std::chrono's
// (year_month_day ↔ sys_days), which covers the years −32767…32767; outside that range they carry on by
// whole 400-year cycles (146 097 days, the period of the Gregorian calendar), so that every day count a
// 64-bit integer holds has its date (a Unix time read from a log may be absurd, and is still written).
//
// Units: days are days since 1970-01-01 (std::chrono::sys_days); Unix time is seconds or milliseconds
// since 1970-01-01T00:00:00Z; months 1–12, days of the month 1–31, days of the year 1–366.
// g++ 12 has the <chrono> calendar but neither std::chrono::parse nor <format>: text is read by hand.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace binnacle::calendar {

/// Milliseconds in a day (86 400 000): Unix time has no leap seconds.
inline constexpr std::int64_t ms_per_day = 86'400'000;

/// The mean length of the Gregorian year, days (146 097 days / 400 years): years between two day counts.
inline constexpr double mean_year_days = 365.2425;

/// a / b rounded towards −∞ (b > 0): the day of a negative Unix time is the day before the epoch.
constexpr std::int64_t floor_div(std::int64_t a, std::int64_t b) noexcept {
    const std::int64_t q = a / b;
    return (a % b != 0 && (a < 0) != (b < 0)) ? q - 1 : q;
}

/// Whether `year` is a Gregorian leap year: divisible by 4, except the centuries not divisible by 400
/// (1900 and 2100 are not, 2000 and 2400 are). Any year, proleptic (year 0 is 1 BC and is a leap year).
constexpr bool is_leap_year(std::int64_t year) noexcept {
    return (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
}

/// The days in a year: 365, or 366 in a leap year.
constexpr int days_in_year(std::int64_t year) noexcept { return is_leap_year(year) ? 366 : 365; }

/// The days in `month` (1–12) of `year`: 28…31. A month outside 1–12 has 0 days.
constexpr unsigned days_in_month(std::int64_t year, unsigned month) noexcept {
    constexpr unsigned days[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    if (month < 1 || month > 12) return 0;
    return month == 2 && is_leap_year(year) ? 29 : days[month - 1];
}

/// A civil date: year (any, proleptic Gregorian), month 1–12, day 1–31. Not checked: see date_problem.
struct CivilDate {
    std::int64_t year = 1970;
    unsigned month = 1;
    unsigned day = 1;

    friend constexpr bool operator==(const CivilDate&, const CivilDate&) = default;
};

/// What is wrong with a date, if anything: the month outside 1–12, or the day outside the month.
enum class DateProblem { none, month, day };

/// Checks a civil date: DateProblem::month when the month is not 1–12, DateProblem::day when the day is
/// not 1…days_in_month, DateProblem::none for a real date (2024-02-29 yes, 2023-02-29 no).
constexpr DateProblem date_problem(std::int64_t year, unsigned month, unsigned day) noexcept {
    if (month < 1 || month > 12) return DateProblem::month;
    if (day < 1 || day > days_in_month(year, month)) return DateProblem::day;
    return DateProblem::none;
}

/// The day (days since 1970-01-01) of year-month-day. `month` must be 1–12; `day` is counted from the
/// first of the month, so a day past the month's end carries on into the next month (2026-02-31 is
/// 2026-03-03) and day 0 is the last day of the month before, as std::chrono's sys_days{year_month_day}
/// does for a day that is not ok(). 1970-01-01 is day 0, 2000-03-01 day 11017.
std::chrono::sys_days days_from_civil(std::int64_t year, unsigned month, std::int64_t day) noexcept;
inline std::chrono::sys_days days_from_civil(const CivilDate& date) noexcept {
    return days_from_civil(date.year, date.month, date.day);
}

/// The civil date of a day (days since 1970-01-01): day 0 is 1970-01-01, day −1 1969-12-31.
CivilDate civil_from_days(std::chrono::sys_days day) noexcept;
inline CivilDate civil_from_days(std::int64_t days_since_epoch) noexcept {
    return civil_from_days(std::chrono::sys_days{std::chrono::days{days_since_epoch}});
}

/// The day of the year of a date: 1 on 1 January, 365 (366 in a leap year) on 31 December. The date must
/// be valid (date_problem == none).
int day_of_year(const CivilDate& date) noexcept;

/// The decimal year of a date at 00:00 UTC, NOAA's convention for the geomagnetic models:
/// year + (day of year − 1) / days in the year, so 2025-01-01 is 2025.0 and 2024-07-02 is 2024.5
/// (day 184 of 366). The date must be valid.
double decimal_year(const CivilDate& date) noexcept;

/// The decimal year of an instant (Unix time, ms), continuous: year + (ms since 1 January 00:00 UTC) /
/// (ms in that year); at midnight it is decimal_year(CivilDate), so 2025-07-02T12:00Z is 2025.5.
double decimal_year(std::int64_t unix_ms) noexcept;

/// The UTC calendar fields of an instant, to the millisecond (no leap seconds: second 0–59).
struct UtcFields {
    CivilDate date;
    unsigned hour = 0, minute = 0, second = 0, millisecond = 0;
};

/// The UTC fields of a Unix time in ms: −1 is 1969-12-31T23:59:59.999Z.
UtcFields utc_fields(std::int64_t unix_ms) noexcept;

/// The Unix time (ms) of a UTC date and time: days_from_civil × 86 400 000 + hour × 3 600 000 +
/// minute × 60 000 + `ms_of_minute` (milliseconds into the minute, 0…60 000). Not checked.
constexpr std::int64_t unix_ms(std::chrono::sys_days day, std::int64_t hour, std::int64_t minute,
                               std::int64_t ms_of_minute) noexcept {
    return day.time_since_epoch().count() * ms_per_day + hour * 3'600'000 + minute * 60'000 + ms_of_minute;
}

/// The Unix time (s) of a UTC date and time of day: days_from_civil × 86 400 + h × 3600 + min × 60 + s,
/// in double precision (exact for whole seconds); `second` may be fractional, and 60.x (a leap second as
/// GNSS receivers send it) counts on into the next minute. Month 1–12, day as days_from_civil takes it.
double unix_seconds(std::int64_t year, unsigned month, std::int64_t day, int hour, int minute, double second) noexcept;

/// "YYYY-MM-DD" (the year with at least four digits).
std::string format_iso_date(const CivilDate& date);

/// "YYYY-MM-DDThh:mm:ss.mmmZ" of a Unix time in ms: 1780315200100 → "2026-06-01T12:00:00.100Z".
std::string format_iso_timestamp_ms(std::int64_t unix_ms);

/// Reads "YYYY-MM-DD" exactly (ten characters, four digits, '-', two digits, '-', two digits) into its
/// fields, without checking them (date_problem does); empty when the text has another shape.
std::optional<CivilDate> parse_iso_date(std::string_view text) noexcept;

/// Today's date in UTC (the system clock), as a day since 1970-01-01.
std::chrono::sys_days today_utc() noexcept;

/// Now in UTC (the system clock), seconds since 1970-01-01T00:00:00Z.
double now_unix_seconds() noexcept;

}  // namespace binnacle::calendar
