// Help that agrees with the program (issue 15, point 9): every default an option's help text states
// ("default 15", "default: an ideal compass", "default $BINNACLE_DB, else …") is read from
// `binnacle options --json` (the very descriptions `--help` prints) and checked against what the program
// does: running a command without the option must give exactly what running it with the stated value
// gives (and, where the test can, that another value changes it, so the run exercises the option). The
// record's default path is checked by where the record really lands. Every option of every command whose
// help states a default must have a check here, or an exemption that names where else it is checked, so a
// new stated default cannot go unchecked.
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <cstdlib>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "binnacle/system/process.hpp"
#include "cli_harness.hpp"

namespace binnacle::clitest {
namespace {

using nlohmann::json;

/// One stated default to check: `command` (its words) run with `base`, then with `with` added (the stated
/// default), must exit 0 both times and print the same (standard output and error, and the file `file`
/// when the command writes one). `with` empty: `option` and the number after "default" in the help text.
/// `other`, when given, added to `base` must change the output (so that the base really exercises the
/// option). `stated`: the words of the help that state it (checked to be there), when not the value.
/// `record`: a record (built in the test) copied to run.db before every run, for commands that write it.
struct DefaultCheck {
    std::string command, option;
    std::vector<std::string> base, with, other;
    std::string stated, record, file;
    bool data_dir = false;  ///< also: $BINNACLE_DATA is what the default reads (an empty one fails)
    /// Instead of base + with and base + other: these whole command lines (a default inside a value).
    std::vector<std::string> instead, instead_other;

    DefaultCheck&& instead_of(std::vector<std::string> same, std::vector<std::string> changed) && {
        instead = std::move(same), instead_other = std::move(changed);
        return std::move(*this);
    }

    DefaultCheck&& says(std::string words) && { stated = std::move(words); return std::move(*this); }
    DefaultCheck&& in(std::string rec) && { record = std::move(rec); return std::move(*this); }
    DefaultCheck&& writes(std::string name) && { file = std::move(name); return std::move(*this); }
    DefaultCheck&& reads_binnacle_data() && { data_dir = true; return std::move(*this); }
    /// What differs from run to run whatever the options (a time stamp): a regular expression, left out.
    std::string ignore;
    DefaultCheck&& ignoring(std::string re) && { ignore = std::move(re); return std::move(*this); }
};

/// Stated defaults that are checked another way, or are not a value one can pass; each with the reason.
struct Exempt {
    std::string command, option, reason;
};

const char* const kCurve = "0.3,1.0,-1.1,1.3,0.4";

/// `option` with the number the help states, against `other`.
DefaultCheck num(std::string command, std::string option, std::vector<std::string> base, std::string other = "") {
    DefaultCheck c;
    c.command = std::move(command), c.option = option, c.base = std::move(base);
    if (!other.empty()) c.other = {option, std::move(other)};
    return c;
}

/// `option VALUE` (VALUE written in the help, or `stated` there), against `option OTHER`.
DefaultCheck val(std::string command, std::string option, std::vector<std::string> base, std::string value,
                 std::string other = "") {
    DefaultCheck c = num(std::move(command), option, std::move(base), std::move(other));
    c.with = {option, std::move(value)};
    return c;
}

/// The flag `option` (its absence the stated default when the base makes it so), against `other` args.
DefaultCheck flag(std::string command, std::string option, std::vector<std::string> base, std::vector<std::string> other) {
    DefaultCheck c;
    c.command = std::move(command), c.option = option, c.base = std::move(base);
    c.with = {option};
    c.other = std::move(other);
    return c;
}

/// Today's date in UTC, YYYY-MM-DD, from the test's own clock.
std::string today() {
    const std::chrono::year_month_day d{std::chrono::floor<std::chrono::days>(std::chrono::system_clock::now())};
    char text[16];
    std::snprintf(text, sizeof text, "%04d-%02u-%02u", static_cast<int>(d.year()), static_cast<unsigned>(d.month()),
                  static_cast<unsigned>(d.day()));
    return text;
}

/// The shipped WMM files of this source tree: what the program under test reads by default.
std::string shipped_wmm() { return (examples_dir().parent_path() / "data" / "wmm").string(); }

std::vector<std::string> plus(std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

/// The first line where two outputs differ, both ways, for a message that stays short.
std::string first_difference(const std::string& a, const std::string& b) {
    std::size_t i = 0, line = 0;
    while (i < a.size() && i < b.size() && a[i] == b[i]) i++;
    const std::size_t start = std::min(a.rfind('\n', i == 0 ? 0 : i - 1) + 1, i);
    for (std::size_t k = 0; k < i; ++k) line += a[k] == '\n';
    auto until_eol = [&](const std::string& s) { return s.substr(start, std::min<std::size_t>(s.find('\n', start) - start, 200)); };
    return "line " + std::to_string(line + 1) + ": without \"" + until_eol(a) + "\", with \"" + until_eol(b) + "\"";
}

std::string fmt_args(const std::vector<std::string>& args) {
    std::string out;
    for (const std::string& a : args) out += (out.empty() ? "" : " ") + a;
    return out;
}

std::vector<DefaultCheck> checks() {
    const std::string now = today(), wmm = shipped_wmm();
    const std::vector<std::string> db{"--db", "run.db"};
    const std::vector<std::string> table{"table", "--coefficients", kCurve};
    const std::vector<std::string> analyze{"analyze", "swing.csv"};
    const std::vector<std::string> sim_ship{"simulate", "--ship", "ship.json", "--noise-deviation", "0.5", "--noise-hk", "0.01"};
    const std::vector<std::string> sim_coef{"simulate", "--coefficients", kCurve, "--noise-deviation", "0.5"};
    const std::vector<std::string> sim_nmea{"simulate", "--nmea", "short.json", "-o", "out.nmea"};
    const std::vector<std::string> accuracy{"accuracy"};
    const std::vector<std::string> nmea{"nmea", "feed.nmea", "--coefficients", kCurve, "--lambda", "0.92", "--json",
                                        "--output", "-", "--min-speed", "0"};
    const std::vector<std::string> act{"actualize", "--course", "045", "--deviation", "2.9E", "--hk-ratio", "0.951",
                                       "--lambda", "0.922", "--coefficients", "0.29,1.02,-1.13,1.28,0.35"};
    const std::vector<std::string> act_old = plus(act, {"--adjustment-date", "2019-05-01", "--date", "2026-06-01"});
    const std::vector<std::string> act_vessel = plus({"actualize", "--vessel", "9074729", "--course", "045", "--deviation",
                                                      "2.9E", "--hk-ratio", "0.951", "--date", "2027-11-20", "--dry-run"}, db);
    const std::vector<std::string> swing_rec = plus({"swing", "record", "swing.csv", "--vessel", "9074729"}, db);
    const std::vector<std::string> status = plus({"status", "--vessel", "9074729"}, db);
    const std::vector<std::string> status_dec = plus(status, {"--date", "2027-12-01"});
    const std::vector<std::string> field{"field", "--lat", "54.4", "--lon", "18.67"};
    const std::vector<std::string> field_dated = plus(field, {"--date", "2026-06-01"});
    const std::vector<std::string> sun{"sun", "--lat", "54.4", "--lon", "18.67", "--time", "2026-06-21T10:00:00Z"};
    const std::vector<std::string> o_sun{"observe", "sun", "--lat", "50N", "--lon", "5W", "--time", "2026-03-20T09:12:30Z",
                                         "--compass-bearing", "121", "--compass-course", "300", "--json"};
    const std::vector<std::string> o_amp{"observe", "amplitude", "--lat", "54°30'N", "--lon", "18°40'E", "--time",
                                         "2026-06-21T02:30Z", "--compass-bearing", "047", "--compass-course", "045", "--json"};
    const std::vector<std::string> o_line{"observe", "leading-line", "--line-bearing", "236.5", "--compass-bearing", "238.5",
                                          "--compass-course", "238", "--json"};
    const std::vector<std::string> o_marks{"observe", "leading-line", "--front", "54.405,18.6683", "--rear", "54.3992,18.6533",
                                           "--compass-bearing", "238.5", "--compass-course", "238", "--json"};
    const std::vector<std::string> o_brg{"observe", "bearing", "--lat", "54.5", "--lon", "18.7", "--object", "54.52,18.78",
                                         "--compass-bearing", "064", "--compass-course", "010", "--json"};
    const std::vector<std::string> o_ais{"observe", "bearing", "--lat", "54.5", "--lon", "18.7", "--ais", "54.52,18.78",
                                         "--compass-bearing", "064", "--compass-course", "010", "--json", "--variation", "6.9E"};
    const std::vector<std::string> o_gyro{"observe", "gyro", "--gyro-heading", "047.5", "--compass-course", "045", "--json"};
    const std::vector<std::string> o_gnss{"observe", "gnss", "--gnss-heading", "047.2", "--compass-course", "045", "--json"};
    const std::vector<std::string> o_cog{"observe", "cog", "--cog", "048", "--sog", "12.5", "--compass-course", "045", "--json"};
    const std::vector<std::string> given{"--variation", "6.9E"};
    const std::vector<std::string> by_wmm{"--variation", "WMM", "--date", "2026-05-01"};
    const std::vector<std::string> here{"--lat", "54.5", "--lon", "18.7"};
    // For --date (the date of the WMM variation): the CSV line with a note of its own, since the JSON has a
    // "date" key only for a --date given and a heading method's default note names it.
    auto csv = [](std::vector<std::string> args) {
        args.erase(std::find(args.begin(), args.end(), "--json"));
        return plus(args, {"--note", "n"});
    };
    const std::vector<std::string> lat{"latitude", "--coefficients", "0.3,1.2,-0.8,1.1,-0.2", "--lambda", "0.95", "--at",
                                       "54°21'N,18°39'E"};
    const std::vector<std::string> lat_place = plus(lat, {"--place", "33°55'S,18°25'E,-3.4,-0.9", "--date", "2026-03-01"});
    const std::vector<std::string> lat_voyage = plus(lat, {"--to", "0°,5°W", "--date", "2026-03-01"});
    const std::vector<std::string> adj{"adjust", "--lambda", "0.9", "--step", "N 343.5", "--step", "E 104.2", "--step",
                                       "S 183.0", "--step", "W 268.2", "--step", "NE 050.5 after 048.0", "--json"};
    const std::vector<std::string> corr{"correct", "--coefficients", "0.4,6.5,-4.2,3.8,0.3", "--lambda", "0.93", "--field",
                                        "18000,45000", "--correctors", "correctors.json", "--geometry", "geometry.json"};
    const std::vector<std::string> corr_at{"correct", "--record", "analysis.json", "--at", "54°21'N,18°39'E",
                                           "--correctors", "correctors.json", "--geometry", "geometry.json"};
    const std::vector<std::string> p_curve{"plot", "curve", "--swing", "swing.csv"};
    const std::vector<std::string> p_napier{"plot", "napier", "--swing", "swing.csv"};
    const std::vector<std::string> p_acc{"plot", "accuracy"};
    const std::vector<std::string> p_gnss{"plot", "gnss", "gnss_legs.csv", "--variation", "4.5E"};
    const std::vector<std::string> card = plus({"card", "--vessel", "9074729"}, db);
    const std::vector<std::string> card_svg = plus(card, {"--format", "svg", "--date", "2027-12-01"});
    const std::vector<std::string> study{"study", "single-course"};
    const std::vector<std::string> sim_gnss{"simulate", "gnss", "--current", "70,0.8"};
    const std::vector<std::string> gnss{"swing", "gnss", "legs.csv", "--variation", "4.5E"};
    const std::vector<std::string> gnss_log{"swing", "gnss", "--log", "swing.nmea", "--variation", "7E"};
    const std::vector<std::string> gnss_wmm{"swing", "gnss", "legs.csv", "--variation", "WMM", "--lat", "54.5", "--lon", "18.7"};
    const std::vector<std::string> gnss_rec = plus({"swing", "record", "legs.csv", "--gnss", "--vessel", "9074729", "--date",
                                                    "2026-05-02", "--json"}, db);
    const std::vector<std::string> gnss_rec_v = plus(gnss_rec, {"--variation", "4.5E"});
    auto reference = [&](const std::string& command, const std::vector<std::string>& base) {
        DefaultCheck c;
        c.command = command, c.option = "--reference", c.base = plus(base, {"--reference", "045,1.2E"});
        return std::move(c).instead_of(plus(base, {"--reference", "045,1.2E,0.3"}), plus(base, {"--reference", "045,1.2E,0.6"}))
            .says("default 0.3");
    };
    const std::vector<DefaultCheck> gnss_checks = {
        val("simulate gnss", "--ship", sim_gnss, "ship.json").says("the ship of examples/ship.json"),
        val("simulate gnss", "--H", sim_gnss, "17500", "18000").says("else 17500"),
        val("simulate gnss", "--Z", sim_gnss, "46000", "40000").says("else 46000"),
        num("simulate gnss", "--speed", sim_gnss, "8"),
        val("simulate gnss", "--current", {"simulate", "gnss"}, "0,0", "70,0.8"),
        num("simulate gnss", "--variation", sim_gnss, "2W"),
        val("simulate gnss", "--courses", sim_gnss, "0,45,90,135,180,225,270,315", "0,90,180,270,30"),
        num("simulate gnss", "--samples", sim_gnss, "60"),
        num("simulate gnss", "--noise", sim_gnss, "0.2"),
        num("simulate gnss", "--yaw", sim_gnss, "4"),
        num("simulate gnss", "--yaw-period", sim_gnss, "10"),
        num("simulate gnss", "--speed-sd", sim_gnss, "0.1"),
        num("simulate gnss", "--compass-sd", sim_gnss, "0.5"),
        num("simulate gnss", "--seed", sim_gnss, "2"),
        num("swing gnss", "--cog-sd", gnss, "1"),
        num("swing gnss", "--sog-sd", gnss, "0.1"),
        num("swing gnss", "--speed-sd", gnss, "0.1"),
        num("swing gnss", "--compass-sd", gnss, "0.6"),
        num("swing gnss", "--decimals", gnss, "3"),
        num("swing gnss", "--step", gnss, "10"),
        num("swing gnss", "--seed", plus(gnss, {"--monte-carlo", "20"}), "2"),
        val("swing gnss", "--m-variation", plus(gnss, {"--json"}), "0", "0.5").says("else 0"),
        val("swing gnss", "--date", gnss_wmm, now, "2029-06-01").says("today"),
        val("swing gnss", "--data-dir", plus(gnss_wmm, {"--date", "2026-05-01"}), wmm).says("see binnacle field --help").reads_binnacle_data(),
        reference("swing gnss", gnss),
        num("swing gnss", "--heading-tolerance", gnss_log, "2.5"),
        num("swing gnss", "--min-leg", gnss_log, "215"),  // the last leg lasts 211 s: dropped
        num("swing gnss", "--settle", gnss_log, "30"),
        val("swing gnss", "--compass-talker", gnss_log, "HC", "XX").says("the one with the most headings"),
        val("swing gnss", "--time", plus(gnss_log, {"--json"}), "2026-06-01T06:40:00Z", "2026-06-01T07:00:00Z")
            .says("the log's last leg"),
        num("swing record", "--cog-sd", gnss_rec_v, "1").in("compasses.db"),
        num("swing record", "--sog-sd", gnss_rec_v, "0.1").in("compasses.db"),
        num("swing record", "--speed-sd", gnss_rec_v, "0.1").in("compasses.db"),
        num("swing record", "--compass-sd", gnss_rec_v, "0.6").in("compasses.db"),
        val("swing record", "--data-dir", plus(gnss_rec, {"--variation", "WMM", "--lat", "54.5", "--lon", "18.7"}), wmm)
            .says("see binnacle field --help").reads_binnacle_data().in("compasses.db"),
        reference("swing record", gnss_rec_v).in("compasses.db"),
    };
    std::vector<DefaultCheck> all = {
        num("table", "--step", table, "10"),
        val("table", "--by", table, "compass", "magnetic"),
        num("table", "--limit", table, "1"),
        num("table", "--decimals", table, "3"),
        num("analyze", "--step", analyze, "10"),
        num("analyze", "--limit", analyze, "0.2"),
        num("analyze", "--flag-sigma", analyze, "0.5"),
        num("simulate", "--lambda", sim_coef, "0.8"),
        num("simulate", "--H", {"simulate", "--ship", "poisson.json"}, "10000"),
        num("simulate", "--Z", {"simulate", "--ship", "poisson.json"}, "10000"),
        num("simulate", "--step", sim_ship, "90"),
        num("simulate", "--seed", sim_ship, "2"),
        val("simulate", "--timestamps", {"simulate", "--nmea", "short.json", "-o", "out.nmea"}, "iso", "unix")
            .says("else iso").writes("out.nmea"),
        val("simulate", "--timestamps", {"simulate", "--nmea", "short-unix.json", "-o", "out.nmea"}, "unix", "iso")
            .says("the file's \"timestamps\"").writes("out.nmea"),
        val("simulate", "--data-dir", sim_nmea, wmm).says("else the shipped data").writes("out.nmea").reads_binnacle_data(),
        num("accuracy", "--m-delta", accuracy, "1"),
        num("accuracy", "--m-hk", accuracy, "0.05"),
        num("accuracy", "--m-h", accuracy, "0.05"),
        num("accuracy", "--m-lambda", accuracy, "0.05"),
        val("accuracy", "--coefficients", accuracy, "0,0,0,0,0", kCurve).says("default: an ideal compass, all 0"),
        num("accuracy", "--step", accuracy, "10"),
        num("accuracy", "--seed", {"accuracy", "--course", "045", "--monte-carlo", "2000", "--threads", "1"}, "2"),
        num("convert", "--variation", {"convert", "--coefficients", kCurve, "--compass", "090"}, "5E"),
        val("nmea", "--variation", nmea, "WMM", "6.9E"),
        // --output none is no --output (the service's default, packaging/etc/monitor.conf); - sends the heading.
        val("nmea", "--output", {"nmea", "feed.nmea", "--coefficients", kCurve, "--lambda", "0.92", "--json", "--min-speed", "0"},
            "none", "-").says("or none (default: not sent)"),
        // actualize
        val("actualize", "--date", plus(act, {"--adjustment-date", "2019-05-01"}), now, "2019-06-01").says("today"),
        num("actualize", "--max-age-years", act_old, "10"),
        num("actualize", "--seed", plus(act, {"--monte-carlo", "2000", "--m-delta", "0.5", "--m-hk", "0.01", "--m-h", "0.01",
                                               "--m-lambda", "0.01"}), "2"),
        val("actualize", "--compass", act_vessel, "standard", "steering").says("the standard one").in("record.db"),
        // study single-course (the default 2000 trials on four courses: about a second)
        num("study single-course", "--trials", plus(study, {"--step", "90", "--seed", "2"}), "100"),
        num("study single-course", "--seed", plus(study, {"--step", "90", "--trials", "100"}), "2"),
        num("study single-course", "--step", plus(study, {"--trials", "20"}), "30"),
        // the record
        val("compass add", "--name", plus({"compass", "add", "--vessel", "9074729", "--role", "steering"}, db), "steering",
            "aft").says("the role").in("vessel.db"),
        val("compass add", "--role", plus({"compass", "add", "--vessel", "9074729"}, db), "standard", "spare").in("vessel.db"),
        val("swing record", "--compass", plus(swing_rec, {"--date", "2026-11-28"}), "standard", "steering")
            .says("the vessel's standard compass").in("compasses.db"),
        val("swing record", "--date", plus(swing_rec, {"--compass", "standard"}), now, "2026-11-28").says("today").in("compasses.db"),
        val("status", "--date", status, now, "2027-06-01").says("today").in("record.db"),
        num("status", "--actualization-period", plus(status, {"--date", "2028-12-01"}), "2").in("record.db"),
        num("status", "--adjustment-period", plus(status, {"--date", "2028-12-01"}), "5").in("record.db"),
        num("status", "--max-prolongation",
            plus(status_dec, {"--adjustment-period", "10", "--actualization-period", "10"}), "1").in("record.db"),
        num("status", "--drift-limit", status_dec, "1").in("record.db"),
        num("status", "--accuracy-limit", status_dec, "0.01").in("record.db"),
        // field and sun
        num("field", "--height-m", field_dated, "30"),
        val("field", "--date", field, now, "2026-06-01").says("today, UTC"),
        val("field", "--data-dir", field_dated, wmm).says("else the shipped data").reads_binnacle_data(),
        num("sun", "--height-m", sun, "10000"),
        num("sun", "--variation", plus(sun, {"--compass-bearing", "150"}), "3W"),
        // observe sun
        num("observe sun", "--m-bearing", plus(o_sun, given), "1"),
        num("observe sun", "--m-time", plus(o_sun, given), "5"),
        num("observe sun", "--m-tilt", plus(o_sun, given), "1"),
        val("observe sun", "--m-variation", plus(o_sun, given), "0", "0.5").says("else 0"),
        val("observe sun", "--data-dir", plus(o_sun, {"--variation", "WMM"}), wmm).says("see binnacle field --help").reads_binnacle_data(),
        val("observe sun", "--source", plus(o_sun, given), "sun", "x").says("the method"),
        val("observe sun", "--note", plus(o_sun, given), "sun 2026-03-20T09:12:30Z 50°00.0'N 005°00.0'W", "x")
            .says("the method, the time and the position"),
        // observe amplitude
        flag("observe amplitude", "--rising", plus(o_amp, given), {"--setting"}).says("from the time"),
        num("observe amplitude", "--m-bearing", plus(o_amp, given), "1"),
        num("observe amplitude", "--m-altitude", plus(o_amp, given), "0.5"),
        val("observe amplitude", "--m-variation", plus(o_amp, given), "0", "0.5").says("else 0"),
        val("observe amplitude", "--data-dir", plus(o_amp, {"--variation", "WMM"}), wmm).says("see binnacle field --help").reads_binnacle_data(),
        val("observe amplitude", "--source", plus(o_amp, given), "sun amplitude", "x").says("the method"),
        val("observe amplitude", "--note", plus(o_amp, given), "amplitude 2026-06-21 54°30.0'N 018°40.0'E", "x")
            .says("the method, the date and the position"),
        // observe leading-line
        num("observe leading-line", "--m-line-bearing", plus(o_line, given), "0.5"),
        num("observe leading-line", "--m-bearing", plus(o_line, given), "1"),
        // 84 m off the line: more than the 50 m (or 3 × --m-own-position) a transit is trusted at, so it warns
        num("observe leading-line", "--m-own-position", plus(plus(o_marks, given), {"--lat", "54.4117", "--lon", "18.6833"}), "100"),
        num("observe leading-line", "--m-object-position", plus(o_marks, given), "20"),
        val("observe leading-line", "--m-variation", plus(o_line, given), "0", "0.5").says("else 0"),
        val("observe leading-line", "--date", csv(plus(o_marks, {"--variation", "WMM"})), now, "2029-06-01").says("today"),
        val("observe leading-line", "--data-dir", plus(o_marks, by_wmm), wmm).says("see binnacle field --help").reads_binnacle_data(),
        val("observe leading-line", "--source", plus(o_line, given), "leading line", "x").says("the method"),
        val("observe leading-line", "--note", plus(o_line, given), "leading line 236.5°", "x").says("the line's bearing"),
        val("observe leading-line", "--note", plus(o_marks, given), "leading line 54°24.3'N 018°40.1'E / 54°24.0'N 018°39.2'E",
            "x").says("its marks"),
        // observe bearing
        num("observe bearing", "--m-bearing", plus(o_brg, given), "1"),
        num("observe bearing", "--m-own-position", plus(o_brg, given), "100"),
        num("observe bearing", "--m-object-position", plus(o_brg, given), "50"),
        val("observe bearing", "--m-object-position", o_ais, "20", "50").says("20 for an AIS target"),
        val("observe bearing", "--m-variation", plus(o_brg, given), "0", "0.5").says("else 0"),
        val("observe bearing", "--date", csv(plus(o_brg, {"--variation", "WMM"})), now, "2029-06-01").says("today"),
        val("observe bearing", "--data-dir", plus(o_brg, by_wmm), wmm).says("see binnacle field --help").reads_binnacle_data(),
        val("observe bearing", "--source", plus(o_brg, given), "bearing", "x").says("the method"),
        val("observe bearing", "--source", o_ais, "AIS bearing", "x").says("the method"),
        val("observe bearing", "--note", plus(o_brg, given), "object 54°31.2'N 018°46.8'E from 54°30.0'N 018°42.0'E", "x")
            .says("the object's position and your own"),
        // observe gyro, gnss, cog
        num("observe gyro", "--gyro-error", plus(o_gyro, given), "1L"),
        num("observe gyro", "--m-compass", plus(o_gyro, given), "1"),
        num("observe gyro", "--m-reference", plus(o_gyro, given), "1"),
        val("observe gyro", "--m-variation", plus(o_gyro, given), "0", "0.5").says("else 0"),
        val("observe gyro", "--date", csv(plus(plus(o_gyro, here), {"--variation", "WMM"})), now, "2029-06-01").says("today"),
        val("observe gyro", "--data-dir", plus(plus(o_gyro, here), by_wmm), wmm).says("see binnacle field --help").reads_binnacle_data(),
        val("observe gyro", "--source", plus(o_gyro, given), "gyro", "x").says("the method"),
        val("observe gyro", "--note", plus(o_gyro, given), "gyro", "x").says("the method"),
        val("observe gyro", "--note", plus(o_gyro, {"--variation", "6.9E", "--date", "2026-05-01"}), "gyro 2026-05-01", "x")
            .says("and --date when given"),
        num("observe gnss", "--m-compass", plus(o_gnss, given), "1"),
        num("observe gnss", "--m-reference", plus(o_gnss, given), "1"),
        val("observe gnss", "--m-variation", plus(o_gnss, given), "0", "0.5").says("else 0"),
        val("observe gnss", "--date", csv(plus(plus(o_gnss, here), {"--variation", "WMM"})), now, "2029-06-01").says("today"),
        val("observe gnss", "--data-dir", plus(plus(o_gnss, here), by_wmm), wmm).says("see binnacle field --help").reads_binnacle_data(),
        val("observe gnss", "--source", plus(o_gnss, given), "GNSS heading", "x").says("the method"),
        val("observe gnss", "--note", plus(o_gnss, given), "GNSS heading", "x").says("the method"),
        num("observe cog", "--min-speed", {"observe", "cog", "--cog", "048", "--sog", "4.5", "--compass-course", "045", "--json",
                                           "--variation", "6.9E"}, "5"),
        num("observe cog", "--m-drift", plus(o_cog, given), "2"),
        num("observe cog", "--current", plus(plus(o_cog, given), {"--current", "070,0.8"}))
            .instead_of(plus(plus(o_cog, given), {"--current", "070,0.8,0.2"}),
                        plus(plus(o_cog, given), {"--current", "070,0.8,0.5"}))
            .says("default 0.2"),
        num("observe cog", "--m-leeway", plus(plus(o_cog, given), {"--current", "070,0.8"}), "2"),
        num("observe cog", "--max-current-age", plus(plus(o_cog, given), {"--current-from", "circle.json", "--time", "2026-12-22T11:00:00Z"}), "1"),
        num("observe cog", "--max-current-distance",
            plus(plus(o_cog, given), {"--current-from", "circle.json", "--time", "2026-12-22T11:00:00Z", "--lat", "54.55", "--lon", "18.7"}), "2"),
        num("observe cog", "--sog-noise", plus(o_cog, given), "1"),
        num("observe cog", "--m-compass", plus(o_cog, given), "1"),
        val("observe cog", "--m-variation", plus(o_cog, given), "0", "0.5").says("else 0"),
        val("observe cog", "--date", csv(plus(plus(o_cog, here), {"--variation", "WMM"})), now, "2029-06-01").says("today"),
        val("observe cog", "--data-dir", plus(plus(o_cog, here), by_wmm), wmm).says("see binnacle field --help").reads_binnacle_data(),
        val("observe cog", "--source", plus(o_cog, given), "COG", "x").says("the method"),
        val("observe cog", "--note", plus(o_cog, given), "COG", "x").says("the method"),
        // latitude
        val("latitude", "--place", plus(lat, {"--date", "2026-03-01", "--place", "33°55'S,18°25'E,-3.4,-0.9"}), "", "")
            .instead_of(plus(lat, {"--date", "2026-03-01", "--place", "33°55'S,18°25'E,-3.4,-0.9,2026-03-01"}),
                        plus(lat, {"--date", "2026-03-01", "--place", "33°55'S,18°25'E,-3.4,-0.9,2029-03-01"}))
            .says("the date (default --date)"),
        val("latitude", "--date", plus(lat, {"--place", "33°55'S,18°25'E,-3.4,-0.9"}), now, "2026-03-01").says("today, UTC"),
        num("latitude", "--limit", lat_place, "1"),
        num("latitude", "--change-limit", lat_voyage, "0.2"),
        num("latitude", "--step-nm", plus(lat_voyage, {"--to", "36°N,6°W"}), "600"),
        num("latitude", "--step", lat_place, "30"),
        val("latitude", "--data-dir", lat_place, wmm).says("else the shipped data").reads_binnacle_data(),
        // adjust
        val("adjust", "--plan", {"adjust", "--lambda", "0.9", "--step", "N 343.5", "--json"}, "N,E,S,W,NE,SE", "N,W,S,E,NE,SE"),
        val("adjust", "--prior", adj, "0,0,0,0,0", "0,5,-3,2,0").says("default 0,0,0,0,0"),
        val("adjust", "--spheres", adj, "fore-and-aft", "athwartship").says("the first sphere move decides"),
        // correct
        num("correct", "--target-b", corr, "0.5"),
        num("correct", "--target-c", corr, "0.5"),
        num("correct", "--target-d", corr, "0.5"),
        num("correct", "--target-j", plus(corr, {"--heeling-J", "0.5"}), "0.1"),
        val("correct", "--bar-side", plus(corr, {"--bar-length", "0.3"}), "forward", "aft").says("the present side"),
        num("correct", "--step", corr, "30"),
        num("correct", "--limit", corr, "2"),
        val("correct", "--date", corr_at, now, "2026-11-28").says("today"),
        val("correct", "--data-dir", plus(corr_at, {"--date", "2026-11-28"}), wmm).says("else the shipped data").reads_binnacle_data(),
        // plot
        num("plot curve", "--limit", p_curve, "2"),
        val("plot curve", "--title", p_curve, "Deviation curve: table fitted to swing.csv, and its observations", "x")
            .says("what it shows, and of which table"),
        val("plot curve", "--compass", plus({"plot", "curve", "--vessel", "9074729"}, db), "standard", "steering")
            .says("the vessel's only or standard compass").in("record.db"),
        val("plot napier", "--title", p_napier, "Napier diagram: table fitted to swing.csv, and its observations", "x")
            .says("what it shows, and of which table"),
        val("plot napier", "--compass", plus({"plot", "napier", "--vessel", "9074729"}, db), "standard", "steering")
            .says("the vessel's only or standard compass").in("record.db"),
        num("plot accuracy", "--m-delta", p_acc, "1"),
        num("plot accuracy", "--m-hk", p_acc, "0.05"),
        num("plot accuracy", "--m-h", p_acc, "0.05"),
        num("plot accuracy", "--m-lambda", p_acc, "0.05"),
        val("plot accuracy", "--title", p_acc, "Standard errors of ΔB and ΔC by compass course (the seed's Fig. 1)", "x")
            .says("what it shows, and of which table"),
        val("plot accuracy", "--compass", plus({"plot", "accuracy", "--vessel", "9074729"}, db), "standard", "steering")
            .says("the vessel's only or standard compass").in("record.db"),
        val("plot history", "--title", plus({"plot", "history", "--vessel", "9074729"}, db),
            "History of B and C: Example, standard compass", "x").says("what it shows, and of which table").in("record.db"),
        val("plot history", "--compass", plus({"plot", "history", "--vessel", "9074729"}, db), "standard", "steering")
            .says("the vessel's only or standard compass").in("record.db"),
        val("plot gnss", "--title", p_gnss, "GNSS swing: the velocity circle of gnss_legs.csv", "x")
            .says("what it shows, and of which legs"),
        // card
        val("card", "--compass", card_svg, "standard", "steering").says("the vessel's standard or only compass").in("record.db"),
        val("card", "--format", plus(card, {"--date", "2027-12-01"}), "pdf", "svg").says("else pdf").in("record.db")
            .ignoring(R"(/CreationDate \(D:[0-9]+Z\))"),  // the time of the run
        val("card", "--format", plus(card, {"--date", "2027-12-01", "-o", "card.svg"}), "svg", "pdf")
            .says("from -o's extension").in("record.db").writes("card.svg"),
        val("card", "--paper", card_svg, "a4", "letter").says("a4 (default)").in("record.db"),
        val("card", "--step", card_svg, "15", "10").says("15 (default").in("record.db"),
        val("card", "--date", plus(card, {"--format", "svg"}), now, "2027-12-01").says("today").in("record.db"),
    };
    all.insert(all.end(), gnss_checks.begin(), gnss_checks.end());
    return all;
}

std::vector<Exempt> exempt() {
    return {
        {"simulate", "--magnetic", "a flag: its absence is the stated default (compass courses)"},
        {"observe cog", "--time", "now is the wall clock, which moves between two runs: "
                                  "KnownCurrent.ObserveHeadingChecksTheFitBeforeUsingIt checks the age at a given time"},
        {"accuracy", "--threads", "all cores: the results do not depend on it (tests/single_course check this)"},
        {"nmea", "source", "UDP port 10110 by default: NmeaSourceSpec.ParsesWhatUsersWrite"},
        {"nmea", "--compass", "the standard compass of the vessel: the record tests (find_compass)"},
        {"nmea", "--strict-length", "a flag whose absence is the stated default (up to 164 characters, those over 82 "
                                    "counted): NmeaFraming.LongerLinesUpTo164ByDefaultCountedOver82, golden "
                                    "opt.nmea.strict-length"},
        {"latitude", "--induced-fraction", "no value gives the bracket: HelpDefaults.TheBracketIsBothEnds checks it"},
        {"serve", "--port", "a server: HelpDefaults.TheServerListensWhereItsHelpSays checks it"},
        {"serve", "--bind", "a server: HelpDefaults.TheServerListensWhereItsHelpSays checks it"},
        {"serve", "--timeout", "shown only by a command that runs 60 s: the workbench's request limits"},
        {"serve", "--jobs", "shown only by five commands at once, each long enough to queue: the workbench"},
        {"options", "COMMAND", "no words name every command: HelpDefaults.OptionsWithoutACommandListsEveryCommand"},
        {"options", "--json", "names the JSON key \"default\", states no default"},
        {"plot gnss", "--exaggeration", "no value gives the automatic choice (a largest arrow of about a tenth of the "
                                        "radius): VelocityCirclePicture.ResidualArrowsAtTheStatedExaggeration checks it"},
    };
}
/// The options of every command, from `binnacle options --json`: command → option name → description.
std::map<std::string, std::map<std::string, std::string>> described(const json& all) {
    std::map<std::string, std::map<std::string, std::string>> out;
    for (const auto& c : all)
        for (const auto& o : c.at("options")) {
            std::string name = o.at("name").get<std::string>();
            if (const auto comma = name.find(','); comma != std::string::npos) name = name.substr(comma + 1);  // -o,--output
            out[c.at("command").get<std::string>()][name] = o.at("description").get<std::string>();
        }
    return out;
}

/// Sets an environment variable for the runs of one scope (the children inherit it), then removes it.
class ScopedEnv {
public:
    ScopedEnv(const char* name, const std::string& value) : name_(name) { ::setenv(name, value.c_str(), 1); }
    ~ScopedEnv() { ::unsetenv(name_); }
    ScopedEnv(const ScopedEnv&) = delete;
    ScopedEnv& operator=(const ScopedEnv&) = delete;

private:
    const char* name_;
};

class HelpDefaults : public CliTest {
protected:
    void SetUp() override {
        CliTest::SetUp();
        ::unsetenv("BINNACLE_DATA");
        ::unsetenv("BINNACLE_DB");
        write_file("swing.csv", slurp(examples_dir() / "swing.csv"));
        write_file("gnss_legs.csv", slurp(examples_dir() / "gnss_legs.csv"));
        write_file("ship.json", slurp(examples_dir() / "ship.json"));
        // A velocity-circle fit, as swing gnss --json writes it, of 09:30 UTC at 54.5°N 18.7°E.
        write_file("circle.json", R"({"method":"gnss-velocity-circle","current":{"east_kn":0.75,"north_kn":0.27,)"
                                  R"("east_sd_kn":0.03,"north_sd_kn":0.03},"time":"2026-12-22T09:30:00Z",)"
                                  R"("position":{"lat":54.5,"lon":18.7}})");
        // The simulated swing of a ship without a gyro, as an NMEA log.
        {
            const RunResult sim = bn({"simulate", "--nmea", (examples_dir() / "voyage_gnss_swing.json").string(), "-o", "swing.nmea"});
            ASSERT_EQ(sim.exit_code, 0) << sim.describe();
        }
        // A GNSS swing's legs without cog_sd and sog_sd, so that the default errors are used.
        write_file("legs.csv", "compass_course,cog,sog\n0,10.49,6.354\n45,52.94,6.751\n90,92.27,6.731\n135,133.25,6.312\n"
                               "180,179.37,5.687\n225,228.51,5.243\n270,276.67,5.287\n315,324.25,5.731\n");
        write_file("correctors.json", slurp(examples_dir() / "correctors.json"));
        write_file("geometry.json", slurp(examples_dir() / "binnacle_geometry.json"));
        // A Poisson ship without H and Z of its own, so that --H and --Z take their defaults.
        json ship = parse_json(slurp(examples_dir() / "ship.json"), "ship.json");
        ship.erase("H");
        ship.erase("Z");
        write_file("poisson.json", ship.dump());
        // The example voyage cut to its first mile (a few thousand sentences), without and with "timestamps".
        json voyage = parse_json(slurp(examples_dir() / "voyage.json"), "voyage.json");
        voyage["waypoints"] = json::array({{{"name", "a mile north"}, {"lat", "54°25.5'N"}, {"lon", "018°42.5'E"}, {"speed_kn", 12}}});
        voyage.erase("timestamps");
        write_file("short.json", voyage.dump());
        voyage["timestamps"] = "unix";
        write_file("short-unix.json", voyage.dump());
        write_file("feed.nmea",
                   "$GPRMC,120000.00,A,5430.000,N,01840.000,E,12.0,45.0,010626,,,A*53\r\n"
                   "$HCHDG,98.3,,,12.6,W*3C\r\n"
                   "$GPRMC,120001.00,A,5430.003,N,01840.005,E,12.0,45.0,010626,,,A*51\r\n"
                   "$HCHDG,98.4,,,12.6,W*3B\r\n");
        all_ = bn_json({"options", "--json"});
    }

    /// The records the record commands start from: vessel.db (the vessel), compasses.db (and its standard
    /// and steering compasses), record.db (and the swing of examples/swing.csv on the standard one, then an
    /// actualization a year later).
    void make_records() {
        auto run = [&](const std::vector<std::string>& args) {
            const RunResult r = bn(args);
            ASSERT_EQ(r.exit_code, 0) << r.describe();
        };
        run({"vessel", "add", "--name", "Example", "--imo", "9074729", "--db", "vessel.db"});
        fs::copy_file(dir() / "vessel.db", dir() / "compasses.db");
        run({"compass", "add", "--vessel", "9074729", "--role", "standard", "--db", "compasses.db"});
        run({"compass", "add", "--vessel", "9074729", "--role", "steering", "--db", "compasses.db"});
        fs::copy_file(dir() / "compasses.db", dir() / "record.db");
        run({"swing", "record", "swing.csv", "--vessel", "9074729", "--compass", "standard", "--date", "2026-11-28", "--db",
             "record.db"});
        run({"actualize", "--vessel", "9074729", "--compass", "standard", "--course", "045", "--deviation", "2.9E",
             "--hk-ratio", "0.951", "--m-delta", "0.5", "--m-hk", "0.01", "--m-h", "0.01", "--m-lambda", "0.01",
             "--date", "2027-11-20", "--db", "record.db"});
        run({"analyze", "swing.csv", "--json", "-o", "analysis.json"});
    }

    /// One run for a check: the record restored first, the file it writes read (and removed) after.
    struct Seen {
        RunResult run;
        std::string file;
    };
    Seen run(const DefaultCheck& c, const std::vector<std::string>& args) {
        std::error_code ec;
        if (!c.record.empty()) fs::copy_file(dir() / c.record, dir() / "run.db", fs::copy_options::overwrite_existing);
        if (!c.file.empty()) fs::remove(dir() / c.file, ec);
        Seen s{bn(args), {}};
        if (!c.file.empty()) s.file = slurp(dir() / c.file);
        if (!c.ignore.empty()) {
            const std::regex re(c.ignore);
            for (std::string* text : {&s.run.out, &s.run.err, &s.file}) *text = std::regex_replace(*text, re, "");
        }
        return s;
    }

    json all_;
};

TEST_F(HelpDefaults, EveryStatedDefaultIsWhatTheProgramDoes) {
    make_records();
    const auto desc = described(all_);
    const std::regex number(R"(default:? (-?[0-9]+(\.[0-9]+)?)\b)");
    std::set<std::pair<std::string, std::string>> handled;
    const fs::path empty_data = dir() / "no-wmm";
    fs::create_directories(empty_data);
    auto check = [&](const DefaultCheck& c) {
        SCOPED_TRACE(c.command + " " + c.option + (c.stated.empty() ? "" : " (" + c.stated + ")"));
        ASSERT_TRUE(desc.count(c.command) && desc.at(c.command).count(c.option)) << "no such option";
        const std::string& text = desc.at(c.command).at(c.option);
        ASSERT_NE(text.find("default"), std::string::npos) << "the help states no default: " << text;
        std::vector<std::string> with = c.with;
        if (with.empty() && c.instead.empty()) {
            std::smatch m;
            ASSERT_TRUE(std::regex_search(text, m, number)) << "no number after \"default\": " << text;
            with = {c.option, m[1].str()};
        }
        const std::string named = !c.stated.empty() ? c.stated : with.size() > 1 ? with[1] : std::string();
        EXPECT_NE(text.find(named), std::string::npos) << "the help does not say \"" << named << "\": " << text;
        const Seen without = run(c, c.base);
        const Seen stated = run(c, c.instead.empty() ? plus(c.base, with) : c.instead);
        ASSERT_EQ(without.run.exit_code, 0) << without.run.describe();
        ASSERT_EQ(stated.run.exit_code, 0) << stated.run.describe();
        const std::string said = c.instead.empty() ? with.empty() ? "" : fmt_args(with) : fmt_args(c.instead);
        EXPECT_TRUE(without.run.out == stated.run.out && without.run.err == stated.run.err && without.file == stated.file)
            << "the help says \"" << text << "\", but " << said << " is not what the program does without it: "
            << first_difference(without.run.out + without.run.err + without.file, stated.run.out + stated.run.err + stated.file);
        const std::vector<std::string> changed = c.instead.empty() ? c.other.empty() ? c.other : plus(c.base, c.other)
                                                                   : c.instead_other;
        if (!changed.empty()) {
            const Seen o = run(c, changed);
            EXPECT_TRUE(o.run.out != without.run.out || o.run.err != without.run.err || o.file != without.file)
                << fmt_args(changed) << " should change this command's output";
        }
        if (c.data_dir) {
            EXPECT_TRUE(text.find("$BINNACLE_DATA") != std::string::npos || text.find("binnacle field --help") != std::string::npos)
                << "the help does not name $BINNACLE_DATA: " << text;
        }
        if (c.data_dir) {  // the default reads $BINNACLE_DATA first: an empty one is refused, the shipped one the same
            {
                ScopedEnv env("BINNACLE_DATA", empty_data.string());
                const Seen none = run(c, c.base);
                EXPECT_EQ(none.run.exit_code, 2) << "$BINNACLE_DATA not read: " << none.run.describe();
            }
            ScopedEnv env("BINNACLE_DATA", shipped_wmm());
            EXPECT_EQ(run(c, c.base).run.out, without.run.out) << "$BINNACLE_DATA (the shipped data)";
        }
    };
    for (const DefaultCheck& c : checks()) {
        handled.insert({c.command, c.option});
        check(c);
    }
    for (const Exempt& e : exempt()) handled.insert({e.command, e.option});
    // Every stated default of every command is checked (or exempted with its reason) above; every --db by
    // TheRecordsDefaultPathIsTheOneEveryHelpNames.
    for (const auto& [command, options] : desc) {
        for (const auto& [option, text] : options) {
            if (text.find("default") == std::string::npos || option == "--db") continue;
            EXPECT_TRUE(handled.count({command, option}))
                << command << " " << option << " states a default no test checks: \"" << text << "\"";
        }
    }
}

TEST_F(HelpDefaults, TheWmmVariationsOwnFigureIsNotZero) {
    // "--m-variation (default: WMM's own figure for WMM, else 0)": with --variation WMM the default is not 0.
    const std::vector<std::string> gyro{"observe", "gyro", "--gyro-heading", "047.5", "--compass-course", "045", "--json",
                                        "--variation", "WMM", "--lat", "54.5", "--lon", "18.7", "--date", "2026-05-01"};
    const RunResult without = bn(gyro);
    const RunResult zero = bn(plus(gyro, {"--m-variation", "0"}));
    ASSERT_EQ(without.exit_code, 0) << without.describe();
    ASSERT_EQ(zero.exit_code, 0) << zero.describe();
    EXPECT_NE(without.out, zero.out);
}

TEST_F(HelpDefaults, TheBracketIsBothEnds) {
    // latitude --induced-fraction "(default: the bracket all-permanent / all-induced)": without it, both ends
    // of the bracket are printed, and each is what --induced-fraction 0 (all permanent) and 1 (all induced) give.
    const std::vector<std::string> lat{"latitude", "--coefficients", "0.3,1.2,-0.8,1.1,-0.2", "--lambda", "0.95",
                                       "--at", "54°21'N,18°39'E", "--to", "0°,5°W", "--date", "2026-03-01"};
    const RunResult both = bn(lat);
    ASSERT_EQ(both.exit_code, 0) << both.describe();
    EXPECT_NE(both.out.find("all-permanent"), std::string::npos) << both.out;
    EXPECT_NE(both.out.find("all-induced"), std::string::npos) << both.out;
    // The destination's B and C at each end, by hand: all-permanent B, C ∝ 1/H (H 17637 nT here, 27017 nT
    // there): 1.20 · 17637/27017 = +0.78°, −0.80 · 0.6528 = −0.52°; all-induced B, C ∝ Z/H: 1.20 ·
    // (−15788/27017)/(47699/17637) = −0.26°, −0.80 · (−0.2161) = +0.17°.
    EXPECT_NE(both.out.find("B +0.78°  C -0.52°"), std::string::npos) << both.out;
    EXPECT_NE(both.out.find("B -0.26°  C +0.17°"), std::string::npos) << both.out;
    const RunResult permanent = bn(plus(lat, {"--induced-fraction", "0"}));
    const RunResult induced = bn(plus(lat, {"--induced-fraction", "1"}));
    EXPECT_NE(permanent.out.find("B +0.78°  C -0.52°"), std::string::npos) << permanent.describe();
    EXPECT_NE(induced.out.find("B -0.26°  C +0.17°"), std::string::npos) << induced.describe();
}

TEST_F(HelpDefaults, OptionsWithoutACommandListsEveryCommand) {
    // options COMMAND "(default: every command)": the same as each top-level command's listing in turn.
    const RunResult all = bn({"options"});
    ASSERT_EQ(all.exit_code, 0) << all.describe();
    std::string each;
    int commands = 0;
    for (const auto& c : all_) {
        const std::string name = c.at("command").get<std::string>();
        if (name.find(' ') != std::string::npos) continue;  // a subcommand: listed with its command
        const RunResult one = bn({"options", name});
        ASSERT_EQ(one.exit_code, 0) << one.describe();
        each += one.out;
        ++commands;
    }
    EXPECT_GE(commands, 20);
    EXPECT_EQ(all.out, each);
}

TEST_F(HelpDefaults, TheServerListensWhereItsHelpSays) {
    // serve --bind "(default 127.0.0.1 …)" and --port "(default 8080 …)": what the server says on start,
    // or, when port 8080 is taken on this machine, the port its refusal names.
    auto start = [&](std::vector<std::string> args) {
        args.insert(args.begin(), {exe_path(), "serve", "--db", (dir() / "serve.db").string()});
        system::ProcessOptions o;
        o.cwd = dir().string();
        system::ChildProcess child(args, o);
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
        while (child.err().find("listening on") == std::string::npos && child.pump(std::chrono::milliseconds(50)) &&
               std::chrono::steady_clock::now() < deadline) {
        }
        if (child.running()) child.signal(SIGTERM);
        return child.wait(std::chrono::seconds(10));
    };
    const system::ProcessResult any = start({"--port", "0"});
    EXPECT_NE(any.err.find("listening on http://127.0.0.1:"), std::string::npos) << any.err;
    const system::ProcessResult dflt = start({});
    const bool listened = dflt.err.find("listening on http://127.0.0.1:8080/") != std::string::npos;
    const bool refused = !listened && dflt.err.find("8080") != std::string::npos;
    EXPECT_TRUE(listened || refused) << dflt.err;
}

TEST_F(HelpDefaults, AHelpThatPromisesAnIdealCompassRunsWithout) {
    // `binnacle nmea LOG` without a table fails ("no table"): its help must not promise an ideal compass.
    const auto desc = described(all_);
    const RunResult no_table = bn({"nmea", "feed.nmea"});
    EXPECT_EQ(no_table.exit_code, 2) << no_table.describe();
    EXPECT_NE(no_table.err.find("no table"), std::string::npos) << no_table.err;
    for (const auto& [command, options] : desc) {
        const auto it = options.find("--coefficients");
        if (it == options.end() || it->second.find("default: an ideal compass") == std::string::npos) continue;
        SCOPED_TRACE(command);
        EXPECT_NE(command, "nmea") << "nmea needs a table";
    }
}

TEST_F(HelpDefaults, TheRecordsDefaultPathIsTheOneEveryHelpNames) {
    // Where `vessel add` really puts the record: $BINNACLE_DB, else $XDG_DATA_HOME/binnacle/binnacle.db,
    // else ~/.local/share/binnacle/binnacle.db, each tried in a clean environment.
    const fs::path home = dir() / "home";
    fs::create_directories(home);
    auto add_vessel = [&](std::vector<std::string> env) {
        env.push_back("PATH=/usr/bin:/bin");
        system::ProcessOptions o;
        o.environment = env;
        o.cwd = dir().string();
        return system::run_process({exe_path(), "vessel", "add", "--name", "Test"}, o);
    };
    EXPECT_EQ(add_vessel({"HOME=" + home.string()}).exit_code, 0);
    EXPECT_TRUE(fs::exists(home / ".local/share/binnacle/binnacle.db"));
    EXPECT_EQ(add_vessel({"HOME=" + home.string(), "XDG_DATA_HOME=" + (dir() / "xdg").string()}).exit_code, 0);
    EXPECT_TRUE(fs::exists(dir() / "xdg/binnacle/binnacle.db"));
    EXPECT_EQ(add_vessel({"HOME=" + home.string(), "XDG_DATA_HOME=" + (dir() / "xdg2").string(),
                          "BINNACLE_DB=" + (dir() / "given.db").string()})
                  .exit_code,
              0);
    EXPECT_TRUE(fs::exists(dir() / "given.db"));
    EXPECT_FALSE(fs::exists(dir() / "xdg2"));
    // Every --db help names that order and those paths.
    int seen = 0;
    for (const auto& [command, options] : described(all_)) {
        const auto it = options.find("--db");
        if (it == options.end()) continue;
        ++seen;
        for (const char* part : {"$BINNACLE_DB", "$XDG_DATA_HOME/binnacle/binnacle.db", "~/.local/share/binnacle/binnacle.db"})
            EXPECT_NE(it->second.find(part), std::string::npos) << command << " --db: \"" << it->second << "\" lacks " << part;
    }
    EXPECT_GE(seen, 15) << "the record commands, nmea among them";
}

}  // namespace
}  // namespace binnacle::clitest
