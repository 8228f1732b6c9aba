// Fuzz target: the workbench's request-to-command mapping (apps/binnacle/workbench_api.hpp): the request's
// options (a POST body, options_from_body, or GET query parameters, options_from_query) turned into the
// child's command line by build_invocation; and the child's outcome turned into the HTTP answer by
// reply_for (docs/fuzzing.md). Not a server: the functions cmd_serve.cpp calls, called directly.
//
// The input: byte 0 and 1 describe the command (any combination of ApiCommand's properties, so every path
// through the mapping is reached, not only the shapes of today's commands): bit 0 read_only, 1 record, 2
// add_json, 3 stdin_positional, 4 reads_stdin, 5–6 the output, 7 a positional "vessel"; byte 1 bits 0–2
// the path. Bytes 2–3 give each of eight option names two bits: absent, an option, a file option, a stdin
// option. Byte 4 bit 0: GET (the rest is a query string, split at '&' and the first '=') or POST (the rest
// is the body). What must hold:
//   - a refused request is an ApiError 400 with a message;
//   - the command line is the path's words, then only "--NAME" or "--NAME=VALUE" of the command's offered
//     options ("--NAME=-" for a stdin option), values without control characters and at most
//     api_max_value_bytes, then "--json" exactly when the command adds it, "--db=DB" exactly when it takes
//     the record, and "-- VALUE" for a positional or "-" for a stdin positional, last; never a file
//     option, never --db from the request; standard input only when the command reads it;
//   - the answer to any child outcome (exit status, signal, time-out, whatever bytes it wrote) is a
//     status of 200, 400 or 500, and a JSON answer parses as JSON.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "fuzz_target.hpp"
#include "workbench_api.hpp"

namespace binnacle::fuzz {

namespace workbench_target {

using cli::ApiCommand;
using cli::ApiError;
using cli::ApiInvocation;

constexpr std::array<const char*, 8> paths = {"analyze", "observe/sun", "vessel/show",  "plot/curve",
                                              "adjust",  "card",        "swing/record", "actualize"};
constexpr std::array<const char*, 8> names = {"step",        "plan",  "finish", "vessel",
                                              "observation", "swing", "lambda", "note"};
constexpr const char* db = "/srv/binnacle/record.db";

bool contains(const std::vector<std::string>& v, std::string_view s) {
    for (const std::string& x : v)
        if (x == s) return true;
    return false;
}

ApiCommand command(std::string_view& input) {
    std::array<std::uint8_t, 4> b{};
    for (std::size_t i = 0; i < b.size() && !input.empty(); ++i) {
        b[i] = static_cast<std::uint8_t>(input[0]);
        input.remove_prefix(1);
    }
    ApiCommand c;
    c.read_only = b[0] & 1u, c.record = b[0] & 2u, c.add_json = b[0] & 4u;
    c.stdin_positional = b[0] & 8u, c.reads_stdin = b[0] & 16u;
    c.output = static_cast<cli::ApiOutput>((b[0] >> 5) & 3u);
    if (b[0] & 128u) c.positional = "vessel";
    c.path = paths[b[1] & 7u];
    const unsigned roles = b[2] | (static_cast<unsigned>(b[3]) << 8);
    for (std::size_t i = 0; i < names.size(); ++i) {
        const std::string name = names[i];
        if (name == c.positional) continue;
        switch ((roles >> (2 * i)) & 3u) {
            case 1:
                c.options.push_back(name);
                break;
            case 2:
                c.file_options.push_back(name);
                break;
            case 3:
                c.stdin_options.push_back(name);
                break;
            default:
                break;
        }
    }
    return c;
}

std::vector<std::pair<std::string, std::string>> query(std::string_view q) {
    std::vector<std::pair<std::string, std::string>> params;
    while (!q.empty()) {
        const std::size_t amp = q.find('&');
        const std::string_view p = q.substr(0, amp);
        const std::size_t eq = p.find('=');
        params.emplace_back(std::string(p.substr(0, eq)),
                            eq == std::string_view::npos ? "" : std::string(p.substr(eq + 1)));
        if (amp == std::string_view::npos) break;
        q.remove_prefix(amp + 1);
    }
    return params;
}

bool clean(std::string_view v) {
    for (unsigned char ch : v)
        if (ch < 0x20 || ch == 0x7f) return false;
    return true;
}

void check(const ApiCommand& c, const nlohmann::json& options, const ApiInvocation& inv) {
    const std::vector<std::string>& a = inv.args;
    std::size_t i = 0;
    for (std::size_t at = 0; at <= c.path.size(); ++i) {
        std::size_t end = c.path.find('/', at);
        if (end == std::string::npos) end = c.path.size();
        BINNACLE_FUZZ_REQUIRE(i < a.size() && a[i] == c.path.substr(at, end - at));
        at = end + 1;
    }
    // The options the request set.
    bool stdin_option = false;
    for (; i < a.size() && a[i] != "--json" && a[i].rfind("--db=", 0) != 0 && a[i] != "--" && a[i] != "-";
         ++i) {
        const std::string& arg = a[i];
        BINNACLE_FUZZ_REQUIRE(arg.rfind("--", 0) == 0);
        const std::size_t eq = arg.find('=');
        const std::string name = arg.substr(2, eq == std::string::npos ? std::string::npos : eq - 2);
        BINNACLE_FUZZ_REQUIRE(contains(c.options, name) || contains(c.stdin_options, name));
        BINNACLE_FUZZ_REQUIRE(!contains(c.file_options, name) && name != "db" && name != "json");
        if (contains(c.stdin_options, name)) {
            BINNACLE_FUZZ_REQUIRE(arg == "--" + name + "=-");
            stdin_option = true;
        }
        if (eq != std::string::npos) {
            const std::string_view value = std::string_view(arg).substr(eq + 1);
            BINNACLE_FUZZ_REQUIRE(value.size() <= cli::api_max_value_bytes && clean(value));
        }
    }
    // What the server adds.
    if (c.add_json) BINNACLE_FUZZ_REQUIRE(i < a.size() && a[i++] == "--json");
    if (c.record) BINNACLE_FUZZ_REQUIRE(i < a.size() && a[i++] == std::string("--db=") + db);
    if (!c.positional.empty()) {
        BINNACLE_FUZZ_REQUIRE(i + 2 == a.size() && a[i] == "--");
        BINNACLE_FUZZ_REQUIRE(a[i + 1].size() <= cli::api_max_value_bytes && clean(a[i + 1]));
    } else if (c.stdin_positional) {
        BINNACLE_FUZZ_REQUIRE(i + 1 == a.size() && a[i] == "-");
    } else {
        BINNACLE_FUZZ_REQUIRE(i == a.size());
    }
    // Standard input: the request's "stdin", only for a command that reads it.
    if (!inv.input.empty()) {
        BINNACLE_FUZZ_REQUIRE(c.stdin_positional || c.reads_stdin || stdin_option);
        BINNACLE_FUZZ_REQUIRE(options.contains("stdin") && options["stdin"].is_string() &&
                              options["stdin"].get<std::string>() == inv.input);
    }
}

void check_reply(const cli::ApiReply& reply) {
    BINNACLE_FUZZ_REQUIRE(reply.status == 200 || reply.status == 400 || reply.status == 500);
    if (reply.content_type == "application/json") {
        const nlohmann::json j = nlohmann::json::parse(reply.body, nullptr, false);
        BINNACLE_FUZZ_REQUIRE(!j.is_discarded() && j.is_object() && j.contains("ok"));
    }
}

}  // namespace workbench_target

void fuzz_workbench(std::string_view input) {
    using namespace workbench_target;
    const ApiCommand c = command(input);
    const bool get = !input.empty() && (static_cast<unsigned char>(input[0]) & 1u);
    if (!input.empty()) input.remove_prefix(1);

    nlohmann::json options;
    try {
        options = get ? cli::options_from_query(query(input)) : cli::options_from_body(input);
        const ApiInvocation inv = cli::build_invocation(c, options, db);
        check(c, options, inv);
    } catch (const ApiError& e) {
        BINNACLE_FUZZ_REQUIRE(e.status == 400 && !e.message.empty());
    }

    // The same bytes as what a child wrote, under each outcome.
    const std::string bytes(input);
    for (int outcome = 0; outcome < 6; ++outcome) {
        cli::ProcessResult r;
        r.exited = outcome != 4;
        r.exit_code = outcome == 1 ? 2 : outcome == 2 ? 1 : 0;
        r.term_signal = outcome == 4 ? 11 : 0;
        r.timed_out = outcome == 5;
        r.truncated = outcome == 3;
        r.out = bytes;
        r.err = outcome == 0 ? std::string() : bytes;
        check_reply(cli::reply_for(c, r, bytes.size() > 2 ? bytes.substr(0, 3) : "pdf"));
    }
}

}  // namespace binnacle::fuzz
