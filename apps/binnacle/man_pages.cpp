// The man pages (man_pages.hpp), written from the option table.
#include "man_pages.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace binnacle::cli {

namespace {

/// The code point of the UTF-8 sequence at text[i] (advancing i), or U+FFFD for a malformed one.
char32_t next_code_point(std::string_view text, std::size_t& i) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char b = byte(i);
    int extra = 0;
    char32_t cp = 0;
    if (b < 0x80) {
        ++i;
        return b;
    } else if ((b & 0xE0) == 0xC0) {
        extra = 1, cp = b & 0x1F;
    } else if ((b & 0xF0) == 0xE0) {
        extra = 2, cp = b & 0x0F;
    } else if ((b & 0xF8) == 0xF0) {
        extra = 3, cp = b & 0x07;
    } else {
        ++i;
        return 0xFFFD;
    }
    if (i + static_cast<std::size_t>(extra) >= text.size()) {  // cut short by the end of the text
        ++i;
        return 0xFFFD;
    }
    for (int k = 1; k <= extra; ++k) {
        const unsigned char c = byte(i + static_cast<std::size_t>(k));
        if ((c & 0xC0) != 0x80) {
            i += static_cast<std::size_t>(k);
            return 0xFFFD;
        }
        cp = (cp << 6) | (c & 0x3F);
    }
    i += static_cast<std::size_t>(extra) + 1;
    const char32_t least[] = {0, 0x80, 0x800, 0x10000};
    if (cp < least[extra] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0xFFFD;
    return cp;
}

/// The Latin letters with one diacritic of U+0100–U+017F (Latin Extended-A) and their canonical
/// decompositions (Unicode): the base letter and groff's name of the accent. groff's PostScript fonts have
/// the letters of Latin-1 but not these, and warn; each page defines a fallback for those it uses (the
/// letter with its accent overstruck, .fchar), which a terminal that has the letter never needs.
struct Decomposed {
    char32_t code_point;
    char base;
    const char* accent;
};
constexpr Decomposed latin_extended_a[] = {
    {0x0100, 'A', "a-"}, {0x0101, 'a', "a-"}, {0x0102, 'A', "ab"}, {0x0103, 'a', "ab"}, {0x0104, 'A', "ho"},
    {0x0105, 'a', "ho"}, {0x0106, 'C', "aa"}, {0x0107, 'c', "aa"}, {0x0108, 'C', "a^"}, {0x0109, 'c', "a^"},
    {0x010A, 'C', "a."}, {0x010B, 'c', "a."}, {0x010C, 'C', "ah"}, {0x010D, 'c', "ah"}, {0x010E, 'D', "ah"},
    {0x010F, 'd', "ah"}, {0x0112, 'E', "a-"}, {0x0113, 'e', "a-"}, {0x0114, 'E', "ab"}, {0x0115, 'e', "ab"},
    {0x0116, 'E', "a."}, {0x0117, 'e', "a."}, {0x0118, 'E', "ho"}, {0x0119, 'e', "ho"}, {0x011A, 'E', "ah"},
    {0x011B, 'e', "ah"}, {0x011C, 'G', "a^"}, {0x011D, 'g', "a^"}, {0x011E, 'G', "ab"}, {0x011F, 'g', "ab"},
    {0x0120, 'G', "a."}, {0x0121, 'g', "a."}, {0x0122, 'G', "ac"}, {0x0123, 'g', "ac"}, {0x0124, 'H', "a^"},
    {0x0125, 'h', "a^"}, {0x0128, 'I', "a~"}, {0x0129, 'i', "a~"}, {0x012A, 'I', "a-"}, {0x012B, 'i', "a-"},
    {0x012C, 'I', "ab"}, {0x012D, 'i', "ab"}, {0x012E, 'I', "ho"}, {0x012F, 'i', "ho"}, {0x0130, 'I', "a."},
    {0x0134, 'J', "a^"}, {0x0135, 'j', "a^"}, {0x0136, 'K', "ac"}, {0x0137, 'k', "ac"}, {0x0139, 'L', "aa"},
    {0x013A, 'l', "aa"}, {0x013B, 'L', "ac"}, {0x013C, 'l', "ac"}, {0x013D, 'L', "ah"}, {0x013E, 'l', "ah"},
    {0x0143, 'N', "aa"}, {0x0144, 'n', "aa"}, {0x0145, 'N', "ac"}, {0x0146, 'n', "ac"}, {0x0147, 'N', "ah"},
    {0x0148, 'n', "ah"}, {0x014C, 'O', "a-"}, {0x014D, 'o', "a-"}, {0x014E, 'O', "ab"}, {0x014F, 'o', "ab"},
    {0x0150, 'O', "a\""}, {0x0151, 'o', "a\""}, {0x0154, 'R', "aa"}, {0x0155, 'r', "aa"}, {0x0156, 'R', "ac"},
    {0x0157, 'r', "ac"}, {0x0158, 'R', "ah"}, {0x0159, 'r', "ah"}, {0x015A, 'S', "aa"}, {0x015B, 's', "aa"},
    {0x015C, 'S', "a^"}, {0x015D, 's', "a^"}, {0x015E, 'S', "ac"}, {0x015F, 's', "ac"}, {0x0160, 'S', "ah"},
    {0x0161, 's', "ah"}, {0x0162, 'T', "ac"}, {0x0163, 't', "ac"}, {0x0164, 'T', "ah"}, {0x0165, 't', "ah"},
    {0x0168, 'U', "a~"}, {0x0169, 'u', "a~"}, {0x016A, 'U', "a-"}, {0x016B, 'u', "a-"}, {0x016C, 'U', "ab"},
    {0x016D, 'u', "ab"}, {0x016E, 'U', "ao"}, {0x016F, 'u', "ao"}, {0x0170, 'U', "a\""}, {0x0171, 'u', "a\""},
    {0x0172, 'U', "ho"}, {0x0173, 'u', "ho"}, {0x0174, 'W', "a^"}, {0x0175, 'w', "a^"}, {0x0176, 'Y', "a^"},
    {0x0177, 'y', "a^"}, {0x0178, 'Y', "ad"}, {0x0179, 'Z', "aa"}, {0x017A, 'z', "aa"}, {0x017B, 'Z', "a."},
    {0x017C, 'z', "a."}, {0x017D, 'Z', "ah"}, {0x017E, 'z', "ah"},
};

/// The page with a .fchar fallback after its .TH line for each letter of latin_extended_a it uses.
std::string with_fallbacks(std::string roff) {
    std::string defs;
    for (const Decomposed& d : latin_extended_a) {
        const std::string escape = fmt::format("\\[u{:04X}]", static_cast<std::uint32_t>(d.code_point));
        if (roff.find(escape) != std::string::npos) defs += fmt::format(".fchar {} \\o'{}\\[{}]'\n", escape, d.base, d.accent);
    }
    const auto th_end = roff.find('\n') + 1;
    return roff.insert(th_end, defs);
}

std::string man_bold(std::string_view text) { return "\\fB" + roff_text(text) + "\\fR"; }
std::string man_italic(std::string_view text) { return "\\fI" + roff_text(text) + "\\fR"; }

/// The option's names in bold, as --help writes them ("-o,--output" → "-o, --output"), then its value.
std::string man_option_label(const OptionInfo& o) {
    std::string label;
    if (o.positional) {
        label = man_italic(o.name);
    } else {
        for (const std::string& s : o.short_names) label += (label.empty() ? "" : ", ") + man_bold("-" + s);
        for (const std::string& l : o.long_names) label += (label.empty() ? "" : ", ") + man_bold("--" + l);
    }
    if (!o.flag && !o.type.empty()) label += " " + man_italic(o.type);
    return label;
}

/// What the table says of an option besides its description, in sentences.
std::string man_option_facts(const OptionInfo& o) {
    std::string facts;
    if (o.positional) facts += "Positional argument. ";
    const auto values = enumerated_values(o.type);
    if (!values.empty()) {
        std::string list;
        for (const auto& v : values) list += (list.empty() ? "" : ", ") + man_bold(v);
        facts += "One of " + list + ". ";
    }
    if (!o.default_value.empty()) facts += "Default: " + man_bold(o.default_value) + ". ";
    if (o.required) facts += "Required. ";
    if (o.repeatable) facts += "May be given more than once. ";
    if (!facts.empty()) facts.pop_back();
    return facts;
}

std::string title_line(const std::string& name, const ManSettings& s) {
    std::string upper = name;
    std::transform(upper.begin(), upper.end(), upper.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
    // No date: the pages are the same whenever they are built (a reproducible build).
    return fmt::format(".TH \"{}\" \"1\" \"\" \"binnacle {}\" \"Binnacle Manual\"\n.nh\n.ad l\n", roff_text(upper),
                       roff_text(s.version));
}

std::string name_section(const std::string& name, const std::string& description) {
    return ".SH NAME\n" + roff_text(name) + " \\- " + roff_text(description) + "\n";
}

std::string options_section(const char* heading, const std::vector<OptionInfo>& options, bool help) {
    std::string out = fmt::format(".SH {}\n", heading);
    for (const OptionInfo& o : options) {
        out += ".TP\n" + man_option_label(o) + "\n" + roff_text(o.description) + "\n";
        const std::string facts = man_option_facts(o);
        if (!facts.empty()) out += ".br\n" + facts + "\n";
    }
    if (help) out += ".TP\n" + man_bold("-h") + ", " + man_bold("--help") + "\nPrint the help (options and examples) and exit.\n";
    return out;
}

std::string examples_section(const std::string& examples) {
    if (examples.empty()) return {};
    std::string out = ".SH EXAMPLES\n.nf\n";
    std::size_t b = 0;
    while (b < examples.size()) {
        auto e = examples.find('\n', b);
        if (e == std::string::npos) e = examples.size();
        out += roff_text(examples.substr(b, e - b)) + "\n";
        b = e + 1;
    }
    return out + ".fi\n";
}

std::string exit_status_section() {
    return fmt::format(
        ".SH EXIT STATUS\n.TP\n{}\nSuccess.\n.TP\n{}\nFailure (a file that cannot be written, a system error).\n"
        ".TP\n{}\nBad input: one line on standard error names the input, the line, the field and the reason, "
        "and nothing is written.\n",
        exit_ok, exit_failure, exit_bad_input);
}

std::string see_also_section(const std::vector<std::string>& names) {
    std::string out = ".SH SEE ALSO\n";
    for (std::size_t i = 0; i < names.size(); ++i)
        out += ".BR " + roff_text(names[i]) + " (1)" + (i + 1 < names.size() ? "," : "") + "\n";
    return out;
}

/// The commands one word below `path` ("" for the top level).
std::vector<const CommandInfo*> man_children(const std::vector<CommandInfo>& table, const std::string& path) {
    std::vector<const CommandInfo*> out;
    const std::string prefix = path.empty() ? "" : path + " ";
    for (const CommandInfo& c : table)
        if (c.path.rfind(prefix, 0) == 0 && c.path.find(' ', prefix.size()) == std::string::npos && c.path != path)
            out.push_back(&c);
    return out;
}

std::string man_synopsis(const CommandInfo& c) {
    std::string out = ".SH SYNOPSIS\n" + man_bold("binnacle " + c.path);
    if (c.has_subcommands) return out + " " + man_italic("COMMAND") + " [" + man_italic("OPTIONS") + "]\n";
    for (const OptionInfo& o : c.options)
        if (!o.positional && o.required)
            out += " " + man_bold(o.long_names.empty() ? "-" + o.short_names.front() : "--" + o.long_names.front()) + " " +
                   man_italic(o.type.empty() ? "VALUE" : o.type);
    out += " [" + man_italic("OPTIONS") + "]";
    for (const OptionInfo& o : c.options)
        if (o.positional) out += " " + (o.required ? man_italic(o.name) : "[" + man_italic(o.name) + "]");
    return out + "\n";
}

}  // namespace

std::string roff_text(std::string_view text) {
    std::string out;
    out.reserve(text.size() + text.size() / 8);
    bool line_start = true;
    std::size_t i = 0;
    while (i < text.size()) {
        const char c = text[i];
        if (line_start && (c == '.' || c == '\'')) out += "\\&";
        line_start = c == '\n';
        const char32_t cp = next_code_point(text, i);
        if (cp >= 0x80) {
            out += fmt::format("\\[u{:04X}]", static_cast<std::uint32_t>(cp));
        } else if (cp == '\\') {
            out += "\\e";
        } else if (cp == '-') {
            out += "\\-";
        } else if (cp == '\'') {
            out += "\\(aq";
        } else if (cp == '`') {
            out += "\\(ga";
        } else {
            out += static_cast<char>(cp);
        }
    }
    return out;
}

std::string man_page_name(const std::string& path) {
    std::string name = "binnacle";
    if (!path.empty()) name += "-" + path;
    std::replace(name.begin(), name.end(), ' ', '-');
    return name;
}

ManPage command_man_page(const CommandInfo& c, const std::vector<CommandInfo>& table, const ManSettings& s) {
    ManPage page;
    page.name = man_page_name(c.path);
    std::string& r = page.roff;
    r = title_line(page.name, s) + name_section(page.name, c.description) + man_synopsis(c);
    r += ".SH DESCRIPTION\n" + man_bold("binnacle " + c.path) + ": " + roff_text(c.description) + ".\n";
    std::vector<std::string> see{"binnacle"};
    const auto space = c.path.rfind(' ');
    if (space != std::string::npos) see.push_back(man_page_name(c.path.substr(0, space)));
    if (c.has_subcommands) {
        r += ".SH COMMANDS\n";
        for (const CommandInfo* sub : man_children(table, c.path)) {
            r += ".TP\n" + man_bold(sub->path.substr(c.path.size() + 1)) + "\n" + roff_text(sub->description) + "\n" +
                 ".br\nSee " + man_bold(man_page_name(sub->path)) + "(1).\n";
            see.push_back(man_page_name(sub->path));
        }
    }
    r += options_section("OPTIONS", c.options, true);
    r += examples_section(c.examples) + exit_status_section() + see_also_section(see);
    r = with_fallbacks(std::move(r));
    return page;
}

std::vector<ManPage> man_pages(const CommandInfo& program, const std::vector<CommandInfo>& table, const ManSettings& s) {
    std::vector<ManPage> pages;
    ManPage top;
    top.name = "binnacle";
    std::string& r = top.roff;
    r = title_line("binnacle", s) + name_section("binnacle", program.description);
    r += ".SH SYNOPSIS\n" + man_bold("binnacle") + " " + man_italic("COMMAND") + " [" + man_italic("OPTIONS") + "]\n.br\n" +
         man_bold("binnacle --version") + "\n";
    r += ".SH DESCRIPTION\n" + roff_text(program.description) +
         ".\n.PP\nEach command has its own page, named after its words: " + man_bold("binnacle-actualize") + "(1), " +
         man_bold("binnacle-observe-sun") + "(1). " + man_bold("binnacle COMMAND --help") +
         " prints the same options and examples.\n";
    r += options_section("GLOBAL OPTIONS", program.options, true);
    r += ".SH COMMANDS\n";
    std::vector<std::string> see;
    for (const CommandInfo& c : table) {
        r += ".TP\n" + man_bold(c.path) + "\n" + roff_text(c.description) + "\n";
        see.push_back(man_page_name(c.path));
    }
    r += examples_section(program.examples);
    r += ".SH ENVIRONMENT\n"
         ".TP\n.B BINNACLE_DB\nThe compass record file, when no " + man_bold("--db") + " is given.\n"
         ".TP\n.B XDG_DATA_HOME\nWithout " + man_bold("BINNACLE_DB") + ", the record is " +
         man_italic("$XDG_DATA_HOME/binnacle/binnacle.db") + ".\n"
         ".TP\n.B HOME\nWithout either, the record is " + man_italic("~/.local/share/binnacle/binnacle.db") + ".\n"
         ".TP\n.B BINNACLE_DATA\nThe directory of the World Magnetic Model's coefficient files (" +
         man_italic("WMM2025.wmm") + " and its " + man_italic(".cof") + "), when no " + man_bold("--data-dir") + " is given.\n"
         ".TP\n.B BINNACLE_PROGRAM\nSet by " + man_bold("binnacle") +
         " when it runs the full program for a command; the workbench (" + man_bold("binnacle serve") +
         ") runs this executable for its requests.\n";
    r += ".SH FILES\n"
         ".TP\n" + man_italic("~/.local/share/binnacle/binnacle.db") + "\nThe compass record (SQLite): vessels, compasses, "
         "swings, actualizations. " + man_bold("--db") + ", " + man_bold("BINNACLE_DB") + " or " + man_bold("XDG_DATA_HOME") +
         " move it.\n"
         ".TP\n" + man_italic(s.data_dir) + "\nThe World Magnetic Model (WMM2025), read when a command is given " +
         man_bold("--variation WMM") + " or computes the field; " + man_bold("BINNACLE_DATA") + " or " + man_bold("--data-dir") +
         " name another directory.\n"
         ".TP\n" + man_italic(s.full_program_dir + "/binnacle-full") + "\nThe full program: " + man_bold("binnacle") +
         " runs it for " + man_bold("card") + ", " + man_bold("serve") + ", " + man_bold("options") + " and the top-level help.\n";
    r += exit_status_section() + see_also_section(see);
    r = with_fallbacks(std::move(r));
    pages.push_back(std::move(top));
    for (const CommandInfo& c : table) pages.push_back(command_man_page(c, table, s));
    return pages;
}

}  // namespace binnacle::cli
