// The workbench's JSON API (docs/workbench.md §API): each endpoint /api/<command path> runs that binnacle
// command in a child process, so the pages get exactly the CLI's validation, messages and numbers.
// This file is the pure part: which commands and options are offered, how a request becomes a command
// line, and how the command's outcome becomes the HTTP answer. cmd_serve.cpp does the HTTP.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "subprocess.hpp"

namespace binnacle::cli {

/// What a command writes on its standard output.
enum class ApiOutput {
    json,    ///< one JSON value (its --json)
    lines,   ///< JSON lines (adjust --json): answered as one array
    svg,     ///< an SVG document (plot)
    card,    ///< the deviation card: PDF, SVG or PNG by its --format
};

/// One command offered over the API.
struct ApiCommand {
    std::string path;                    ///< "observe/leading-line": the URL after /api/ and the command words
    bool read_only = false;              ///< GET allowed (it writes nothing to the record)
    bool record = false;                 ///< takes --db (the server's record)
    bool add_json = true;                ///< the server adds --json
    bool stdin_positional = false;       ///< its INPUT positional is "-", fed from "stdin" (unless a stdin_option is given)
    bool reads_stdin = false;            ///< reads standard input by default (adjust's readings)
    ApiOutput output = ApiOutput::json;
    /// The long options (without --) a request may set: every option of the command (option_table.hpp)
    /// but its positional arguments, those that name a file on the server (file_options), those the server
    /// sets itself (--json, --db, and --csv as the answer is JSON) and the stdin_options.
    std::vector<std::string> options;
    std::vector<std::string> file_options;  ///< the command's options that name a file: refused with a reason
    std::vector<std::string> stdin_options;  ///< options whose only accepted value is "-" (read from "stdin")
    std::string positional;              ///< a positional argument taken from this request key (vessel show)
};

/// Every command the API offers.
const std::vector<ApiCommand>& api_commands();
/// The command for `path` ("analyze", "observe/sun"), or nullptr.
const ApiCommand* find_api_command(std::string_view path);

/// A refused request: the HTTP status and the reason.
struct ApiError {
    int status = 400;
    std::string message;
};

/// The child's command line (without the program) and standard input.
struct ApiInvocation {
    std::vector<std::string> args;
    std::string input;
};

/// The largest text accepted in one option value, bytes.
inline constexpr std::size_t api_max_value_bytes = 4096;

/// Builds the command line from the request's options: a JSON object whose keys are long option names
/// (hyphens; underscores taken as hyphens) and whose values are strings, finite numbers, booleans (true: the
/// flag; false: left out) or arrays of strings/numbers (the option repeated); the key "stdin" is the text for
/// standard input. `db` is the server's record. Throws ApiError (400) naming the key and the reason.
ApiInvocation build_invocation(const ApiCommand& c, const nlohmann::json& options, const std::string& db);

/// A POST body as the options object (any JSON value; build_invocation refuses what is not an object).
/// Throws ApiError (400) "the request body is not valid JSON".
nlohmann::json options_from_body(std::string_view body);

/// GET query parameters as the options object: every value a string; "true"/"" make a flag, "false" drops it.
nlohmann::json options_from_query(const std::vector<std::pair<std::string, std::string>>& params);

/// The HTTP answer.
struct ApiReply {
    int status = 200;
    std::string content_type = "application/json";
    std::string body;
};

/// The answer for what the child did: 200 with {"ok": true, "result": …, "messages": […]} (or the SVG or
/// card bytes), 400 {"ok": false, "error": …, "exit": 2} for bad input, 500 for a failure, a crash or a
/// timeout. `card_format` is the requested --format of a card (pdf, svg, png).
ApiReply reply_for(const ApiCommand& c, const ProcessResult& r, const std::string& card_format = "pdf");

/// A JSON error answer {"ok": false, "error": message} (with "exit" when given).
ApiReply error_reply(int status, const std::string& message, std::optional<int> exit_code = std::nullopt);

}  // namespace binnacle::cli
