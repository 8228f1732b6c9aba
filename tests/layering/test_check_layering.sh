#!/usr/bin/env bash
# The layering check (scripts/check-layering) on synthetic trees, and on a copy of the real one.
#
# Usage: tests/layering/test_check_layering.sh [REPO_ROOT]
#   Synthetic trees (three subsystems a <- b <- c): the clean tree passes; each deliberate violation fails with
#   exit 1 and names the file and the line; includes in comments, raw strings and #if 0 do not count.
#   With REPO_ROOT whose src/CMakeLists.txt declares binnacle_subsystem() calls: a copy of its include/ src/
#   apps/ tests/ bench/ fuzz/ passes, then fails once the lowest subsystem's first public header includes the
#   highest subsystem's header. CHECK_LAYERING overrides the script under test.
# The last line of the output is "N passed, N failed"; the exit status is nonzero on any failure.
set -u

here=$(cd "$(dirname "$0")" && pwd)
script=${CHECK_LAYERING:-$here/../../scripts/check-layering}
real_root=${1:-}

work=$(mktemp -d "${TMPDIR:-/tmp}/check-layering.XXXXXX")
trap 'rm -rf "$work"' EXIT

passed=0
failed=0
pass() { passed=$((passed + 1)); echo "ok   $1"; }
fail() {
  failed=$((failed + 1))
  echo "FAIL $1"
  if [ -n "${2:-}" ]; then printf '%s\n' "$2" | sed 's/^/     | /'; fi
}

# run_check DIR: sets $out (stdout and stderr) and $rc.
run_check() {
  out=$(python3 "$script" "$1" 2>&1)
  rc=$?
}

# put FILE: writes standard input to FILE (under the current tree), creating its directory.
put() { mkdir -p "$(dirname "$1")" && cat >"$1"; }

# append FILE TEXT: appends the line TEXT to FILE and prints its line number.
append() {
  if [ -s "$1" ] && [ -n "$(tail -c 1 "$1")" ]; then echo >>"$1"; fi
  printf '%s\n' "$2" >>"$1"
  wc -l <"$1" | tr -d ' '
}

# line_of FILE PATTERN: the number of the first line of FILE holding the fixed string PATTERN.
line_of() { grep -nF -- "$2" "$1" | head -n 1 | cut -d: -f1; }

make_clean_tree() {
  local t=$1
  mkdir -p "$t" && cd "$t" || exit 2
  put src/CMakeLists.txt <<'EOF'
# Three subsystems: a <- b <- c.
function(binnacle_subsystem name)  # a stand-in: only the calls matter to the check
endfunction()

binnacle_subsystem(a
  SOURCES a.cpp impl.cpp detail/x.cpp   # the base: DEPENDS absent
  LINK PUBLIC fmt::fmt PRIVATE Eigen3::Eigen)
binnacle_subsystem(b SOURCES b.cpp
  DEPENDS a          # b sits on a
  LINK PRIVATE ${SOME_LIBRARIES} nlohmann_json::nlohmann_json)
binnacle_subsystem(c
  SOURCES c.cpp  # comment )
  DEPENDS a b
  LINK INTERFACE "quoted;target" PRIVATE nlohmann_json::nlohmann_json)
add_library(binnacle INTERFACE)
EOF
  put src/version.hpp.in <<'EOF'
#pragma once
inline constexpr const char* version_string = "@PROJECT_VERSION@";
EOF
  put include/binnacle/a/a.hpp <<'EOF'
#pragma once
// The base of the synthetic tree.
#include <string>
#include <vector>
namespace a { int f(); }
EOF
  put include/binnacle/a/detail/util.hpp <<'EOF'
#pragma once
#include "binnacle/a/a.hpp"
EOF
  put include/binnacle/b/b.hpp <<'EOF'
#pragma once
#include "binnacle/a/a.hpp"
#include <nlohmann/json_fwd.hpp>
namespace b { int g(); }
EOF
  put include/binnacle/c/c.hpp <<'EOF'
#pragma once
#include "binnacle/b/b.hpp"
#include "binnacle/a/detail/util.hpp"
#include "binnacle/version.hpp"
#include <fmt/format.h>
namespace c { int h(); }
EOF
  put src/a/impl.hpp <<'EOF'
#pragma once
int impl();
EOF
  put src/a/impl.cpp <<'EOF'
#include "impl.hpp"
int impl() { return 1'000'000; }
EOF
  put src/a/a.cpp <<'EOF'
#include "binnacle/a/a.hpp"

#include <Eigen/Dense>
#include <cairo.h>

#include "impl.hpp"
int a::f() { return impl(); }
EOF
  put src/a/detail/x.cpp <<'EOF'
#include "../impl.hpp"
#include "impl.hpp"
EOF
  put src/b/b.cpp <<'EOF'
#include "binnacle/b/b.hpp"
#include "binnacle/a/a.hpp"
#include <nlohmann/json.hpp>
int b::g() { return a::f(); }
EOF
  put src/c/c.cpp <<'EOF'
#include "binnacle/c/c.hpp"
#   include <binnacle/a/a.hpp>
#include "binnacle/b/b.hpp"
#include <nlohmann/json.hpp>
const char* s = "#include \"binnacle/flat.hpp\"";  // not a directive
int c::h() { return b::g(); }
EOF
  put apps/tool/local.hpp <<'EOF'
#pragma once
EOF
  put apps/tool/main.cpp <<'EOF'
#include "binnacle/c/c.hpp"
#include "binnacle/a/a.hpp"
#include "binnacle/version.hpp"
#include "local.hpp"
#include <CLI/CLI.hpp>
#include <httplib.h>
int main() { return c::h(); }
EOF
  put tests/a/test_util.hpp <<'EOF'
#pragma once
EOF
  put tests/a/test_a.cpp <<'EOF'
#include "binnacle/a/a.hpp"
#include "test_util.hpp"
#include <gtest/gtest.h>
EOF
  put bench/bench_c.cpp <<'EOF'
#include "binnacle/c/c.hpp"
EOF
  # Never walked.
  put tests/e2e/node_modules/pkg/native.h <<'EOF'
#include "../src/whatever.h"
EOF
  cd - >/dev/null || exit 2
}

clean="$work/clean"
make_clean_tree "$clean"
case_no=0
# new_case: a fresh copy of the clean tree; sets $t.
new_case() {
  case_no=$((case_no + 1))
  t="$work/case$case_no"
  cp -R "$clean" "$t"
}

# expect_clean NAME DIR
expect_clean() {
  run_check "$2"
  if [ "$rc" -eq 0 ] && printf '%s\n' "$out" | tail -n 1 | grep -q 'no violation$'; then
    pass "$1"
  else
    fail "$1 (expected exit 0 and no violation, got exit $rc)" "$out"
  fi
}

# expect_violation NAME DIR "FILE:LINE: RULE:" [SUBSTRING [COUNT]]: exit 1, a line beginning with the prefix
# (and holding SUBSTRING), and COUNT violations in all (default 1).
expect_violation() {
  local name=$1 dir=$2 prefix=$3 substring=${4:-} count=${5:-1}
  run_check "$dir"
  local line
  line=$(printf '%s\n' "$out" | awk -v p="$prefix" 'index($0, p) == 1' | head -n 1)
  local plural=s
  [ "$count" -eq 1 ] && plural=
  if [ "$rc" -ne 1 ]; then
    fail "$name (expected exit 1, got $rc)" "$out"
  elif [ -z "$line" ]; then
    fail "$name (no line beginning with '$prefix')" "$out"
  elif [ -n "$substring" ] && [[ "$line" != *"$substring"* ]]; then
    fail "$name (the line lacks '$substring')" "$out"
  elif ! printf '%s\n' "$out" | tail -n 1 | grep -q ", $count violation$plural\$"; then
    fail "$name (expected $count violation$plural in all)" "$out"
  else
    pass "$name"
  fi
}

# expect_exit2 NAME DIR SUBSTRING
expect_exit2() {
  run_check "$2"
  if [ "$rc" -eq 2 ] && [[ "$out" == *"$3"* ]]; then
    pass "$1"
  else
    fail "$1 (expected exit 2 and '$3', got exit $rc)" "$out"
  fi
}

# --- The synthetic tree -------------------------------------------------------------------------------------

expect_clean "clean tree passes" "$clean"
run_check "$clean"
if [[ "$out" == "layering: 3 subsystems, "*" files, no violation" ]]; then
  pass "clean summary names 3 subsystems"
else
  fail "clean summary names 3 subsystems" "$out"
fi

new_case
n=$(append "$t/src/a/a.cpp" '#include "binnacle/c/c.hpp"')
expect_violation "upward include a -> c (private source)" "$t" "src/a/a.cpp:$n: layering:" '"binnacle/c/c.hpp"'
run_check "$t"
if [[ "$out" == *"a may include only binnacle/{a}/"* ]]; then pass "message names the allowed subsystems"
else fail "message names the allowed subsystems" "$out"; fi

new_case
n=$(append "$t/include/binnacle/b/b.hpp" '#  include <binnacle/c/c.hpp>')
expect_violation "upward include b -> c ('#  include <...>' in a public header)" "$t" \
  "include/binnacle/b/b.hpp:$n: layering:" "<binnacle/c/c.hpp>"

new_case
n=$(append "$t/include/binnacle/a/detail/util.hpp" '#include "binnacle/b/b.hpp"')
expect_violation "upward include from a nested public header" "$t" \
  "include/binnacle/a/detail/util.hpp:$n: layering:" "binnacle/{a}/"

new_case
sed -i 's|^  SOURCES a.cpp impl.cpp detail/x.cpp   # the base: DEPENDS absent|  SOURCES a.cpp impl.cpp detail/x.cpp DEPENDS c  # now a cycle|' "$t/src/CMakeLists.txt"
n=$(line_of "$t/src/CMakeLists.txt" "DEPENDS c  # now a cycle")
expect_violation "cycle in DEPENDS" "$t" "src/CMakeLists.txt:$n: cycle:" "a -> c -> a"

new_case
sed -i 's|^  DEPENDS a          # b sits on a|  DEPENDS a c|' "$t/src/CMakeLists.txt"
n=$(line_of "$t/src/CMakeLists.txt" "DEPENDS a c")
expect_violation "longer cycle in DEPENDS (b -> c -> b)" "$t" "src/CMakeLists.txt:$n: cycle:" "b -> c -> b"

new_case
sed -i 's|^  DEPENDS a          # b sits on a|  DEPENDS a zz|' "$t/src/CMakeLists.txt"
n=$(line_of "$t/src/CMakeLists.txt" "DEPENDS a zz")
expect_violation "DEPENDS names an undeclared subsystem" "$t" "src/CMakeLists.txt:$n: depends:" "zz"

new_case
n=$(append "$t/include/binnacle/b/b.hpp" '#include "binnacle/angle.hpp"')
expect_violation "flat binnacle/x.hpp include" "$t" "include/binnacle/b/b.hpp:$n: flat-include:" "binnacle/angle.hpp"

new_case
n=$(append "$t/tests/a/test_a.cpp" '#include "binnacle/a.hpp"')
expect_violation "flat include in a test, with the subsystem hint" "$t" "tests/a/test_a.cpp:$n: flat-include:" \
  "it is binnacle/a/a.hpp"

new_case
n=$(append "$t/src/c/c.cpp" '#include "binnacle/zz/x.hpp"')
expect_violation "include of an undeclared subsystem" "$t" "src/c/c.cpp:$n: unknown-subsystem:" "zz"

new_case
n=$(append "$t/include/binnacle/b/b.hpp" '#include <nlohmann/json.hpp>')
expect_violation "public header includes nlohmann/json.hpp" "$t" "include/binnacle/b/b.hpp:$n: heavy-include:" \
  "json_fwd.hpp"

for heavy in '<CLI/CLI.hpp>' '<Eigen/Dense>' '<GeographicLib/Geodesic.hpp>' '<sqlite3.h>' '"httplib.h"'; do
  new_case
  n=$(append "$t/include/binnacle/a/a.hpp" "#include $heavy")
  expect_violation "public header includes $heavy" "$t" "include/binnacle/a/a.hpp:$n: heavy-include:" "$heavy"
done

new_case
n=$(append "$t/include/binnacle/a/a.hpp" '#include "impl.hpp"')
expect_violation "public header includes a private quoted header" "$t" \
  "include/binnacle/a/a.hpp:$n: private-include:" '"impl.hpp"'

new_case
n=$(append "$t/src/b/b.cpp" '#include "../a/impl.hpp"')
expect_violation "src/b reaches into src/a with ../a/impl.hpp" "$t" "src/b/b.cpp:$n: private-include:" "src/a/impl.hpp"

new_case
n=$(append "$t/src/b/b.cpp" '#include "nowhere.hpp"')
expect_violation "quoted include in src/b that resolves nowhere" "$t" "src/b/b.cpp:$n: private-include:" "src/b/"

new_case
mkdir -p "$t/include/binnacle/d"
printf '#pragma once\n#include "binnacle/a/a.hpp"\n' >"$t/include/binnacle/d/d.hpp"
expect_violation "undeclared subsystem directory include/binnacle/d/" "$t" \
  "include/binnacle/d/:1: undeclared-directory:" "d is not a subsystem"

new_case
mkdir -p "$t/src/d"
printf 'int d() { return 0; }\n' >"$t/src/d/d.cpp"
expect_violation "undeclared subsystem directory src/d/" "$t" "src/d/:1: undeclared-directory:"

new_case
printf '#pragma once\n' >"$t/include/binnacle/angle.hpp"
expect_violation "header loose in include/binnacle/" "$t" "include/binnacle/angle.hpp:1: stray-file:"

new_case
n=$(append "$t/tests/a/test_a.cpp" '#include "../../src/a/impl.hpp"')
expect_violation "test includes ../src/" "$t" "tests/a/test_a.cpp:$n: src-include:" "../../src/a/impl.hpp"

new_case
n=$(append "$t/apps/tool/main.cpp" '#include "src/a/impl.hpp"')
expect_violation "app includes src/" "$t" "apps/tool/main.cpp:$n: src-include:"

new_case
cat >>"$t/src/a/a.cpp" <<'EOF'
// #include "binnacle/c/c.hpp"
/* #include "binnacle/c/c.hpp" */
/*
#include "binnacle/c/c.hpp"
 */
   /* one */ /* two
#include <nlohmann/json.hpp> */
const char* raw = R"x(
#include "binnacle/c/c.hpp"
)x";
const char* u8raw = u8R"(
#include "binnacle/angle.hpp"
)";
char q = '"';
const char* s2 = "/* not a comment";
#if 0
#include "binnacle/c/c.hpp"
#  ifdef X
#  endif
#include "binnacle/angle.hpp"
#endif
EOF
expect_clean "includes in comments, raw strings and #if 0 do not count" "$t"
n=$(append "$t/src/a/a.cpp" '#include "binnacle/b/b.hpp"')
expect_violation "...and the line numbers after them stay right" "$t" "src/a/a.cpp:$n: layering:" "binnacle/b/b.hpp"

new_case
printf '#if 0\n#include "binnacle/c/c.hpp"\n#else\n#include "binnacle/b/b.hpp"\n#endif\n' >>"$t/src/a/a.cpp"
n=$(line_of "$t/src/a/a.cpp" '#include "binnacle/b/b.hpp"')
expect_violation "the #else branch of #if 0 counts" "$t" "src/a/a.cpp:$n: layering:" "binnacle/b/b.hpp"

new_case
n1=$(append "$t/src/a/a.cpp" '#include "binnacle/c/c.hpp"')
n2=$(append "$t/include/binnacle/b/b.hpp" '#include <zlib.h>')
run_check "$t"
if [ "$rc" -eq 1 ] && [[ "$out" == *"src/a/a.cpp:$n1: layering:"* ]] &&
   [[ "$out" == *"include/binnacle/b/b.hpp:$n2: heavy-include:"* ]] && [[ "$out" == *", 2 violations" ]]; then
  pass "several violations, all reported"
else
  fail "several violations, all reported" "$out"
fi

new_case
rm "$t/src/CMakeLists.txt"
expect_exit2 "src/CMakeLists.txt missing: exit 2" "$t" "src/CMakeLists.txt is missing"

new_case
printf 'add_library(x STATIC x.cpp)\n# binnacle_subsystem(a SOURCES a.cpp)\n' >"$t/src/CMakeLists.txt"
expect_exit2 "no binnacle_subsystem() call: exit 2" "$t" "no binnacle_subsystem() call"

new_case
printf 'binnacle_subsystem(a SOURCES a.cpp\n' >"$t/src/CMakeLists.txt"
expect_exit2 "unbalanced parenthesis: exit 2" "$t" "never closed"

new_case
# shellcheck disable=SC2016  # the ${OTHERS} is CMake's, written as is
printf 'binnacle_subsystem(a SOURCES a.cpp DEPENDS ${OTHERS})\n' >"$t/src/CMakeLists.txt"
expect_exit2 "DEPENDS through a variable: exit 2" "$t" "literal subsystem names"

# Speed: ~300 files must take well under a second (the bound here is loose, for loaded CI machines).
new_case
for i in $(seq 1 100); do
  printf '#pragma once\n#include "binnacle/a/a.hpp"\n#include <vector>\n/* a\n comment */\n' \
    >"$t/include/binnacle/b/gen$i.hpp"
  printf '#include "binnacle/b/gen%s.hpp"\n#include "binnacle/c/c.hpp"\n// #include "x"\n' "$i" >"$t/src/c/gen$i.cpp"
  printf '#include "binnacle/c/c.hpp"\n' >"$t/tests/a/gen$i.cpp"
done
start=$(date +%s%N)
run_check "$t"
elapsed_ms=$(( ($(date +%s%N) - start) / 1000000 ))
if [ "$rc" -eq 0 ] && [ "$elapsed_ms" -lt 5000 ]; then
  pass "~320 files in ${elapsed_ms} ms"
else
  fail "~320 files: exit $rc in ${elapsed_ms} ms" "$out"
fi

# --- The real tree ------------------------------------------------------------------------------------------

if [ -z "$real_root" ]; then
  echo "skip real tree: no REPO_ROOT given"
elif [ ! -f "$real_root/src/CMakeLists.txt" ] ||
     ! grep -qE '^[[:space:]]*binnacle_subsystem[[:space:]]*\(' "$real_root/src/CMakeLists.txt"; then
  echo "skip real tree: $real_root/src/CMakeLists.txt has no binnacle_subsystem() call yet (the move is in progress)"
else
  real="$work/real"
  mkdir -p "$real"
  for d in include src apps tests bench fuzz; do
    if [ -d "$real_root/$d" ]; then
      tar -C "$real_root" --exclude=node_modules --exclude=.git -cf - "$d" | tar -C "$real" -xf -
    fi
  done
  expect_clean "the real tree passes" "$real"

  # The lowest subsystem (the first declared without DEPENDS) and the highest (the longest DEPENDS chain
  # above it; the last declared among equals), from the declared graph.
  graph=$(python3 "$script" --print-graph "$real")
  read -r low high < <(printf '%s\n' "$graph" | python3 -c '
import sys
order, deps = [], {}
for line in sys.stdin:
    name, _, rest = line.partition(":")
    order.append(name.strip())
    deps[name.strip()] = rest.split()
depth = {}
def d(s, seen=()):
    if s not in depth:
        depth[s] = 0 if s in seen else 1 + max((d(x, seen + (s,)) for x in deps.get(s, []) if x in deps), default=-1)
    return depth[s]
low = next((s for s in order if not deps[s]), order[0])
high = max(reversed(order), key=d)
print(low, high)')
  low_header=$(cd "$real" && find "include/binnacle/$low" -type f \( -name '*.hpp' -o -name '*.h' \) 2>/dev/null |
               LC_ALL=C sort | head -n 1)
  [ -n "$low_header" ] || low_header=$(cd "$real" && find "src/$low" -type f -name '*.cpp' 2>/dev/null |
                                       LC_ALL=C sort | head -n 1)
  high_header=$(cd "$real/include/binnacle" && find "$high" -type f \( -name '*.hpp' -o -name '*.h' \) 2>/dev/null |
                LC_ALL=C sort | head -n 1)
  if [ -z "$low" ] || [ "$low" = "$high" ] || [ -z "$low_header" ] || [ -z "$high_header" ]; then
    fail "a wrong include in the real tree (no lowest/highest pair with headers: '$low' '$high')" "$graph"
  else
    n=$(append "$real/$low_header" "#include \"binnacle/$high_header\"")
    expect_violation "the real tree fails: $low_header includes binnacle/$high_header" "$real" \
      "$low_header:$n: layering:" "binnacle/$high_header"
  fi
fi

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
