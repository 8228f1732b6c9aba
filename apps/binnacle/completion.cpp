// Shell completion (completion.hpp), written from the option table.
#include "completion.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace binnacle::cli {

namespace {

/// `text` as one shell word in single quotes.
std::string sh_quote(const std::string& text) {
    std::string out = "'";
    for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

/// What the completion offers for an option's value: "flag" (it takes none), "one-of V…", "vessel",
/// "compass" (--compass of a command that also takes --vessel: that vessel's compasses), "file" or
/// "value" (anything: nothing to offer).
std::string completion_kind(const OptionInfo& o, bool command_has_vessel = false) {
    if (o.flag) return "flag";
    if (const auto values = enumerated_values(o.type); !values.empty()) {
        std::string kind = "one-of";
        for (const auto& v : values) kind += " " + v;
        return kind;
    }
    if (o.positional ? o.name == "VESSEL" : std::find(o.long_names.begin(), o.long_names.end(), "vessel") != o.long_names.end())
        return "vessel";
    if (command_has_vessel && !o.positional &&
        std::find(o.long_names.begin(), o.long_names.end(), "compass") != o.long_names.end())
        return "compass";
    if (o.names_file) return "file";
    return "value";
}

std::string completion_join(const std::vector<std::string>& words) {
    std::string out;
    for (const auto& w : words) out += (out.empty() ? "" : " ") + w;
    return out;
}

constexpr const char* bash_body = R"BASH(
# The "name" values, one a line, of what `$1 ARGS… --json [--db $2]` prints (pretty-printed JSON: one
# "name" key an entry). Quick (3 s at most), errors silenced.
_binnacle_json_names() {
    local b_prog="$1" b_db="$2" b_json
    shift 2
    local -a b_args
    b_args=("$@" --json)
    case "$b_db" in '~/'*) b_db="$HOME/${b_db#\~/}" ;; esac
    [ -n "$b_db" ] && b_args+=(--db "$b_db")
    if command -v timeout >/dev/null 2>&1; then
        b_json=$(timeout 3 "$b_prog" "${b_args[@]}" 2>/dev/null </dev/null)
    else
        b_json=$("$b_prog" "${b_args[@]}" 2>/dev/null </dev/null)
    fi
    printf '%s\n' "$b_json" | sed -n 's/^ *"name": "\(.*\)",\{0,1\}$/\1/p' | sed 's/\\"/"/g; s/\\\\/\\/g'
}

# The vessel names of the record ($2: the --db of the line, or ''; $1 the program).
_binnacle_vessels() { _binnacle_json_names "$1" "$2" vessel list; }

# The compass names of the vessel $3 (as typed on the line) in the record $2; nothing without a vessel.
_binnacle_compasses() {
    local b_vessel="${3//\\ / }"
    case "$b_vessel" in \"*\" | \'*\') b_vessel="${b_vessel:1:${#b_vessel}-2}" ;; esac
    [ -n "$b_vessel" ] || return 0
    _binnacle_json_names "$1" "$2" compass list --vessel "$b_vessel"
}

# COMPREPLY: the names (one a line, $1) that begin with $2, escaped (Example\ One), or as they are after
# an opening quote.
_binnacle_names() {
    local IFS=$'\n' b_name b_q
    for b_name in $1; do
        case "$2" in
        \"* | \'*) [[ "$b_name" == "${2:1}"* ]] && COMPREPLY+=("$b_name") ;;
        *)
            b_q=$(printf '%q' "$b_name")
            [[ "$b_q" == "$2"* ]] && COMPREPLY+=("$b_q")
            ;;
        esac
    done
}

# COMPREPLY: the values of one kind (_binnacle_option_kind) that begin with $2; $3 the program, $4 the
# --db, $5 the --vessel of the line.
_binnacle_values() {
    local IFS=$'\n' b_name b_q
    COMPREPLY=()
    case "$1" in
    one-of\ *)
        b_q="${1#one-of }"
        COMPREPLY=($(IFS=' ' && compgen -W "$b_q" -- "$2"))
        ;;
    file)
        type compopt >/dev/null 2>&1 && compopt -o filenames 2>/dev/null
        COMPREPLY=($(compgen -f -- "$2"))
        ;;
    vessel) _binnacle_names "$(_binnacle_vessels "$3" "$4")" "$2" ;;
    compass) _binnacle_names "$(_binnacle_compasses "$3" "$4" "$5")" "$2" ;;
    esac
}

_binnacle_complete() {
    # Under zsh's bashcompinit: arrays from 0 and words split, as in bash.
    [ -n "${ZSH_VERSION-}" ] && emulate -L ksh
    local b_cur="${COMP_WORDS[COMP_CWORD]}" b_prog="${COMP_WORDS[0]}"
    local b_cmd='' b_db='' b_vessel='' b_pending='' b_positionals='' b_word b_opt b_i
    COMPREPLY=()
    command -v "$b_prog" >/dev/null 2>&1 || b_prog=binnacle
    # The words before the cursor: the command's path, an option waiting for its value, the --db.
    for ((b_i = 1; b_i < COMP_CWORD; b_i++)); do
        b_word="${COMP_WORDS[b_i]}"
        if [ -n "$b_pending" ]; then
            [ "$b_word" = '=' ] && continue  # --db=FILE, split at '=' by COMP_WORDBREAKS
            [ "$b_pending" = --db ] && b_db="$b_word"
            [ "$b_pending" = --vessel ] && b_vessel="$b_word"
            b_pending=''
            continue
        fi
        case "$b_word" in
        -*=*)
            [ "${b_word%%=*}" = --db ] && b_db="${b_word#*=}"
            [ "${b_word%%=*}" = --vessel ] && b_vessel="${b_word#*=}"
            continue
            ;;
        -*)
            _binnacle_option_kind "$b_cmd" "$b_word"
            case "$REPLY" in flag | '') ;; *) b_pending="$b_word" ;; esac
            continue
            ;;
        esac
        _binnacle_subcommands "$b_cmd"
        if [ -z "$b_positionals" ] && [[ " $REPLY " == *" $b_word "* ]]; then
            b_cmd="${b_cmd:+$b_cmd }$b_word"
        else
            b_positionals="${b_positionals:+$b_positionals }$b_word"
        fi
    done
    if [ -n "$b_pending" ]; then
        [ "$b_cur" = '=' ] && b_cur=''
        _binnacle_option_kind "$b_cmd" "$b_pending"
        _binnacle_values "$REPLY" "$b_cur" "$b_prog" "$b_db" "$b_vessel"
        return 0
    fi
    case "$b_cur" in
    --*=*)
        # --by=ma as one word (a COMP_WORDBREAKS without '='): the value after the option and '='.
        b_opt="${b_cur%%=*}"
        _binnacle_option_kind "$b_cmd" "$b_opt"
        _binnacle_values "$REPLY" "${b_cur#*=}" "$b_prog" "$b_db" "$b_vessel"
        for b_i in "${!COMPREPLY[@]}"; do COMPREPLY[b_i]="$b_opt=${COMPREPLY[b_i]}"; done
        return 0
        ;;
    -*)
        _binnacle_options "$b_cmd"
        COMPREPLY=($(compgen -W "$REPLY" -- "$b_cur"))
        return 0
        ;;
    esac
    _binnacle_subcommands "$b_cmd"
    if [ -n "$REPLY" ] && [ -z "$b_positionals" ]; then
        COMPREPLY=($(compgen -W "$REPLY" -- "$b_cur"))
        return 0
    fi
    # A positional argument: the words of a command (binnacle options observe su…), a vessel, a file.
    _binnacle_positional "$b_cmd"
    case "$REPLY" in
    command)
        _binnacle_subcommands "$b_positionals"
        COMPREPLY=($(compgen -W "$REPLY" -- "$b_cur"))
        ;;
    none) ;;
    *) _binnacle_values "$REPLY" "$b_cur" "$b_prog" "$b_db" ;;
    esac
    return 0
}
)BASH";

}  // namespace

std::string bash_completion(const std::vector<CommandInfo>& table, const CommandInfo& program) {
    std::string subcommands, options, kinds, positionals;
    auto children = [&](const std::string& path) {
        std::vector<std::string> names;
        const std::string prefix = path.empty() ? "" : path + " ";
        for (const CommandInfo& c : table)
            if (c.path != path && c.path.rfind(prefix, 0) == 0 && c.path.find(' ', prefix.size()) == std::string::npos)
                names.push_back(c.path.substr(prefix.size()));
        return names;
    };
    auto add_command = [&](const CommandInfo& c) {
        const std::string key = sh_quote(c.path);
        if (c.has_subcommands) subcommands += fmt::format("    {}) REPLY={} ;;\n", key, sh_quote(completion_join(children(c.path))));
        std::vector<std::string> names;
        std::string positional_kind;
        const bool has_vessel = std::any_of(c.options.begin(), c.options.end(), [](const OptionInfo& o) {
            return !o.positional && std::find(o.long_names.begin(), o.long_names.end(), "vessel") != o.long_names.end();
        });
        for (const OptionInfo& o : c.options) {
            if (o.positional) {
                // The words of `binnacle options COMMAND` are a command's; another positional reads a file
                // (or "-"), unless it names a vessel.
                if (positional_kind.empty())
                    positional_kind = c.path == "options" && o.name == "COMMAND" ? "command"
                                      : completion_kind(o) == "vessel"             ? "vessel"
                                                                               : "file";
                continue;
            }
            std::vector<std::string> spelled;
            for (const auto& s : o.short_names) spelled.push_back("-" + s);
            for (const auto& l : o.long_names) spelled.push_back("--" + l);
            std::string pattern;
            for (const auto& s : spelled) {
                names.push_back(s);
                pattern += (pattern.empty() ? "" : " | ") + sh_quote(c.path + "|" + s);
            }
            if (!pattern.empty())
                kinds += fmt::format("    {}) REPLY={} ;;\n", pattern, sh_quote(completion_kind(o, has_vessel)));
        }
        names.push_back("--help");
        options += fmt::format("    {}) REPLY={} ;;\n", key, sh_quote(completion_join(names)));
        if (!c.path.empty() && !c.has_subcommands)
            positionals += fmt::format("    {}) REPLY={} ;;\n", key, sh_quote(positional_kind.empty() ? "none" : positional_kind));
    };
    add_command(program);
    for (const CommandInfo& c : table) add_command(c);

    std::string out =
        "# bash completion for binnacle. Written by `binnacle options --completion bash` from the option table\n"
        "# (the very definitions the program parses its command line with): do not edit.\n"
        "\n# The subcommands of a command's words ('' the program itself), in REPLY.\n"
        "_binnacle_subcommands() {\n    case \"$1\" in\n" +
        subcommands + "    *) REPLY='' ;;\n    esac\n}\n" +
        "\n# The options of a command's words, in REPLY.\n"
        "_binnacle_options() {\n    case \"$1\" in\n" +
        options + "    *) REPLY='--help' ;;\n    esac\n}\n" +
        "\n# What an option of a command takes ($1 the command's words, $2 the option), in REPLY: flag,\n"
        "# one-of VALUE..., vessel, compass, file, value (anything); '' for an option the command does not have.\n"
        "_binnacle_option_kind() {\n    case \"$1|$2\" in\n" +
        "    *'|-h' | *'|--help' | '|--version') REPLY=flag ;;\n" + kinds + "    *) REPLY='' ;;\n    esac\n}\n" +
        "\n# What a command's positional argument is, in REPLY: file, vessel, command, none.\n"
        "_binnacle_positional() {\n    case \"$1\" in\n" +
        positionals + "    *) REPLY=none ;;\n    esac\n}\n" + bash_body + "\ncomplete -F _binnacle_complete binnacle\n";
    return out;
}

std::string zsh_completion(const std::vector<CommandInfo>& table, const CommandInfo& program) {
    return "#compdef binnacle\n"
           "# zsh completion for binnacle: the bash completion (binnacle options --completion bash) under zsh's\n"
           "# bashcompinit. Written by `binnacle options --completion zsh`: do not edit.\n"
           "autoload -U +X bashcompinit && bashcompinit\n\n" +
           bash_completion(table, program) +
           "\n# Autoloaded for the first completion: complete this one too.\n"
           "if (( ${+compstate} )); then\n    _bash_complete -F _binnacle_complete \"$@\"\nfi\n";
}

}  // namespace binnacle::cli
