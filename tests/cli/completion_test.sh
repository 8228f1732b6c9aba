#!/usr/bin/env bash
# The shell completion the build wrote (build/completion/binnacle, _binnacle), driven as bash drives it
# (issue 17, item 3): COMP_WORDS, COMP_CWORD, COMP_LINE and COMP_POINT set, the function that
# `complete -p binnacle` names called in a `bash --norc` without the bash-completion package's helpers,
# COMPREPLY compared with the values written out here by hand from the commands' --help. The same cases
# under zsh's bashcompinit with the zsh file. The vessel names come from a record made by
# `binnacle vessel add` (one name with a space), the compass names from `binnacle compass add`.
# Usage: completion_test.sh BINNACLE COMPLETION_DIR
set -uo pipefail
binnacle=$(readlink -f "$1")
dir=$(readlink -f "$2")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir "$tmp/bin" "$tmp/files"
ln -s "$binnacle" "$tmp/bin/binnacle"
# binnacle-full beside it, as in an install (binnacle finds it beside itself, else in libexec)
[ -x "$(dirname "$binnacle")/binnacle-full" ] && ln -s "$(dirname "$binnacle")/binnacle-full" "$tmp/bin/binnacle-full"
export PATH="$tmp/bin:/usr/bin:/bin" HOME="$tmp" BINNACLE_DB="$tmp/default.db" LC_ALL=C.UTF-8
binnacle vessel add --name "Example One" --db "$tmp/two.db" >/dev/null || exit 1
binnacle vessel add --name Baltic --db "$tmp/two.db" >/dev/null || exit 1
binnacle vessel add --name Elsewhere >/dev/null || exit 1  # the record of $BINNACLE_DB
binnacle compass add --vessel "Example One" --role standard --db "$tmp/two.db" >/dev/null || exit 1
binnacle compass add --vessel "Example One" --role steering --name "wheel house" --db "$tmp/two.db" >/dev/null || exit 1
touch "$tmp/files/swing one.csv" "$tmp/files/swing2.csv"

failures=0
# check SHELL LINE EXPECTED...: the completions of LINE (the cursor at its end), sorted, one a line.
check() {
    local shell=$1 line=$2
    shift 2
    local want got
    want=$(printf '%s\n' "$@" | sort)
    got=$(cd "$tmp" && LINE="$line" "$shell" "$dir" 2>&1 | sort)
    if [ "$got" != "$want" ]; then
        echo "FAIL ($shell_name): '$line'"
        echo "  expected: $(echo "$want" | tr '\n' '|')"
        echo "  got:      $(echo "$got" | tr '\n' '|')"
        failures=$((failures + 1))
    fi
}

# The driver: bash --norc sources the script, finds the function with complete -p, splits LINE into
# words as readline does (at blanks, '=' its own word), and prints COMPREPLY one a line.
bash_driver() {
    bash --norc --noprofile -c '
        source "$1/binnacle" || exit 1
        spec=$(complete -p binnacle) || { echo "no complete -p binnacle"; exit 1; }
        fn=$(sed -n "s/.*-F \([^ ]*\) .*/\1/p" <<<"$spec")
        COMP_LINE=$LINE; COMP_POINT=${#LINE}
        eval "COMP_WORDS=($(sed "s/=/ = /" <<<"$LINE" | sed "s/\x27/\\\\\x27/g"))"
        [[ "$LINE" == *" " ]] && COMP_WORDS+=("")
        COMP_CWORD=$((${#COMP_WORDS[@]} - 1))
        COMPREPLY=()
        "$fn" binnacle "${COMP_WORDS[COMP_CWORD]}" "${COMP_WORDS[COMP_CWORD-1]}"
        printf "%s\n" "${COMPREPLY[@]}"' driver "$1"
}
# The same under zsh: bashcompinit gives complete/compgen; the arrays of its words are 0-based there
# (the script's emulate -L ksh), as _bash_complete sets them.
zsh_driver() {
    zsh -f -c '
        autoload -U compinit && compinit -u -D
        source "$1/_binnacle" || exit 1
        [[ ${_comps[binnacle]-} == *_bash_complete*_binnacle_complete* ]] || { echo "binnacle not registered: ${_comps[binnacle]-}"; exit 1; }
        setopt ksharrays
        COMP_LINE=$LINE; COMP_POINT=${#LINE}
        eval "COMP_WORDS=($(sed "s/=/ = /" <<<"$LINE" | sed "s/\x27/\\\\\x27/g"))"
        [[ "$LINE" == *" " ]] && COMP_WORDS+=("")
        COMP_CWORD=$((${#COMP_WORDS[@]} - 1))
        unsetopt ksharrays
        # zsh gives the word typed as PREFIX (its compgen -f globs it), and filters the matches by it
        # (compadd), where bash has compgen do both
        cur=${COMP_WORDS[COMP_CWORD+1]}
        [[ $cur == "=" ]] && cur=""
        PREFIX=$cur
        COMPREPLY=()
        _binnacle_complete
        for m in "${COMPREPLY[@]}"; do [[ $m == "$cur"* ]] && print -r -- "$m"; done' driver "$1"
}

for shell_name in bash zsh; do
    if [ $shell_name = zsh ] && ! command -v zsh >/dev/null; then
        echo "FAIL: zsh is not installed (scripts/setup installs it)"
        failures=$((failures + 1))
        continue
    fi
    d=${shell_name}_driver
    check $d "binnacle ac" accuracy actualize
    check $d "binnacle a" accuracy actualize adjust analyze
    check $d "binnacle observe " amplitude bearing cog gnss gyro leading-line sun
    check $d "binnacle plot n" napier
    check $d "binnacle table --by " compass magnetic
    check $d "binnacle table --by=m" magnetic
    check $d "binnacle card --format " pdf png svg
    check $d "binnacle card --paper l" letter
    check $d "binnacle compass add --role st" standard steering
    check $d "binnacle correct --bar-side " aft forward
    check $d "binnacle observe sun --compass-" --compass-bearing --compass-course
    check $d "binnacle vessel add --n" --name --note
    check $d "binnacle --v" --version
    check $d "binnacle options --completion " bash zsh
    check $d "binnacle options observe s" sun
    check $d "binnacle table --step 10 --" --by --coefficients --csv --decimals --help --json --limit --output --step
    # files: for an option that names one, and an input file
    check $d "binnacle analyze files/sw" "files/swing one.csv" files/swing2.csv
    check $d "binnacle table -o files/swing2" files/swing2.csv
    # vessel names: from the record on the line (--db, before or after), else $BINNACLE_DB's
    check $d "binnacle status --db two.db --vessel " 'Example\ One' Baltic
    check $d "binnacle status --db two.db --vessel Ex" 'Example\ One'
    check $d "binnacle status --db=two.db --vessel Ex" 'Example\ One'
    check $d "binnacle card --vessel " Elsewhere
    check $d "binnacle vessel show --db two.db B" Baltic
    check $d "binnacle status --db missing.db --vessel "
    # compass names: the compasses of the --vessel on the line (a vessel without any offers none), only
    # where --compass names a compass (convert's --compass is a course)
    check $d "binnacle card --db two.db --vessel Example\\ One --compass " standard 'wheel\ house'
    check $d "binnacle history --db two.db --vessel=Example\\ One --compass w" 'wheel\ house'
    check $d "binnacle card --db two.db --vessel Baltic --compass "
    check $d "binnacle card --db two.db --compass "
    check $d "binnacle convert --compass "
    # an option that takes a free value offers nothing; one the command lacks does not eat a word
    check $d "binnacle table --step "
done

[ "$failures" -eq 0 ] && echo "shell completion: every case passed" || echo "shell completion: $failures failed"
exit $((failures > 0))
