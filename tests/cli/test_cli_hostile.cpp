// binnacle CLI under hostile input. Every case must be refused the same way:
//   * exit status 2 (not a crash: no signal, no status ≥ 128, no sanitizer report);
//   * exactly one line on stderr, starting "binnacle: ", naming the input and, where the input has lines,
//     the line number and the field;
//   * the line holds no raw control character, bidirectional control or byte that is not UTF-8 (input it
//     quotes is shown escaped: \x1b, \u202e, \xff);
//   * nothing on stdout (no JSON);
//   * with -o out.csv nothing is written: a missing out.csv stays missing, an existing one unchanged, and
//     no temporary file is left in the directory.
#include <functional>
#include <optional>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "cli_harness.hpp"

namespace binnacle::clitest {
namespace {

struct Hostile {
    std::string name;
    /// Files written to the test directory before the run: name and a generator of the contents
    /// (generated lazily, so that listing the tests does not build 10 MB strings).
    std::vector<std::pair<std::string, std::function<std::string()>>> files;
    std::vector<std::string> dirs;  ///< directories created in the test directory
    std::vector<std::string> args;
    std::function<std::string()> input;  ///< standard input; empty: /dev/null
    /// The stderr line must contain each of these (the input's name, "name:line", the field).
    std::vector<std::string> mentions;
};

void PrintTo(const Hostile& h, std::ostream* os) { *os << h.name; }

std::function<std::string()> text(std::string s) {
    return [s = std::move(s)] { return s; };
}

std::string random_bytes(std::size_t n, unsigned seed) {
    std::mt19937 rng(seed);
    std::string s(n, '\0');
    for (auto& c : s) c = static_cast<char>(rng() & 0xFF);
    for (std::size_t i = 0; i < n; i += 97) s[i] = '\0';  // NULs for certain, the first byte among them
    return s;
}

const std::string kHeader = "compass_course,deviation,hk_ratio\n";
const std::string kSwing8 = "compass_course,deviation\n0,1\n45,2\n90,1\n135,0\n180,1\n225,1\n270,1\n315,0\n";
constexpr std::size_t kTenMB = 10u << 20;

std::string ship_path() { return (examples_dir() / "ship.json").string(); }

Hostile make(std::string name, std::vector<std::pair<std::string, std::function<std::string()>>> files,
             std::vector<std::string> dirs, std::vector<std::string> args, std::function<std::string()> input,
             std::vector<std::string> mentions) {
    return Hostile{std::move(name), std::move(files), std::move(dirs), std::move(args), std::move(input),
                   std::move(mentions)};
}

std::vector<Hostile> cases() {
    std::vector<Hostile> c;
    auto add = [&](Hostile h) { c.push_back(std::move(h)); };

    // ---- swing CSV (analyze; table and convert read the same files) --------------------------------
    add(make("MissingHeader", {{"nohdr.csv", text("000,1.5\n045,2\n090,1\n135,0\n180,1\n")}}, {},
         {"analyze", "nohdr.csv", "--json"}, {}, {"nohdr.csv:1"}));
    add(make("HeaderWithoutDeviation", {{"bad.csv", text("compass_course,hk_ratio\n0,0.9\n")}}, {},
         {"analyze", "bad.csv", "--json"}, {}, {"bad.csv:1", "deviation"}));
    add(make("UnknownColumn", {{"bad.csv", text("compass_course,deviation,colour\n0,1,red\n")}}, {},
         {"analyze", "bad.csv", "--json"}, {}, {"bad.csv:1", "colour"}));
    add(make("TextInDeviation", {{"bad.csv", text("compass_course,deviation\n000,1.5\n045,abc\n")}}, {},
         {"analyze", "bad.csv", "--json"}, {}, {"bad.csv:3", "'deviation'", "abc"}));
    add(make("TextInCourse", {{"bad.csv", text("compass_course,deviation\n000,1.5\nnorthish,2\n")}}, {},
         {"analyze", "bad.csv", "--json"}, {}, {"bad.csv:3", "'compass_course'", "northish"}));
    add(make("TextInHkRatio", {{"bad.csv", text(kHeader + "000,1.5,0.9\n045,2,abc\n")}}, {},
         {"analyze", "bad.csv", "--json"}, {}, {"bad.csv:3", "'hk_ratio'", "abc"}));
    add(make("NanDeviation", {{"bad.csv", text("compass_course,deviation\n000,1.5\n045,nan\n")}}, {},
         {"analyze", "bad.csv", "--json"}, {}, {"bad.csv:3", "'deviation'"}));
    add(make("NanCourse", {{"bad.csv", text("compass_course,deviation\n000,1.5\nNaN,2\n")}}, {},
         {"analyze", "bad.csv", "--json"}, {}, {"bad.csv:3", "'compass_course'"}));
    add(make("NanHkRatio", {{"bad.csv", text(kHeader + "000,1.5,0.9\n045,2,nan\n")}}, {},
         {"analyze", "bad.csv", "--json"}, {}, {"bad.csv:3", "'hk_ratio'"}));
    add(make("InfHkRatio", {{"bad.csv", text(kHeader + "000,1.5,inf\n")}}, {},
         {"analyze", "bad.csv", "--json"}, {}, {"bad.csv:2", "'hk_ratio'"}));
    add(make("OverflowingHkRatio", {{"bad.csv", text(kHeader + "000,1.5,1e999\n")}}, {},
         {"analyze", "bad.csv", "--json"}, {}, {"bad.csv:2", "'hk_ratio'"}));
    add(make("InfDeviation", {{"bad.csv", text("compass_course,deviation\n000,-inf\n")}}, {},
         {"analyze", "bad.csv", "--json"}, {}, {"bad.csv:2", "'deviation'"}));
    add(make("WrongFieldCount", {{"bad.csv", text("compass_course,deviation\n0,1\n45,2,3\n")}}, {},
         {"analyze", "bad.csv", "--json"}, {}, {"bad.csv:3"}));
    add(make("EmptyFile", {{"empty.csv", text("")}}, {}, {"analyze", "empty.csv", "--json"}, {}, {"empty.csv"}));
    add(make("OnlyComments", {{"c.csv", text("# a comment\n\n   \n# another\n")}}, {}, {"analyze", "c.csv", "--json"}, {},
         {"c.csv"}));
    add(make("HeaderOnly", {{"h.csv", text(kHeader)}}, {}, {"analyze", "h.csv", "--json"}, {}, {"h.csv"}));
    add(make("TenMegabyteSingleLine", {{"long.csv", [] { return std::string(kTenMB, '7'); }}}, {},
         {"analyze", "long.csv", "--json"}, {}, {"long.csv:1"}));
    add(make("TenMegabyteLineAfterHeader",
         {{"long.csv", [] { return kHeader + "0,1,0.9\n" + std::string(kTenMB, '1') + ",2,0.9\n"; }}}, {},
         {"analyze", "long.csv", "--json"}, {}, {"long.csv:3"}));
    add(make("TenMegabyteSingleLineOnStdin", {}, {}, {"analyze", "-", "--json"},
         [] { return std::string(kTenMB, 'x'); }, {"stdin:1"}));
    add(make("BinaryGarbage", {{"garbage.bin", [] { return random_bytes(64 * 1024, 20261128); }}}, {},
         {"analyze", "garbage.bin", "--json"}, {}, {"garbage.bin:1"}));
    add(make("BinaryGarbageAfterHeader",
         {{"garbage.csv", [] { return kHeader + "0,1,0.9\n" + random_bytes(64 * 1024, 7); }}}, {},
         {"analyze", "garbage.csv", "--json"}, {}, {"garbage.csv:3"}));
    add(make("BinaryGarbageOnStdin", {}, {}, {"analyze", "-", "--json"}, [] { return random_bytes(64 * 1024, 99); },
         {"stdin:1"}));
    add(make("FourDistinctHeadings",
         {{"four.csv", text("compass_course,deviation\n0,1\n90,2\n180,1\n270,3\n0,1.1\n90.2,2.1\n")}}, {},
         {"analyze", "four.csv", "--json"}, {}, {"four.csv"}));
    add(make("HeadingsInAHalfCircle",
         {{"half.csv", text("compass_course,deviation\n0,1\n30,2\n60,1\n90,3\n120,1.1\n150,1\n170,0.5\n")}}, {},
         {"analyze", "half.csv", "--json"}, {}, {"half.csv"}));
    add(make("HkRatioZero", {{"hk0.csv", text(kHeader + "0,1,0.9\n45,2,0\n90,1,0.9\n")}}, {},
         {"analyze", "hk0.csv", "--json"}, {}, {"hk0.csv:3", "'hk_ratio'"}));
    add(make("HkRatioNegative", {{"hk.csv", text(kHeader + "0,1,-0.9\n")}}, {}, {"analyze", "hk.csv", "--json"}, {},
         {"hk.csv:2", "'hk_ratio'"}));
    add(make("UnphysicalFit",
         {{"wild.csv", text("compass_course,deviation\n0,170\n45,-170\n90,90\n135,-90\n180,179\n225,0\n270,-179\n"
                            "315,10\n")}},
         {}, {"analyze", "wild.csv", "--json"}, {}, {"wild.csv:5"}));
    add(make("NonExistentFile", {}, {}, {"analyze", "missing.csv", "--json"}, {}, {"missing.csv"}));
    add(make("DirectoryAsInput", {}, {"adir"}, {"analyze", "adir", "--json"}, {}, {"adir"}));
    add(make("TableOfGarbageOnStdin", {}, {}, {"table", "-", "--json"}, text("000,1\n045,2\n"), {"stdin:1"}));
    add(make("TableOfMissingFile", {}, {}, {"table", "missing.json", "--json"}, {}, {"missing.json"}));
    add(make("TableOfDirectory", {}, {"adir"}, {"table", "adir", "--json"}, {}, {"adir"}));
    add(make("ConvertOfNanSwing", {{"bad.csv", text("compass_course,deviation\n000,1.5\n045,nan\n")}}, {},
         {"convert", "bad.csv", "--compass", "10", "--json"}, {}, {"bad.csv:3", "'deviation'"}));

    // ---- analysis JSON read by table / convert -----------------------------------------------------
    add(make("AnalysisJsonInvalid", {{"a.json", text("{\"coefficients\": {\"A\": 1,")}}, {}, {"table", "a.json", "--json"},
         {}, {"a.json"}));
    add(make("AnalysisJsonWithoutCoefficients", {{"a.json", text("{\"lambda\": 0.9}")}}, {},
         {"table", "a.json", "--json"}, {}, {"a.json", "coefficients"}));
    add(make("AnalysisJsonCoefficientNotANumber",
         {{"a.json", text(R"({"coefficients": {"A": 1, "B": "x", "C": 0, "D": 0, "E": 0}})")}}, {},
         {"table", "a.json", "--json"}, {}, {"a.json", "coefficients.B"}));
    add(make("AnalysisJsonNumberOverflow",
         {{"a.json", text(R"({"coefficients": {"A": 1, "B": 2, "C": 0, "D": 0, "E": 1e400}})")}}, {},
         {"table", "a.json", "--json"}, {}, {"a.json"}));

    // ---- --coefficients ----------------------------------------------------------------------------
    for (const std::string sub : {"table", "convert", "simulate"}) {
        add(make("FourCoefficients_" + sub, {}, {}, {sub, "--coefficients", "0.5,6,-4,2"}, {}, {"--coefficients", "got 4"}));
        add(make("CoefficientX_" + sub, {}, {}, {sub, "--coefficients", "x"}, {}, {"--coefficients", "\"x\""}));
    }
    add(make("CoefficientNan", {}, {}, {"table", "--coefficients", "0.5,6,nan,2,0.3", "--json"}, {}, {"--coefficients"}));
    add(make("CoefficientEmpty", {}, {}, {"table", "--coefficients", "0.5,,-4,2,0.3", "--json"}, {}, {"--coefficients"}));
    add(make("CoefficientSignAndLetter", {}, {}, {"table", "--coefficients=-0.5E,6,-4,2,0.3", "--json"}, {},
         {"--coefficients", "ambiguous"}));
    add(make("EightCoefficients", {}, {}, {"table", "--coefficients", "1,2,3,4,5,6,7,8", "--json"}, {},
         {"--coefficients", "got 8"}));
    add(make("UnphysicalCoefficients", {}, {}, {"table", "--coefficients", "0,80,0,0,0", "--json"}, {},
         {"--coefficients"}));

    // ---- table --step ------------------------------------------------------------------------------
    add(make("TableStep7", {}, {}, {"table", "--coefficients", "0.5,6,-4,2,0.3", "--step", "7", "--json"}, {}, {"step"}));
    add(make("TableStepZero", {}, {}, {"table", "--coefficients", "0.5,6,-4,2,0.3", "--step", "0", "--json"}, {}, {"step"}));
    add(make("TableStepNegative", {}, {}, {"table", "--coefficients", "0.5,6,-4,2,0.3", "--step=-15", "--json"}, {},
         {"step"}));
    add(make("TableStepTiny", {}, {}, {"table", "--coefficients", "0.5,6,-4,2,0.3", "--step", "1e-300", "--json"}, {},
         {"step"}));
    add(make("SimulateStep7", {}, {}, {"simulate", "--coefficients", "0.5,6,-4,2,0.3", "--step", "7"}, {}, {"--step"}));

    // ---- convert courses and variation -------------------------------------------------------------
    add(make("ConvertCompass400", {}, {}, {"convert", "--coefficients", "0.5,6,-4,2,0.3", "--compass", "400", "--json"}, {},
         {"--compass", "400"}));
    add(make("ConvertMagnetic361", {}, {}, {"convert", "--coefficients", "0.5,6,-4,2,0.3", "--magnetic", "361"}, {},
         {"--magnetic", "361"}));
    add(make("ConvertTrueNegative", {}, {}, {"convert", "--coefficients", "0.5,6,-4,2,0.3", "--true=-5"}, {},
         {"--true", "-5"}));
    add(make("ConvertCompassText", {}, {}, {"convert", "--coefficients", "0.5,6,-4,2,0.3", "--compass", "north"}, {},
         {"--compass", "north"}));
    add(make("ConvertVariation3Q", {}, {},
         {"convert", "--coefficients", "0.5,6,-4,2,0.3", "--compass", "045", "--variation", "3Q", "--json"}, {},
         {"--variation", "3Q"}));
    add(make("ConvertVariationSignAndLetter", {}, {},
         {"convert", "--coefficients", "0.5,6,-4,2,0.3", "--compass", "045", "--variation=-3W"}, {},
         {"--variation", "-3W"}));
    add(make("ConvertVariationOutOfRange", {}, {},
         {"convert", "--coefficients", "0.5,6,-4,2,0.3", "--compass", "045", "--variation", "181E"}, {},
         {"--variation", "181E"}));

    // ---- simulate --ship ---------------------------------------------------------------------------
    add(make("ShipInvalidJson", {{"ship.json", text("{\"a\": 0.1,")}}, {}, {"simulate", "--ship", "ship.json"}, {},
         {"ship.json"}));
    add(make("ShipNotAnObject", {{"ship.json", text("[0.1, 0.2]")}}, {}, {"simulate", "--ship", "ship.json"}, {},
         {"ship.json"}));
    add(make("ShipUnknownKey", {{"ship.json", text(R"({"a": -0.05, "colour": "grey"})")}}, {},
         {"simulate", "--ship", "ship.json"}, {}, {"ship.json", "'colour'"}));
    add(make("ShipUnknownKeyInCoefficients",
         {{"ship.json", text(R"({"coefficients": {"A": 1, "B": 2, "C": 3, "D": 1, "E": 0, "F": 9}, "lambda": 0.9})")}},
         {}, {"simulate", "--ship", "ship.json"}, {}, {"ship.json", "F"}));
    add(make("ShipNumberAsString", {{"ship.json", text(R"({"a": "-0.05"})")}}, {}, {"simulate", "--ship", "ship.json"}, {},
         {"ship.json", "'a'"}));
    add(make("ShipLambdaZero",
         {{"ship.json", text(R"({"coefficients": {"A": 1, "B": 2, "C": 3, "D": 1, "E": 0}, "lambda": 0})")}}, {},
         {"simulate", "--ship", "ship.json"}, {}, {"ship.json", "'lambda'"}));
    add(make("ShipLambdaNegative",
         {{"ship.json", text(R"({"coefficients": {"A": 1, "B": 2, "C": 3, "D": 1, "E": 0}, "lambda": -0.9})")}}, {},
         {"simulate", "--ship", "ship.json"}, {}, {"ship.json", "'lambda'"}));
    add(make("ShipPoissonLambdaNotPositive", {{"ship.json", text(R"({"a": -1.2, "e": -0.8})")}}, {},
         {"simulate", "--ship", "ship.json"}, {}, {"ship.json"}));
    add(make("ShipLambdaTiny",
         {{"ship.json", text(R"({"coefficients": {"A": 1, "B": 2, "C": 3, "D": 1, "E": 0}, "lambda": 1e-300})")}}, {},
         {"simulate", "--ship", "ship.json"}, {}, {"ship.json"}));
    add(make("ShipNumberOverflow", {{"ship.json", text(R"({"a": 1e400})")}}, {}, {"simulate", "--ship", "ship.json"}, {},
         {"ship.json"}));
    add(make("ShipMissingFile", {}, {}, {"simulate", "--ship", "noship.json"}, {}, {"noship.json"}));
    add(make("ShipDirectory", {}, {"adir"}, {"simulate", "--ship", "adir"}, {}, {"adir"}));
    add(make("ShipAndCoefficientsBoth", {}, {}, {"simulate", "--ship", ship_path(), "--coefficients", "1,2,3,4,5"}, {},
         {"--coefficients"}));

    // ---- input quoted in the message: shown escaped (issue 15, item 7) -------------------------------
    // The escapes expected are written out by hand (docs/architecture.md, "Text from outside").
    add(make("EscapeSequenceInHeader",
         {{"esc.csv", text("compass_course,deviation,\x1b[31mred\x1b[0m\n0,1,2\n")}}, {},
         {"analyze", "esc.csv", "--json"}, {}, {"esc.csv:1", "\"\\x1b[31mred\\x1b[0m\""}));
    add(make("LoneFFByteInHeader", {{"ff.csv", text("compass_course,deviation,x\xFFy\n0,1,2\n")}}, {},
         {"analyze", "ff.csv", "--json"}, {}, {"ff.csv:1", "\"x\\xffy\""}));
    add(make("BidiOverrideInHeader",
         {{"rlo.csv", text("compass_course,deviation,ab\xE2\x80\xAE" "cd\n0,1,2\n")}}, {},
         {"analyze", "rlo.csv", "--json"}, {}, {"rlo.csv:1", "\"ab\\u202ecd\""}));
    add(make("C1ControlInHeader", {{"c1.csv", text("compass_course,deviation,\xC2\x9B" "2J\n0,1,2\n")}}, {},
         {"analyze", "c1.csv", "--json"}, {}, {"c1.csv:1", "\\u009b2J"}));
    add(make("EscapeSequenceInDeviation", {{"d.csv", text("compass_course,deviation\n0,1\x1b]0;owned\x07\n")}}, {},
         {"analyze", "d.csv", "--json"}, {}, {"d.csv:2", "'deviation'", "1\\x1b]0;owned\\x07"}));
    add(make("EscapeSequenceInFileName", {}, {}, {"analyze", "no\x1b[2Jsuch.csv", "--json"}, {},
         {"no\\x1b[2Jsuch.csv"}));
    add(make("BidiIsolateInJsonKey", {{"ship.json", text("{\"a\": -0.1, \"X\xE2\x81\xA6\": 1}")}}, {},
         {"simulate", "--ship", "ship.json"}, {}, {"ship.json", "field 'X\\u2066'"}));
    add(make("EscapeSequenceInCoefficients", {}, {}, {"table", "--coefficients", "0.5,\x1b[2J,-4,2,0.3", "--json"}, {},
         {"--coefficients", "\\x1b[2J"}));
    add(make("EscapeSequenceInUnknownOption", {}, {}, {"table", "--st\x1b[2Jep", "5"}, {}, {"--st\\x1b[2Jep"}));
    add(make("InvalidUtf8InOptionValue", {}, {}, {"table", "--step", "1\xC3"}, {}, {"1\\xc3"}));
    return c;
}

/// What is unsafe in a message on a terminal, found by the test's own rules (not by the code under test):
/// a C0 control but the final newline, DEL, a byte that is not UTF-8 (checked by lead and continuation
/// bytes only: every case here is caught by that), a C1 control as UTF-8 (C2 80–C2 9F), a bidirectional
/// control (D8 9C; E2 80 8E/8F; E2 80 AA–AE; E2 81 A6–A9). Empty when none.
std::string unsafe_in(const std::string& err) {
    const auto* b = reinterpret_cast<const unsigned char*>(err.data());
    const std::size_t n = err.size();
    for (std::size_t i = 0; i < n; ++i) {
        const unsigned c = b[i];
        if ((c < 0x20 && !(c == '\n' && i + 1 == n)) || c == 0x7F) return "a raw control byte at " + std::to_string(i);
        if (c < 0x80) continue;
        const std::size_t len = c >= 0xC2 && c <= 0xDF ? 2 : c >= 0xE0 && c <= 0xEF ? 3 : c >= 0xF0 && c <= 0xF4 ? 4 : 0;
        if (len == 0 || i + len > n) return "a byte that is not UTF-8 at " + std::to_string(i);
        for (std::size_t k = 1; k < len; ++k)
            if ((b[i + k] & 0xC0u) != 0x80u) return "a byte that is not UTF-8 at " + std::to_string(i);
        if (c == 0xC2 && b[i + 1] <= 0x9F) return "a raw C1 control at " + std::to_string(i);
        if ((c == 0xD8 && b[i + 1] == 0x9C) || (c == 0xE2 && b[i + 1] == 0x80 && (b[i + 2] == 0x8E || b[i + 2] == 0x8F)) ||
            (c == 0xE2 && b[i + 1] == 0x80 && b[i + 2] >= 0xAA && b[i + 2] <= 0xAE) ||
            (c == 0xE2 && b[i + 1] == 0x81 && b[i + 2] >= 0xA6 && b[i + 2] <= 0xA9))
            return "a raw bidirectional control at " + std::to_string(i);
        i += len - 1;
    }
    return {};
}

class HostileInput : public CliTest, public ::testing::WithParamInterface<Hostile> {
protected:
    /// Runs one variant and checks the contract; `files_ok` checks the directory afterwards and returns
    /// what is wrong with it. Every violation fails the test.
    void run_variant(const Hostile& h, const std::vector<std::string>& args, const std::string& label,
                     const std::function<std::vector<std::string>()>& files_ok) {
        std::optional<std::string> input;
        if (h.input) input = h.input();
        const RunResult r = bn(args, input);
        std::vector<std::string> failures;
        if (!(r.exited && r.exit_code == 2)) failures.push_back("exit status is not 2");
        if (!r.out.empty()) failures.push_back("something on stdout");
        if (count_lines(r.err) != 1 || r.err.empty() || r.err.back() != '\n')
            failures.push_back("stderr is not exactly one line");
        if (r.err.rfind("binnacle: ", 0) != 0) failures.push_back("stderr does not start with \"binnacle: \"");
        if (const std::string u = unsafe_in(r.err); !u.empty()) failures.push_back("stderr holds " + u);
        for (const auto& m : h.mentions)
            if (r.err.find(m) == std::string::npos) failures.push_back("stderr does not mention \"" + m + "\"");
        for (const auto& f : files_ok()) failures.push_back(f);
        for (const auto& f : failures) ADD_FAILURE() << label << ": " << f << "\n" << r.describe();
    }
};

TEST_P(HostileInput, RefusedCleanlyWithNothingWritten) {
    const Hostile& h = GetParam();
    for (const auto& [name, make] : h.files) write_file(name, make());
    for (const auto& d : h.dirs) fs::create_directory(dir() / d);
    // 1. As given: nothing written anywhere.
    const auto before = listing();
    run_variant(h, h.args, "plain", [&] {
        return listing() == before ? std::vector<std::string>{} : std::vector<std::string>{"a file was written"};
    });

    // 2. With -o out.csv, no such file yet: it must not appear, nor any temporary file.
    std::vector<std::string> with_o = h.args;
    with_o.insert(with_o.end(), {"-o", "out.csv"});
    run_variant(h, with_o, "-o out.csv (absent)", [&] {
        std::vector<std::string> v;
        if (fs::exists(dir() / "out.csv")) v.push_back("out.csv was created");
        if (listing() != before) v.push_back("the directory changed (a temporary file left behind?)");
        fs::remove(dir() / "out.csv");
        return v;
    });

    // 3. With -o out.csv over an existing file: left unchanged.
    const std::string sentinel = "compass_course,deviation\n0,1.5\n# keep me\n";
    write_file("out.csv", sentinel);
    const auto before_existing = listing();
    run_variant(h, with_o, "-o out.csv (existing)", [&] {
        std::vector<std::string> v;
        if (read_file("out.csv") != sentinel) v.push_back("the existing out.csv was changed");
        if (listing() != before_existing) v.push_back("the directory changed (a temporary file left behind?)");
        return v;
    });
}

INSTANTIATE_TEST_SUITE_P(Cli, HostileInput, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Hostile>& p) { return p.param.name; });

}  // namespace
}  // namespace binnacle::clitest
