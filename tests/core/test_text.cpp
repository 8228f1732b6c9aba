// quote_input and find_unsafe_character (binnacle/core/text.hpp): hand-written byte strings and the
// escapes expected of them, written out here (not computed by the code under test).
#include <gtest/gtest.h>

#include <string>

#include "binnacle/core/error.hpp"
#include "binnacle/core/text.hpp"

using binnacle::find_unsafe_character;
using binnacle::InputError;
using binnacle::quote_input;

TEST(QuoteInput, PlainTextAndValidUtf8StayAsTheyAre) {
    EXPECT_EQ(quote_input("compass_course"), "compass_course");
    EXPECT_EQ(quote_input(""), "");
    EXPECT_EQ(quote_input("\xC3\x98stersund"), "\xC3\x98stersund");                   // Østersund
    EXPECT_EQ(quote_input("3\xC2\xB0" "30'E"), "3\xC2\xB0" "30'E");                    // 3°30'E
    EXPECT_EQ(quote_input("\xD0\x9C\xD0\xB8\xD1\x80"), "\xD0\x9C\xD0\xB8\xD1\x80");    // Мир
    EXPECT_EQ(quote_input("\xE2\x80\x94 \xF0\x9F\xA7\xAD"), "\xE2\x80\x94 \xF0\x9F\xA7\xAD");  // — 🧭
    EXPECT_EQ(quote_input("a\\x1b"), "a\\x1b");  // a backslash is not escaped
}

TEST(QuoteInput, C0ControlsAndDel) {
    EXPECT_EQ(quote_input("\x1b[31mred"), "\\x1b[31mred");
    EXPECT_EQ(quote_input(std::string("a\0b", 3)), "a\\x00b");
    EXPECT_EQ(quote_input("\x07\x08\x7f"), "\\x07\\x08\\x7f");
    EXPECT_EQ(quote_input("a\tb\nc\rd"), "a\\tb\\nc\\rd");
    EXPECT_EQ(quote_input("\x1b]0;title\x07"), "\\x1b]0;title\\x07");
}

TEST(QuoteInput, C1ControlsEncodedInUtf8) {
    EXPECT_EQ(quote_input("x\xC2\x85y"), "x\\u0085y");  // NEL
    EXPECT_EQ(quote_input("\xC2\x9B" "31m"), "\\u009b31m");  // CSI
    EXPECT_EQ(quote_input("\xC2\x80\xC2\x9F\xC2\xA0"), "\\u0080\\u009f\xC2\xA0");  // U+00A0 is not a control
}

TEST(QuoteInput, BidirectionalControls) {
    EXPECT_EQ(quote_input("abc\xE2\x80\xAE" "def"), "abc\\u202edef");  // RIGHT-TO-LEFT OVERRIDE
    EXPECT_EQ(quote_input("\xE2\x80\xAA\xE2\x80\xAB\xE2\x80\xAC\xE2\x80\xAD"), "\\u202a\\u202b\\u202c\\u202d");
    EXPECT_EQ(quote_input("\xE2\x81\xA6\xE2\x81\xA7\xE2\x81\xA8\xE2\x81\xA9"), "\\u2066\\u2067\\u2068\\u2069");
    EXPECT_EQ(quote_input("\xE2\x80\x8E\xE2\x80\x8F"), "\\u200e\\u200f");
    EXPECT_EQ(quote_input("\xD8\x9C"), "\\u061c");  // ARABIC LETTER MARK
    // Neighbours that are not controls stay: U+202F (narrow no-break space), U+2065 (unassigned).
    EXPECT_EQ(quote_input("\xE2\x80\xAF\xE2\x81\xA5"), "\xE2\x80\xAF\xE2\x81\xA5");
}

TEST(QuoteInput, BytesThatAreNotUtf8) {
    EXPECT_EQ(quote_input("a\xFF" "b"), "a\\xffb");
    EXPECT_EQ(quote_input("\x80"), "\\x80");                       // a stray continuation byte
    EXPECT_EQ(quote_input("\xC3"), "\\xc3");                       // cut short at the end
    EXPECT_EQ(quote_input("\xC3\x28"), "\\xc3(");                  // a lead byte without its continuation
    EXPECT_EQ(quote_input("\xC0\xAF"), "\\xc0\\xaf");              // overlong '/'
    EXPECT_EQ(quote_input("\xE0\x80\xAF"), "\\xe0\\x80\\xaf");     // overlong '/', three bytes
    EXPECT_EQ(quote_input("\xED\xA0\x80"), "\\xed\\xa0\\x80");     // a surrogate, U+D800
    EXPECT_EQ(quote_input("\xF4\x90\x80\x80"), "\\xf4\\x90\\x80\\x80");  // U+110000
    EXPECT_EQ(quote_input("\xE2\x80"), "\\xe2\\x80");              // U+202E cut short
}

TEST(QuoteInput, QuotingTwiceChangesNothing) {
    const std::string once = quote_input("\x1b[2J\xFF\xE2\x80\xAE\xC2\x85\n");
    EXPECT_EQ(once, "\\x1b[2J\\xff\\u202e\\u0085\\n");
    EXPECT_EQ(quote_input(once), once);
}

TEST(FindUnsafeCharacter, NamesTheFirstOneWhereAndWhat) {
    EXPECT_FALSE(find_unsafe_character("Dar M\xC5\x82odzie\xC5\xBCy"));
    auto u = find_unsafe_character("Ex\xE2\x80\xAEmple");
    ASSERT_TRUE(u);
    EXPECT_EQ(u->offset, 2u);
    EXPECT_EQ(u->kind, "a bidirectional control");
    EXPECT_EQ(u->escape, "\\u202e");
    u = find_unsafe_character("ab\xFF");
    ASSERT_TRUE(u);
    EXPECT_EQ(u->offset, 2u);
    EXPECT_EQ(u->kind, "a byte that is not UTF-8");
    EXPECT_EQ(u->escape, "\\xff");
    u = find_unsafe_character(std::string("\0", 1));
    ASSERT_TRUE(u);
    EXPECT_EQ(u->kind, "a NUL character");
    u = find_unsafe_character("line\none");
    ASSERT_TRUE(u);
    EXPECT_EQ(u->kind, "a control character");
    EXPECT_EQ(u->escape, "\\n");
    EXPECT_FALSE(find_unsafe_character("line\none\ttab", true));
    u = find_unsafe_character("ok\n\x1b", true);
    ASSERT_TRUE(u);
    EXPECT_EQ(u->offset, 3u);
    EXPECT_EQ(u->escape, "\\x1b");
}

TEST(InputErrorText, EveryPartQuotingInputIsEscaped) {
    const InputError e("unknown column \"\x1b[31m\xFF\"", "sw\xE2\x80\xAE" "ing.csv", 1, "na\x07me");
    EXPECT_STREQ(e.what(), "sw\\u202eing.csv:1: field 'na\\x07me': unknown column \"\\x1b[31m\\xff\"");
    EXPECT_EQ(e.reason(), "unknown column \"\\x1b[31m\\xff\"");
    EXPECT_EQ(e.source(), "sw\\u202eing.csv");
    EXPECT_EQ(e.field(), "na\\x07me");
    const InputError plain("\"3.5X\" is not a deviation \xC2\xB0", "swing.csv", 7, "deviation");
    EXPECT_STREQ(plain.what(), "swing.csv:7: field 'deviation': \"3.5X\" is not a deviation \xC2\xB0");
}
