#include "binnacle/core/json_input.hpp"

#include <cmath>
#include <set>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "binnacle/core/error.hpp"

namespace binnacle {

namespace {

/// Refuses nesting deeper than `max` levels of '{' and '[' outside strings.
void check_nesting(const std::string& text, const std::string& source, int max, const std::string& kind) {
    int depth = 0;
    bool in_string = false, escaped = false;
    for (char ch : text) {
        if (in_string) {
            if (escaped) escaped = false;
            else if (ch == '\\') escaped = true;
            else if (ch == '"') in_string = false;
            continue;
        }
        if (ch == '"') in_string = true;
        else if (ch == '{' || ch == '[') {
            if (++depth > max) throw InputError(fmt::format("nested deeper than {} levels: not a {}", max, kind), source);
        } else if (ch == '}' || ch == ']') {
            --depth;
        }
    }
}

template <class Json>
Json parse_strict(const std::string& text, const std::string& source, const JsonStrictness& strictness) {
    if (strictness.max_nesting > 0) check_nesting(text, source, strictness.max_nesting, strictness.kind);
    std::vector<std::set<std::string>> open;  // the keys seen in each object being read
    std::string duplicate;
    auto callback = [&](int /*depth*/, typename Json::parse_event_t event, Json& parsed) {
        switch (event) {
            case Json::parse_event_t::object_start:
                open.emplace_back();
                break;
            case Json::parse_event_t::key:
                if (!open.empty() && !open.back().insert(parsed.template get<std::string>()).second && duplicate.empty())
                    duplicate = parsed.template get<std::string>();
                break;
            case Json::parse_event_t::object_end:
                if (!open.empty()) open.pop_back();
                break;
            default:
                break;
        }
        return true;
    };
    Json j;
    try {
        // The whole text: trailing garbage is a parse error.
        j = strictness.refuse_duplicate_keys ? Json::parse(text, callback) : Json::parse(text);
    } catch (const nlohmann::json::exception& e) {
        throw InputError(fmt::format("not valid JSON ({})", json_parser_message(e.what())), source);
    }
    if (!duplicate.empty()) throw InputError("the key is given twice in one object", source, 0, duplicate.substr(0, 60));
    return j;
}

}  // namespace

std::string json_parser_message(std::string_view what) {
    // "[json.exception.KIND.ID] MESSAGE": the tag names nlohmann's class and number, nothing for a user.
    if (what.rfind("[json.exception.", 0) == 0)
        if (const auto end = what.find("] "); end != std::string_view::npos) what.remove_prefix(end + 2);
    return std::string(what);
}

nlohmann::json parse_json(const std::string& text, const std::string& source, const JsonStrictness& strictness) {
    return parse_strict<nlohmann::json>(text, source, strictness);
}

nlohmann::ordered_json parse_ordered_json(const std::string& text, const std::string& source,
                                          const JsonStrictness& strictness) {
    return parse_strict<nlohmann::ordered_json>(text, source, strictness);
}

std::optional<UnknownKey> find_unknown_key(const nlohmann::ordered_json& object,
                                           std::initializer_list<const char*> known) {
    for (auto it = object.begin(); it != object.end(); ++it) {
        bool ok = false;
        for (const char* k : known) ok = ok || it.key() == k;
        if (ok) continue;
        std::string list;
        for (const char* k : known) {
            if (!list.empty()) list.append(", ");
            list.append(k);
        }
        return UnknownKey{it.key(), fmt::format("unknown key (known: {})", list)};
    }
    return std::nullopt;
}

nlohmann::ordered_json number_or_null(double v) {
    return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

}  // namespace binnacle
