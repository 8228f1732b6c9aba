// The commands the workbench API offers (workbench_api.hpp api_commands), their options read from the
// program's own option table (option_table.hpp). Kept apart from workbench_api.cpp, the request-to-command
// mapping, so that the mapping can be built and fuzzed without the whole program (fuzz/fuzz_workbench.cpp).
#include <algorithm>
#include <stdexcept>

#include "option_table.hpp"
#include "workbench_api.hpp"

namespace binnacle::cli {

namespace {

std::vector<std::string> words(std::initializer_list<const char*> list) { return {list.begin(), list.end()}; }

/// How the API runs each command: everything but its options, which come from the command's own
/// definition (option_table.hpp).
struct ApiSpec {
    const char* path;
    bool read_only, record, add_json, stdin_positional, reads_stdin;
    ApiOutput output;
    std::vector<std::string> stdin_options;
    std::string positional;
};

/// The options of a command that the API never takes from a request: the server adds --json and --db
/// itself, and the answer is JSON, so no other output format (--csv).
bool fixed_by_the_server(const std::string& name) { return name == "json" || name == "db" || name == "csv"; }

std::vector<ApiCommand> make_commands() {
    using O = ApiOutput;
    // Every command but the five that run a file, a feed, a server or a long simulation on the server
    // (simulate, study, import, nmea, serve), and the group words.
    const std::vector<ApiSpec> specs = {
        {"analyze", false, false, true, true, false, O::json, {}, {}},
        {"table", true, false, true, false, false, O::json, {}, {}},
        {"accuracy", true, false, true, false, false, O::json, {}, {}},
        {"actualize", false, true, true, false, false, O::json, words({"observation"}), {}},
        {"observe/sun", true, false, true, false, false, O::json, {}, {}},
        {"observe/amplitude", true, false, true, false, false, O::json, {}, {}},
        {"observe/leading-line", true, false, true, false, false, O::json, {}, {}},
        {"observe/bearing", true, false, true, false, false, O::json, {}, {}},
        {"observe/gyro", true, false, true, false, false, O::json, {}, {}},
        {"observe/gnss", true, false, true, false, false, O::json, {}, {}},
        {"observe/cog", true, false, true, false, false, O::json, {}, {}},
        {"adjust", false, false, true, false, true, O::lines, {}, {}},
        {"vessel/list", true, true, true, false, false, O::json, {}, {}},
        {"vessel/show", true, true, true, false, false, O::json, {}, "vessel"},
        {"vessel/add", false, true, true, false, false, O::json, {}, {}},
        {"compass/list", true, true, true, false, false, O::json, {}, {}},
        {"compass/add", false, true, true, false, false, O::json, {}, {}},
        {"swing/record", false, true, true, true, false, O::json, {}, {}},
        {"history", true, true, true, false, false, O::json, {}, {}},
        {"status", true, true, true, false, false, O::json, {}, {}},
        {"export", true, true, false, false, false, O::json, {}, {}},
        {"plot/curve", true, true, false, false, false, O::svg, words({"swing"}), {}},
        {"plot/napier", true, true, false, false, false, O::svg, words({"swing"}), {}},
        {"plot/accuracy", true, true, false, false, false, O::svg, {}, {}},
        {"plot/history", true, true, false, false, false, O::svg, {}, {}},
        {"plot/gnss", true, false, false, true, false, O::svg, {}, {}},
        {"card", true, true, false, false, false, O::card, {}, {}},
    };
    // Offered when the program has them (a build may come without): the GNSS swing, whose --log reads an
    // NMEA log from "stdin" instead of the legs (kept only if the command has --log). The Swing page asks
    // /api/info which of them there are.
    const std::vector<ApiSpec> optional_specs = {
        {"swing/gnss", true, false, true, true, false, O::json, words({"log"}), {}},
    };
    const std::vector<CommandInfo> table = program_option_table();
    std::vector<ApiSpec> present = specs;
    for (const ApiSpec& s : optional_specs) {
        std::string words_path = s.path;
        std::replace(words_path.begin(), words_path.end(), '/', ' ');
        const CommandInfo* info = find_command(table, words_path);
        if (info == nullptr) continue;
        ApiSpec kept = s;
        std::erase_if(kept.stdin_options, [&](const std::string& name) {
            return std::none_of(info->options.begin(), info->options.end(), [&](const OptionInfo& o) {
                return !o.long_names.empty() && o.long_names.front() == name;
            });
        });
        present.push_back(std::move(kept));
    }
    std::vector<ApiCommand> c;
    for (const ApiSpec& s : present) {
        ApiCommand a;
        a.path = s.path;
        a.read_only = s.read_only, a.record = s.record, a.add_json = s.add_json;
        a.stdin_positional = s.stdin_positional, a.reads_stdin = s.reads_stdin, a.output = s.output;
        a.stdin_options = s.stdin_options, a.positional = s.positional;
        std::string words_path = a.path;
        std::replace(words_path.begin(), words_path.end(), '/', ' ');
        const CommandInfo* info = find_command(table, words_path);
        if (info == nullptr) throw std::logic_error("the workbench API names a command the program lacks: " + a.path);
        for (const OptionInfo& o : info->options) {
            if (o.positional || o.long_names.empty()) continue;
            const std::string& name = o.long_names.front();
            if (o.names_file) {
                a.file_options.push_back(name);
                continue;
            }
            if (fixed_by_the_server(name) || name == a.positional) continue;
            if (std::find(a.stdin_options.begin(), a.stdin_options.end(), name) != a.stdin_options.end()) continue;
            a.options.push_back(name);
        }
        c.push_back(std::move(a));
    }
    return c;
}

}  // namespace

const std::vector<ApiCommand>& api_commands() {
    static const std::vector<ApiCommand> all = make_commands();
    return all;
}

const ApiCommand* find_api_command(std::string_view path) {
    for (const auto& c : api_commands())
        if (c.path == path) return &c;
    return nullptr;
}

}  // namespace binnacle::cli
