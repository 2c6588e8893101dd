#!/usr/bin/env bash
# The installed CMake package: a program outside the project
# (tests/cli/embed) finds hydestoc with find_package(hydestoc CONFIG) in the
# prefix alone (its headers and libraries, none of the source tree's) and
# flies episodes equal to hydestoc-mc's rows.
#   package_test.sh BUILD_DIR
# shellcheck source=tests/cli/prefix_lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/prefix_lib.sh" "$1"
[ -f "$prefix/lib/cmake/hydestoc/hydestocConfig.cmake" ] || fail "no package config in the prefix"
[ -f "$prefix/include/hydestoc/components/rig/local_rig.h" ] || fail "no headers in the prefix"
[ ! -e "$prefix/include/hydestoc/components/bus" ] || fail "the DDS layer's headers were installed"
cmake -S "$root/tests/cli/embed" -B "$work/embed" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_BUILD_TYPE=Release > "$work/configure.log" 2>&1 || { cat "$work/configure.log"; fail "configure the embedding program"; }
cmake --build "$work/embed" > "$work/build.log" 2>&1 || { cat "$work/build.log"; fail "build the embedding program"; }
if grep -rqF -- "$root" "$work/embed/CMakeFiles/embed.dir/flags.make" "$work/embed/CMakeFiles/embed.dir/link.txt"; then
  fail "the embedding program was built from the source tree, not the prefix"
fi
echo "ok: find_package(hydestoc) builds a program from the prefix alone"

(cd "$work" && "$work/embed/embed" 5 3 > "$work/embedded.csv") || fail "the embedding program failed"
"$build/components/hydestoc-mc" --rule pid --episodes 3 --seed 5 --out "$work/mc" \
  --log-level warn > /dev/null || fail "hydestoc-mc"
tail -n +2 "$work/mc/episodes.csv" | cut -d, -f8,9 > "$work/mc.csv"
[ "$(wc -l < "$work/embedded.csv")" -eq 3 ] || fail "the embedding program flew no 3 episodes"
cmp -s "$work/embedded.csv" "$work/mc.csv" || { diff "$work/embedded.csv" "$work/mc.csv"; fail "the embedded episodes differ from hydestoc-mc's"; }
echo "ok: the embedded local rig flies hydestoc-mc's episodes (outcome, miss)"
