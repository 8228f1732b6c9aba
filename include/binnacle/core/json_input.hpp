// binnacle/core/json_input.hpp -- the strict start of every JSON reader: the whole text parsed as one value
// (trailing text refused), the parser's exceptions turned into an InputError naming the input; on request,
// a key given twice in one object and deep nesting refused. The readers then check their own fields (names,
// types, finite numbers) with their own messages. And the writers' one rule: a non-finite number is null.
//
// Only nlohmann's forward declarations here (layering: no json.hpp in public headers); the caller includes
// <nlohmann/json.hpp> to use the value.
#pragma once

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

namespace binnacle {

/// What a reader refuses beyond the JSON grammar.
struct JsonStrictness {
    /// A key repeated within one object (the parser would keep the last one silently): InputError("the key
    /// is given twice in one object", source, 0, KEY cut to 60 bytes).
    bool refuse_duplicate_keys = false;
    /// > 0: objects and arrays nested deeper than this are refused before the parser sees them (a hostile
    /// file of a million '['): InputError("nested deeper than N levels: not a KIND", source).
    int max_nesting = 0;
    std::string kind = "JSON file";
};

/// nlohmann-json's exception text without its "[json.exception.parse_error.101] " tag, for a message:
/// "parse error at line 2, column 1: syntax error while parsing object key - unexpected end of input; …",
/// "number overflow parsing '1e400'".
std::string json_parser_message(std::string_view what);

/// `text` as one JSON value. Throws InputError("not valid JSON (PARSER'S MESSAGE)", source) for a syntax error,
/// trailing text, invalid UTF-8 or a number out of range; nothing of nlohmann's escapes.
nlohmann::json parse_json(const std::string& text, const std::string& source, const JsonStrictness& strictness = {});

/// The same, keeping the order of the keys of each object.
nlohmann::ordered_json parse_ordered_json(const std::string& text, const std::string& source,
                                          const JsonStrictness& strictness = {});

/// A key of an object that a reader does not know: the key, and the reason "unknown key (known: a, b, c)".
struct UnknownKey {
    std::string key;
    std::string reason;
};
/// The first key of `object` that is not one of `known`, or nullopt when every key is known: the readers'
/// refusal of a misspelt key, which would otherwise be ignored and its default silently used.
std::optional<UnknownKey> find_unknown_key(const nlohmann::ordered_json& object,
                                           std::initializer_list<const char*> known);

/// The other way, for a writer: a number as JSON, null when it is not finite (JSON has no NaN or infinity).
nlohmann::ordered_json number_or_null(double v);

}  // namespace binnacle
