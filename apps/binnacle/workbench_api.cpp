#include "workbench_api.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "binnacle/core/text.hpp"

namespace binnacle::cli {

namespace {
using json = nlohmann::json;

bool contains(const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
}

/// A number as the CLI's parsers take it: no exponent, and it reads back to the same double.
std::string number_text(double v, const std::string& key) {
    if (!std::isfinite(v)) throw ApiError{400, fmt::format("option '{}': not a finite number", key)};
    if (v == std::trunc(v) && std::fabs(v) < 1e15) return fmt::format("{}", static_cast<long long>(v));
    std::string s = fmt::format("{}", v);
    if (s.find_first_of("eE") == std::string::npos) return s;
    // A tiny or huge value: fixed notation with enough digits, trailing zeros trimmed.
    s = fmt::format("{:.20f}", v);
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
}

/// A string value: bounded, without control characters (a value is one line of the command line).
std::string text_value(const std::string& v, const std::string& key) {
    if (v.size() > api_max_value_bytes)
        throw ApiError{400, fmt::format("option '{}': longer than {} bytes", key, api_max_value_bytes)};
    for (unsigned char ch : v)
        if (ch < 0x20 || ch == 0x7f)
            throw ApiError{400, fmt::format("option '{}': control characters are not accepted", key)};
    return v;
}

std::string scalar_value(const json& v, const std::string& key) {
    if (v.is_string()) return text_value(v.get<std::string>(), key);
    if (v.is_number()) return number_text(v.get<double>(), key);
    throw ApiError{400, fmt::format("option '{}': expected a string or a number", key)};
}

/// "binnacle: stdin:3: …" → "stdin:3: …": the CLI's one line without the program's name.
std::string first_message(const std::string& err) {
    std::string line = err.substr(0, err.find('\n'));
    const std::string prefix = "binnacle: ";
    if (line.rfind(prefix, 0) == 0) line.erase(0, prefix.size());
    return line;
}

/// JSON text that never throws on bytes that are not UTF-8 (they become U+FFFD).
template <class J>
std::string dump(const J& j) { return j.dump(-1, ' ', false, J::error_handler_t::replace); }

nlohmann::ordered_json message_lines(const std::string& err) {
    nlohmann::ordered_json a = nlohmann::ordered_json::array();
    std::size_t at = 0;
    while (at < err.size()) {
        std::size_t end = err.find('\n', at);
        if (end == std::string::npos) end = err.size();
        if (end > at) a.push_back(err.substr(at, end - at));
        at = end + 1;
    }
    return a;
}
}  // namespace

ApiInvocation build_invocation(const ApiCommand& c, const json& options, const std::string& db) {
    if (!options.is_object()) throw ApiError{400, "the request body must be a JSON object of options"};
    ApiInvocation inv;
    std::size_t at = 0;
    while (at <= c.path.size()) {
        std::size_t end = c.path.find('/', at);
        if (end == std::string::npos) end = c.path.size();
        inv.args.push_back(c.path.substr(at, end - at));
        at = end + 1;
    }
    bool have_stdin = false;
    bool stdin_used = c.stdin_positional || c.reads_stdin;
    bool stdin_option_given = false;  // a stdin option ("log": "-") reads "stdin" instead of the positional
    for (const auto& [raw_key, value] : options.items()) {
        std::string key = raw_key;
        std::replace(key.begin(), key.end(), '_', '-');
        if (key == "stdin") {
            if (!value.is_string()) throw ApiError{400, "'stdin': expected the text for the command's standard input"};
            inv.input = value.get<std::string>();
            have_stdin = true;
            continue;
        }
        if (!c.positional.empty() && key == c.positional) continue;
        if (key == "json") continue;  // added by the server where the command has it
        // adjust's --finish reports on --step lines without reading input; with "stdin" the report comes at
        // the end of the readings anyway, so the page's "finish" means just that.
        if (c.reads_stdin && key == "finish" && options.contains("stdin")) continue;
        if (key == "db")
            throw ApiError{400, "option 'db' is not offered over the API: the workbench works on the record it was "
                                "started with (binnacle serve --db)"};
        if (contains(c.stdin_options, key)) {
            if (!value.is_string() || value.get<std::string>() != "-")
                throw ApiError{400, fmt::format("option '{}': over the API it reads the key \"stdin\": give \"-\"", key)};
            inv.args.push_back("--" + key + "=-");
            stdin_used = true;
            stdin_option_given = true;
            continue;
        }
        if (!contains(c.options, key)) {
            const bool file_option = contains(c.file_options, key) || key == "o";
            throw ApiError{400, file_option
                                    ? fmt::format("option '{}' is not offered over the API: it names a file on the server", key)
                                    : fmt::format("option '{}' is not an option of binnacle {} over the API", key,
                                                  c.path)};
        }
        if (value.is_boolean()) {
            if (value.get<bool>()) inv.args.push_back("--" + key);
        } else if (value.is_array()) {
            if (value.size() > 256) throw ApiError{400, fmt::format("option '{}': more than 256 values", key)};
            for (const auto& v : value) inv.args.push_back("--" + key + "=" + scalar_value(v, key));
        } else if (value.is_null()) {
            // left out
        } else {
            inv.args.push_back("--" + key + "=" + scalar_value(value, key));
        }
    }
    if (have_stdin && !stdin_used)
        throw ApiError{400, fmt::format("'stdin': binnacle {} reads no standard input here{}", c.path,
                                        c.stdin_options.empty() ? ""
                                                                : fmt::format(" (give \"{}\": \"-\")", c.stdin_options[0]))};
    if (c.stdin_positional && !have_stdin)
        throw ApiError{400, fmt::format("'stdin': binnacle {} needs its input (the swing CSV) in \"stdin\"", c.path)};
    if (c.add_json) inv.args.push_back("--json");
    if (c.record) inv.args.push_back("--db=" + db);
    if (!c.positional.empty()) {
        const auto it = options.find(c.positional);
        if (it == options.end()) throw ApiError{400, fmt::format("'{}' is required", c.positional)};
        inv.args.push_back("--");
        inv.args.push_back(scalar_value(*it, c.positional));
    } else if (c.stdin_positional && !stdin_option_given) {
        inv.args.push_back("-");
    }
    return inv;
}

json options_from_body(std::string_view body) {
    json options = json::parse(body, nullptr, false);
    if (options.is_discarded()) throw ApiError{400, "the request body is not valid JSON"};
    return options;
}

json options_from_query(const std::vector<std::pair<std::string, std::string>>& params) {
    json o = json::object();
    for (const auto& [k, v] : params) {
        if (o.contains(k)) {
            if (!o[k].is_array()) o[k] = json::array({o[k]});
            o[k].push_back(v);
        } else if (v == "true" || v.empty()) {
            o[k] = true;
        } else if (v == "false") {
            o[k] = false;
        } else {
            o[k] = v;
        }
    }
    return o;
}

ApiReply error_reply(int status, const std::string& message, std::optional<int> exit_code) {
    // The message may quote the request (a key, a Host, a path): shown escaped, like every message.
    nlohmann::ordered_json j = {{"ok", false}, {"error", quote_input(message)}};
    if (exit_code) j["exit"] = *exit_code;
    return {status, "application/json", dump(j)};
}

ApiReply reply_for(const ApiCommand& c, const ProcessResult& r, const std::string& card_format) {
    // Ordered, so that the result keeps the command's own key order.
    using ojson = nlohmann::ordered_json;
    if (r.timed_out) return error_reply(500, fmt::format("binnacle {} took too long and was stopped", c.path));
    if (r.truncated) return error_reply(500, fmt::format("binnacle {} wrote more than the server accepts", c.path));
    if (!r.exited)
        return error_reply(500, fmt::format("binnacle {} ended by signal {} (a bug: please report it)", c.path,
                                            r.term_signal));
    if (r.exit_code == 2) return error_reply(400, first_message(r.err), 2);
    if (r.exit_code != 0) {
        const std::string m = first_message(r.err);
        return error_reply(500, m.empty() ? fmt::format("binnacle {} failed (exit {})", c.path, r.exit_code) : m,
                           r.exit_code);
    }
    switch (c.output) {
        case ApiOutput::svg:
            return {200, "image/svg+xml; charset=utf-8", r.out};
        case ApiOutput::card: {
            const std::string type = card_format == "svg"   ? "image/svg+xml; charset=utf-8"
                                     : card_format == "png" ? "image/png"
                                                            : "application/pdf";
            return {200, type, r.out};
        }
        case ApiOutput::lines: {
            ojson a = ojson::array();
            std::size_t at = 0;
            while (at < r.out.size()) {
                std::size_t end = r.out.find('\n', at);
                if (end == std::string::npos) end = r.out.size();
                if (end > at) {
                    ojson line = ojson::parse(r.out.begin() + static_cast<std::ptrdiff_t>(at),
                                            r.out.begin() + static_cast<std::ptrdiff_t>(end), nullptr, false);
                    if (line.is_discarded())
                        return error_reply(500, fmt::format("binnacle {} wrote a line that is not JSON", c.path));
                    a.push_back(std::move(line));
                }
                at = end + 1;
            }
            return {200, "application/json", dump(ojson{{"ok", true}, {"result", a}, {"messages", message_lines(r.err)}})};
        }
        case ApiOutput::json:
            break;
    }
    ojson result = ojson::parse(r.out, nullptr, false);
    if (result.is_discarded()) return error_reply(500, fmt::format("binnacle {} did not write JSON", c.path));
    return {200, "application/json", dump(ojson{{"ok", true}, {"result", result}, {"messages", message_lines(r.err)}})};
}

}  // namespace binnacle::cli
