// The option table (option_table.hpp), read from CLI11's own definitions.
#include "option_table.hpp"

#include <algorithm>
#include <functional>

#include "build_commit.hpp"
#include "command_table.hpp"

namespace binnacle::cli {

namespace {

bool has_validator(CLI::Option& o, const char* name) {
    try {
        (void)o.get_validator(name);
        return true;
    } catch (const CLI::OptionNotFound&) {
        return false;
    }
}

OptionInfo describe_option(CLI::Option& o) {
    OptionInfo info;
    info.positional = o.get_positional() && !o.nonpositional();
    info.name = info.positional ? o.get_name(true, false) : o.get_name(false, true);
    info.long_names = o.get_lnames();
    info.short_names = o.get_snames();
    info.flag = o.get_expected_max() == 0;  // add_flag sets expected(0)
    info.required = o.get_required();
    info.repeatable = o.get_items_expected_max() > 1 && !info.flag;
    info.type = info.flag ? std::string() : o.get_type_name();
    info.default_value = o.get_default_str();
    info.description = o.get_description();
    info.names_file = has_validator(o, names_file_validator);
    return info;
}

/// The example lines of the app's --help footer (describe()): what follows examples_heading.
std::string examples_of(const CLI::App& app) {
    const std::string footer = app.get_footer();
    const std::string heading = examples_heading;
    if (footer.rfind(heading, 0) == 0) return footer.substr(heading.size());
    const std::string lines = footer.rfind('\n', 0) == 0 ? footer.substr(1) : footer;
    return lines;
}

CommandInfo describe_command(CLI::App& app, const std::string& path, bool has_subcommands) {
    CommandInfo c;
    c.path = path;
    c.description = app.get_description();
    c.has_subcommands = has_subcommands;
    const CLI::Option* help = app.get_help_ptr();
    for (CLI::Option* o : app.get_options(std::function<bool(CLI::Option*)>{}))
        if (o != help) c.options.push_back(describe_option(*o));
    c.examples = examples_of(app);
    if (!c.examples.empty() && c.examples.back() != '\n') c.examples += '\n';
    return c;
}

void walk(CLI::App& app, const std::string& path, std::vector<CommandInfo>& out) {
    const auto subs = app.get_subcommands(std::function<bool(CLI::App*)>{});
    if (!path.empty()) out.push_back(describe_command(app, path, !subs.empty()));
    for (CLI::App* sub : subs) walk(*sub, path.empty() ? sub->get_name() : path + " " + sub->get_name(), out);
}

}  // namespace

std::vector<CommandInfo> option_table(CLI::App& program) {
    std::vector<CommandInfo> out;
    walk(program, "", out);
    return out;
}

const CommandInfo* find_command(const std::vector<CommandInfo>& table, const std::string& path) {
    const auto it = std::find_if(table.begin(), table.end(), [&](const CommandInfo& c) { return c.path == path; });
    return it == table.end() ? nullptr : &*it;
}

nlohmann::ordered_json option_table_json(const std::vector<CommandInfo>& table) {
    nlohmann::ordered_json a = nlohmann::ordered_json::array();
    for (const CommandInfo& c : table) {
        nlohmann::ordered_json options = nlohmann::ordered_json::array();
        for (const OptionInfo& o : c.options)
            options.push_back({{"name", o.name},
                               {"long", o.long_names},
                               {"short", o.short_names},
                               {"positional", o.positional},
                               {"flag", o.flag},
                               {"required", o.required},
                               {"repeatable", o.repeatable},
                               {"type", o.type},
                               {"default", o.default_value},
                               {"names_file", o.names_file},
                               {"description", o.description}});
        a.push_back({{"command", c.path},
                     {"description", c.description},
                     {"subcommands", c.has_subcommands},
                     {"options", std::move(options)},
                     {"examples", c.examples}});
    }
    return a;
}

std::vector<CommandInfo> program_option_table() {
    CLI::App program;
    describe_program(program, version_text());
    for (const Command& c : command_table())
        if (c.add != nullptr) c.add(program);
    clear_inherited_examples(program);
    return option_table(program);
}

}  // namespace binnacle::cli

namespace binnacle::cli {

CommandInfo program_info() {
    CLI::App program;
    describe_program(program, version_text());
    return describe_command(program, "", true);
}

}  // namespace binnacle::cli
