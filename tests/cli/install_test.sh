#!/usr/bin/env bash
# cmake --install and the .deb: the installed tools find the configuration
# under their prefix, not in the source tree (a campaign flown from another
# folder equals the build tree's byte for byte, and fails naming the
# prefix's file once that file is gone); HYDESTOC_CONFIG_DIR overrides it
# and a bad one is refused (exit 2); the installed scripts (`hydestoc
# SCRIPT`) fly a DDS campaign from another folder; the installed Python
# package flies it too; cpack's .deb holds the tools, the Python module and
# the configuration, and its extracted tools run the same
# campaign.
#   install_test.sh BUILD_DIR
# shellcheck source=tests/cli/prefix_lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/prefix_lib.sh" "$1"
config="$prefix/share/hydestoc/config"
[ -f "$config/vehicle.yaml" ] && [ -f "$config/policies/ddpg-reference.json" ] || fail "no configuration in $config"

campaign() {  # MC OUT [env...]: a small HYDESTOC campaign flown from $work/elsewhere
  local mc="$1" out="$2"; shift 2
  (cd "$work/elsewhere" && env "$@" "$mc" --rule hydestoc --h-switch-m 8 \
     --policy "$(dirname "$mc")/../share/hydestoc/config/policies/ddpg-reference.json" \
     --episodes 3 --seed 5 --out "$out" --log-level warn > /dev/null 2> "$work/err")
}
mkdir -p "$work/elsewhere"
# The build tree's tool reads the source tree's config; its own policy path.
(cd "$work/elsewhere" && "$build/components/hydestoc-mc" --rule hydestoc --h-switch-m 8 \
   --policy "$root/config/policies/ddpg-reference.json" --episodes 3 --seed 5 \
   --out "$work/built" --log-level warn > /dev/null) || fail "build-tree campaign"
campaign "$prefix/bin/hydestoc-mc" "$work/installed" || { cat "$work/err"; fail "installed campaign"; }
cmp -s "$work/built/episodes.csv" "$work/installed/episodes.csv" || fail "installed campaign differs from the build tree's"
echo "ok: the installed hydestoc-mc flies the build tree's campaign byte for byte"

cp -r "$config" "$work/own-config"
campaign "$prefix/bin/hydestoc-mc" "$work/own" HYDESTOC_CONFIG_DIR="$work/own-config" || fail "HYDESTOC_CONFIG_DIR campaign"
campaign "$prefix/bin/hydestoc-mc" "$work/bad" HYDESTOC_CONFIG_DIR="$work/no-such"
[ $? -eq 2 ] && grep -q "HYDESTOC_CONFIG_DIR: $work/no-such is not a folder" "$work/err" || fail "a bad HYDESTOC_CONFIG_DIR was not refused"
[ ! -e "$work/bad" ] || fail "a refused campaign left a folder"
mv "$config/vehicle.yaml" "$work/vehicle.yaml"
campaign "$prefix/bin/hydestoc-mc" "$work/gone"
[ $? -eq 2 ] && grep -qF "$config/vehicle.yaml" "$work/err" || fail "the installed tool did not read the prefix's vehicle.yaml"
echo "ok: the configuration is the prefix's, or HYDESTOC_CONFIG_DIR's"

# The Python package, imported from the prefix in another folder: it finds
# the prefix's configuration and its campaign is the build tree's.
mv "$work/vehicle.yaml" "$config/vehicle.yaml"
if [ -d "$build/python" ]; then
  (cd "$work/elsewhere" && PYTHONPATH="$prefix/lib/python3/dist-packages" /usr/bin/python3 -c "
import hydestoc, sys
assert str(hydestoc.config_dir()) == sys.argv[1], hydestoc.config_dir()
policy = hydestoc.config_dir() / 'policies' / 'ddpg-reference.json'
hydestoc.run_campaign(out='python', rule='hydestoc', h_switch_m=8, policy=policy, episodes=3, seed=5)
" "$config" > /dev/null 2> "$work/err") || { cat "$work/err"; fail "installed python"; }
  cmp -s "$work/built/episodes.csv" "$work/elsewhere/python/episodes.csv" ||
    fail "the installed Python module's campaign differs from the build tree's"
  echo "ok: the installed Python package finds the prefix's configuration and flies the same campaign"
fi

# The launch scripts, as `hydestoc SCRIPT` from another folder: a DDS
# campaign of the installed set equals the installed local rig's bytes.
"$prefix/bin/hydestoc" --help > "$work/help" || fail "hydestoc --help"
grep -q "montecarlo" "$work/help" || fail "hydestoc --help lists no montecarlo"
"$prefix/bin/hydestoc" build > /dev/null 2> "$work/err"
[ $? -eq 2 ] && grep -q "unknown command 'build'" "$work/err" || fail "hydestoc build was not refused"
(cd "$work/elsewhere" && "$prefix/bin/hydestoc" montecarlo pid --rule pid --episodes 2 --seed 4 \
   --out dds > "$work/mc.log" 2>&1) || { cat "$work/mc.log"; fail "installed montecarlo"; }
(cd "$work/elsewhere" && "$prefix/bin/hydestoc-mc" --rule pid --episodes 2 --seed 4 --out local \
   --log-level warn > /dev/null) || fail "installed local campaign"
cmp -s "$work/elsewhere/dds/episodes.csv" "$work/elsewhere/local/episodes.csv" ||
  fail "the installed DDS campaign differs from the local rig's"
(cd "$work/elsewhere" && "$prefix/bin/hydestoc" report dds > /dev/null 2>&1) || fail "installed report"
[ -s "$work/elsewhere/dds/report/index.html" ] || fail "no report from the installed scripts"
echo "ok: the installed scripts fly a DDS campaign equal to the local rig's and report it"

cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work/deb" > "$work/cpack.log" 2>&1 || { cat "$work/cpack.log"; fail "cpack"; }
deb="$(ls "$work"/deb/hydestoc_*_amd64.deb)" || fail "no .deb"
dpkg-deb -c "$deb" > "$work/deb.list"
grep -q "\./usr/bin/hydestoc-clock$" "$work/deb.list" || fail ".deb lacks hydestoc-clock"
if [ -d "$build/python" ]; then
  grep -q "\./usr/lib/python3/dist-packages/hydestoc/_hydestoc" "$work/deb.list" || fail ".deb lacks the Python module"
fi
dpkg-deb -f "$deb" Depends | grep -q "libsimbody" || fail ".deb does not depend on Simbody"
dpkg-deb -x "$deb" "$work/root"
campaign "$work/root/usr/bin/hydestoc-mc" "$work/from-deb" || { cat "$work/err"; fail ".deb campaign"; }
cmp -s "$work/built/episodes.csv" "$work/from-deb/episodes.csv" || fail "the .deb's campaign differs"
echo "ok: the .deb holds the tools and the configuration and flies the same campaign"
