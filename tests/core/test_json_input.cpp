// binnacle/core/json_input.hpp: one JSON value or an InputError naming the input, never an exception of
// the parser's; duplicate keys and deep nesting refused on request.
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "binnacle/core/error.hpp"
#include "binnacle/core/json_input.hpp"

namespace {

using binnacle::InputError;
using binnacle::JsonStrictness;
using binnacle::parse_json;
using binnacle::parse_ordered_json;

/// The InputError's message for `text`, or "" when it parses.
std::string refusal(const std::string& text, const JsonStrictness& s = {}) {
    try {
        (void)parse_json(text, "ship.json", s);
        return "";
    } catch (const InputError& e) {
        return e.what();
    }
}

TEST(JsonInput, OneValueIsRead) {
    const nlohmann::json j = parse_json(R"({"a": 1.5, "b": [1, 2], "c": {"d": null}})", "x.json");
    EXPECT_EQ(j["a"].get<double>(), 1.5);
    EXPECT_EQ(j["b"].size(), 2u);
    EXPECT_TRUE(j["c"]["d"].is_null());
    // Key order kept by the ordered form.
    const nlohmann::ordered_json o = parse_ordered_json(R"({"z": 1, "a": 2})", "x.json");
    EXPECT_EQ(o.begin().key(), "z");
}

TEST(JsonInput, BadTextIsAnInputErrorNamingTheSource) {
    for (const std::string bad : {"", "{", "{\"a\": }", "{} {}", "{\"a\": 1} trailing", "[1, 2,]", "nul",
                                  "\"\xff\"", "1e99999"}) {
        const std::string msg = refusal(bad);
        EXPECT_EQ(msg.rfind("ship.json: not valid JSON (", 0), 0u) << "[" << bad << "] -> " << msg;
        EXPECT_EQ(msg.back(), ')') << msg;
        EXPECT_EQ(msg.find("json.exception"), std::string::npos) << "the parser's class tag shows: " << msg;
    }
}

TEST(JsonInput, TheParsersMessageWithoutItsTag) {
    EXPECT_EQ(refusal("1e400"), "ship.json: not valid JSON (number overflow parsing '1e400')");
    EXPECT_EQ(binnacle::json_parser_message("[json.exception.parse_error.101] parse error at line 1, column 2: x"),
              "parse error at line 1, column 2: x");
    EXPECT_EQ(binnacle::json_parser_message("no tag here"), "no tag here");
    EXPECT_EQ(binnacle::json_parser_message("[json.exception.unclosed"), "[json.exception.unclosed");
}

TEST(JsonInput, DuplicateKeysOnlyWhenAsked) {
    const std::string twice = R"({"a": 1, "b": {"c": 1, "c": 2}})";
    EXPECT_EQ(refusal(twice), "");
    JsonStrictness s;
    s.refuse_duplicate_keys = true;
    const std::string msg = refusal(twice, s);
    EXPECT_NE(msg.find("ship.json"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'c'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("the key is given twice in one object"), std::string::npos) << msg;
    // The same key in two different objects is not a repetition.
    EXPECT_EQ(refusal(R"({"a": {"c": 1}, "b": {"c": 2}})", s), "");
    EXPECT_EQ(refusal(R"([{"c": 1}, {"c": 2}])", s), "");
}

TEST(JsonInput, DeepNestingRefusedBeforeParsing) {
    JsonStrictness s;
    s.max_nesting = 4;
    s.kind = "corrector file";
    EXPECT_EQ(refusal("[[[[1]]]]", s), "");
    EXPECT_EQ(refusal("[[[[[1]]]]]", s), "ship.json: nested deeper than 4 levels: not a corrector file");
    // Brackets inside strings do not count.
    EXPECT_EQ(refusal(R"(["[[[[[[[[", "\"[[[[[["])", s), "");
    // A million '[' is refused at once, not handed to the parser.
    EXPECT_EQ(refusal(std::string(1'000'000, '['), s), "ship.json: nested deeper than 4 levels: not a corrector file");
}

TEST(JsonInput, NumberOrNullWritesOnlyFiniteNumbers) {
    // The value itself is null, not a NaN number (which dump() would also print as null).
    EXPECT_EQ(binnacle::number_or_null(1.5).dump(), "1.5");
    EXPECT_EQ(binnacle::number_or_null(-0.25).dump(), "-0.25");
    EXPECT_EQ(binnacle::number_or_null(std::numeric_limits<double>::max()).dump(), "1.7976931348623157e+308");
    EXPECT_TRUE(binnacle::number_or_null(0.0).is_number_float());
    EXPECT_TRUE(binnacle::number_or_null(std::nan("")).is_null());
    EXPECT_TRUE(binnacle::number_or_null(std::numeric_limits<double>::infinity()).is_null());
    EXPECT_TRUE(binnacle::number_or_null(-std::numeric_limits<double>::infinity()).is_null());
}

}  // namespace

namespace {

// The readers' refusal of a key they do not know (a misspelt "lamda" would otherwise leave λ at its
// default): the first such key, in the file's order, and the list of those known.
TEST(JsonInput, FindUnknownKeyNamesTheFirstUnknownKeyAndTheKnownOnes) {
    const auto j = nlohmann::ordered_json::parse(R"({"lambda": 0.9, "lamda": 0.8, "zz": 1})");
    EXPECT_FALSE(binnacle::find_unknown_key(j, {"lambda", "lamda", "zz"}).has_value());
    const auto u = binnacle::find_unknown_key(j, {"lambda", "coefficients"});
    ASSERT_TRUE(u.has_value());
    EXPECT_EQ(u->key, "lamda");
    EXPECT_EQ(u->reason, "unknown key (known: lambda, coefficients)");
    EXPECT_FALSE(binnacle::find_unknown_key(nlohmann::ordered_json::object(), {"a"}).has_value());
}

}  // namespace
