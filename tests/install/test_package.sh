#!/usr/bin/env bash
# The Debian packages as a user gets them: built by CPack from the build tree, checked with lintian and
# with the package tools' own view of them, installed with dpkg into a throw-away root (no container: dpkg
# --root, with --force-depends since that root holds no other package), and used from there: the program
# finds its data and binnacle-full without --data-dir, `field`, `analyze` and `card` work, the man pages
# render without a warning, the bash completion completes, the service and desktop files are in place.
# Usage: test_package.sh BUILD_DIR SOURCE_DIR VERSION
set -euo pipefail
build=$1 src=$2 version=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
passed=0
fail() { echo "FAIL: $*"; echo "$passed passed, 1 failed"; exit 1; }
ok() { passed=$((passed + 1)); echo "ok: $*"; }

# --- Build: one command (what scripts/package runs after the build).
(cd "$build" && cpack -B "$tmp/out") > "$tmp/cpack.log" 2>&1 || { cat "$tmp/cpack.log"; fail "cpack"; }
deb=$tmp/out/binnacle_${version}_amd64.deb
dev=$tmp/out/binnacle-dev_${version}_amd64.deb
[ -f "$deb" ] && [ -f "$dev" ] || { ls -l "$tmp/out"; fail "no binnacle_${version}_amd64.deb and binnacle-dev_${version}_amd64.deb"; }
[ "$(dpkg-deb -f "$deb" Version)" = "$version" ] || fail "the package's Version is not $version"
[ "$(dpkg-deb -f "$deb" Package)" = binnacle ] && [ "$(dpkg-deb -f "$dev" Package)" = binnacle-dev ] || fail "package names"
ok "cpack built binnacle_${version}_amd64.deb and binnacle-dev_${version}_amd64.deb"

# --- Depends: every shared library the two executables need (readelf's NEEDED) belongs to a Debian
# package (dpkg -S, the host's own database) that the binnacle package depends on.
mkdir -p "$tmp/x"
dpkg-deb -x "$deb" "$tmp/x"
depends=$(dpkg-deb -f "$deb" Depends)
# (No pipeline here ends early: under pipefail a writer cut off by `head` or awk's `exit` fails the script.)
ldcache=$(ldconfig -p)
for exe in "$tmp/x/usr/bin/binnacle" "$tmp/x/usr/libexec/binnacle/binnacle-full"; do
  for lib in $(readelf -d "$exe" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p'); do
    path=$(awk -v l="$lib" '$1 == l && /x86-64/ && !found { print $NF; found = 1 }' <<< "$ldcache")
    [ -n "$path" ] || fail "$lib (NEEDED by $exe) is not on this machine"
    owner=$(dpkg -S "$(readlink -f "$path")" 2>/dev/null | sed -n '1s/:.*//p' || true)
    [ -n "$owner" ] || owner=$(dpkg -S "$path" 2>/dev/null | sed -n '1s/:.*//p' || true)
    [ -n "$owner" ] || fail "no Debian package owns $path ($lib)"
    names=$(sed 's/ *([^)]*)//g; s/, */\n/g; s/ *| */\n/g' <<< "$depends")
    grep -Fxq "$owner" <<< "$names" || fail "Depends lacks $owner, which has $lib: $depends"
  done
done
grep -q "fonts-dejavu-core" <<< "$depends" || fail "Depends lacks fonts-dejavu-core (the card's font)"
if readelf -d "$tmp/x/usr/bin/binnacle" | grep -q 'libcairo'; then fail "binnacle (not binnacle-full) links cairo"; fi
ok "Depends ($depends) covers every library linked"

# --- lintian: no error (warnings and notes are printed for the reader).
lintian --tag-display-limit 0 "$deb" "$dev" > "$tmp/lintian.txt" 2>&1 || true
sed 's/^/  lintian: /' "$tmp/lintian.txt" | grep -v "running with root privileges" || true
if grep -q '^E: ' "$tmp/lintian.txt"; then fail "lintian reports errors"; fi
ok "lintian: no errors"

# --- Install into a throw-away root.
root=$tmp/root
mkdir -p "$root/var/lib/dpkg/info" "$root/var/lib/dpkg/updates" "$root/var/lib/dpkg/triggers"
touch "$root/var/lib/dpkg/status" "$root/var/lib/dpkg/available"
dpkg --root="$root" --force-depends --force-not-root --force-script-chrootless --log=/dev/null --no-triggers \
  -i "$deb" "$dev" > "$tmp/dpkg.log" 2>&1 || { cat "$tmp/dpkg.log"; fail "dpkg -i into the throw-away root"; }
dpkg --root="$root" -s binnacle | grep -q "^Status: install ok installed" || fail "dpkg does not list binnacle as installed"
grep -qx "/etc/binnacle/monitor.conf" "$root/var/lib/dpkg/info/binnacle.conffiles" ||
  fail "/etc/binnacle/monitor.conf is not a conffile"
for f in usr/bin/binnacle usr/libexec/binnacle/binnacle-full usr/share/binnacle/wmm/wmm2025.wmm \
         usr/share/binnacle/wmm/wmm2025.wmm.cof usr/share/doc/binnacle/copyright usr/share/doc/binnacle/changelog.gz \
         usr/share/man/man1/binnacle.1.gz usr/share/man/man1/binnacle-actualize.1.gz \
         usr/share/bash-completion/completions/binnacle lib/systemd/system/binnacle-monitor.service \
         etc/binnacle/monitor.conf usr/share/applications/binnacle-workbench.desktop \
         usr/share/icons/hicolor/scalable/apps/binnacle.svg usr/include/binnacle/core/model.hpp; do
  [ -e "$root/$f" ] || fail "the installed root has no /$f"
done
ok "dpkg installed both packages into the root"

# --- The installed program, run from the root with a clean environment (no BINNACLE_DATA, no build tree
# on PATH, HOME of its own).
home=$tmp/home
mkdir -p "$home"
run() { env -i PATH="$root/usr/bin:/usr/bin:/bin" HOME="$home" LC_ALL=C.UTF-8 TZ=UTC "$@"; }
v=$(run binnacle --version)
[[ $v =~ ^binnacle\ ${version//./\\.}\ \(commit\ ([0-9a-f]{12}(-dirty)?|unknown)\)$ ]] || fail "--version printed '$v'"
commit=${BASH_REMATCH[1]%-dirty}
if [ "$commit" != unknown ] && [ -d "$src/.git" ]; then
  git -C "$src" cat-file -e "$commit^{commit}" 2>/dev/null || fail "--version names $commit, which is no commit of $src"
fi
ok "binnacle --version: $v"

run binnacle field --lat 54 --lon 10 --date 2026-06-01 --json > "$tmp/field.json" || fail "binnacle field"
grep -q '"valid_to": 2030.0' "$tmp/field.json" || fail "binnacle field: $(cat "$tmp/field.json")"
# The data it read is the root's: change the root's copy of the model's validity, and the answer follows.
sed -i 's/^MaxTime .*/MaxTime         2031/' "$root/usr/share/binnacle/wmm/wmm2025.wmm"
run binnacle field --lat 54 --lon 10 --date 2026-06-01 --json > "$tmp/field2.json" || fail "binnacle field (2)"
grep -q '"valid_to": 2031.0' "$tmp/field2.json" ||
  fail "binnacle field did not read the installed root's /usr/share/binnacle/wmm: $(grep valid_to "$tmp/field2.json")"
ok "binnacle field reads the installed data without --data-dir"

run binnacle analyze "$src/examples/swing.csv" > "$tmp/analyze.txt" || fail "binnacle analyze"
grep -q "Deviation table" "$tmp/analyze.txt" || fail "binnacle analyze printed no deviation table"
ok "binnacle analyze examples/swing.csv"

db=$home/record.db
run binnacle vessel add --db "$db" --name "Example" --imo 9074729 > /dev/null || fail "binnacle vessel add"
run binnacle compass add --db "$db" --vessel 9074729 --role standard > /dev/null || fail "binnacle compass add"
run binnacle swing record "$src/examples/swing.csv" --db "$db" --vessel 9074729 --date 2026-11-28 > /dev/null ||
  fail "binnacle swing record"
run binnacle card --db "$db" --vessel 9074729 --date 2026-12-01 -o "$tmp/card.pdf" || fail "binnacle card (runs binnacle-full)"
pdfinfo "$tmp/card.pdf" > "$tmp/pdfinfo.txt" || fail "the card is not a PDF"
grep -q "^Creator: *binnacle $version" "$tmp/pdfinfo.txt" || fail "the card's PDF was not written by binnacle $version"
ok "binnacle card wrote a PDF (through the installed binnacle-full)"

# --- The man pages: every page renders without a warning; `man -l` shows the command's options.
n=0
for page in "$root"/usr/share/man/man1/*.1.gz; do
  warn=$(zcat "$page" | groff -man -ww -z 2>&1) || fail "groff failed on $(basename "$page")"
  [ -z "$warn" ] || fail "groff warns on $(basename "$page"): $warn"
  n=$((n + 1))
done
[ "$n" -ge 20 ] || fail "only $n man pages"
MANWIDTH=100 man -l "$root/usr/share/man/man1/binnacle-actualize.1.gz" 2> "$tmp/man.err" | col -b > "$tmp/man.txt"
[ ! -s "$tmp/man.err" ] || fail "man -l warns: $(cat "$tmp/man.err")"
grep -q -- "--hk-ratio" "$tmp/man.txt" || fail "man binnacle-actualize shows no --hk-ratio"
grep -q "$version" "$tmp/man.txt" || fail "man binnacle-actualize does not name version $version"
ok "$n man pages render without a warning (groff -ww -z, man -l)"

# --- Bash completion, sourced from the root as bash-completion would, the program from the root's PATH.
comp=$(env -i PATH="$root/usr/bin:/usr/bin:/bin" HOME="$home" bash --norc --noprofile -c '
  source "$1"
  spec=$(complete -p binnacle) || exit 3
  fn=$(sed -n "s/.*-F \([^ ]*\).*/\1/p" <<< "$spec")
  COMP_WORDS=(binnacle actu); COMP_CWORD=1; COMP_LINE="binnacle actu"; COMP_POINT=${#COMP_LINE}
  "$fn" binnacle actu binnacle
  printf "%s\n" "${COMPREPLY[@]}"' _ "$root/usr/share/bash-completion/completions/binnacle") ||
  fail "the installed bash completion did not load"
grep -qx "actualize" <<< "$comp" || fail "completing 'binnacle actu' gave: $comp"
ok "bash completion from the installed tree completes 'binnacle actu' to actualize"

# --- The service and the desktop entry.
unit=$root/lib/systemd/system/binnacle-monitor.service
grep -q "^ExecStart=/usr/bin/binnacle .*nmea" "$unit" || fail "the unit's ExecStart does not run /usr/bin/binnacle nmea"
grep -q "^EnvironmentFile=.*/etc/binnacle/monitor.conf" "$unit" || fail "the unit does not read /etc/binnacle/monitor.conf"
[ ! -e "$root/etc/systemd/system/multi-user.target.wants/binnacle-monitor.service" ] || fail "the unit is enabled"
desktop-file-validate "$root/usr/share/applications/binnacle-workbench.desktop" > "$tmp/desktop.txt" 2>&1 ||
  fail "desktop-file-validate: $(cat "$tmp/desktop.txt")"
[ ! -s "$tmp/desktop.txt" ] || fail "desktop-file-validate: $(cat "$tmp/desktop.txt")"
grep -q "^Exec=binnacle serve .*--open" "$root/usr/share/applications/binnacle-workbench.desktop" ||
  fail "the desktop entry does not start binnacle serve --open"
ok "the monitor's unit (not enabled) and the workbench's desktop entry are installed and valid"

# --- binnacle-dev: a consumer built against the root's CMake package.
cmake -S "$src/tests/install/consumer" -B "$tmp/consumer" -G Ninja -DCMAKE_PREFIX_PATH="$root/usr" \
  -DCMAKE_BUILD_TYPE=Release > "$tmp/configure.log" 2>&1 || { cat "$tmp/configure.log"; fail "configuring the consumer"; }
cmake --build "$tmp/consumer" > "$tmp/build.log" 2>&1 || { cat "$tmp/build.log"; fail "building the consumer"; }
[ "$("$tmp/consumer/consumer")" = "1.00005" ] || fail "the consumer built against binnacle-dev printed a wrong δ"
ok "binnacle-dev: find_package(binnacle) from the installed root builds and runs a consumer"

dpkg --root="$root" --force-not-root --force-script-chrootless --log=/dev/null --no-triggers -r binnacle-dev binnacle \
  > "$tmp/remove.log" 2>&1 || { cat "$tmp/remove.log"; fail "dpkg -r"; }
[ ! -e "$root/usr/bin/binnacle" ] || fail "dpkg -r left /usr/bin/binnacle"
[ -e "$root/etc/binnacle/monitor.conf" ] || fail "dpkg -r removed the conffile (only --purge should)"
ok "dpkg -r removes the packages and keeps the configuration"
echo "$passed passed, 0 failed"
