#!/usr/bin/env bash
# Reruns the study of a results page (docs/results/NAME.md) and rewrites its
# figures. The page's ```sh study block runs with bash (set -euo pipefail)
# from the repository root, with the built tools on PATH (build/components,
# build/tuning, build/tests/bench) and $OUT a fresh empty folder; what it
# prints on stdout replaces the text between the page's figures markers,
# and the Date, Machine and Build rows say when, where and with what it
# ran. Everything else on the page is kept. A study that fails leaves the
# page as it was and exits non-zero; the page is written atomically.
#   launch/study.sh NAME [--keep DIR]   e.g. launch/study.sh open-loop-validation
#   launch/study.sh --check             every page's structure (the tests run it)
# --keep DIR: keep the run's folder ($OUT) as DIR, which must not exist yet;
# without it the folder is removed at exit, whether the study passed or not.
# --check: each page of docs/results/ but README.md must have a title, the
# Date (YYYY-MM-DD), Machine, Build and Seeds rows, the headings Command,
# Figures and Reading in that order, one ```sh study block under Command,
# the two figures markers in order under Figures, and a link from
# docs/results/README.md; names each page and what it lacks, exit 1.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
usage_on_help "$@"
pages="$root/docs/results"
begin_marker='<!-- figures: written by launch/study.sh; edited by hand, they are lost at the next run -->'
end_marker='<!-- end figures -->'

# studies: the names of the pages, one line.
studies() {
  local f
  for f in "$pages"/*.md; do
    [ -e "$f" ] || continue
    [ "$(basename "$f")" = README.md ] || basename "$f" .md
  done | xargs
}

# page_problems FILE: what FILE lacks, one line each (nothing: it is whole).
page_problems() {
  BEGIN_MARKER="$begin_marker" END_MARKER="$end_marker" awk '
    BEGIN { b = ENVIRON["BEGIN_MARKER"]; e = ENVIRON["END_MARKER"] }
    NR == 1 && /^# [^ ]/ { title = 1 }
    /^\| Date \| [0-9][0-9][0-9][0-9]-[0-1][0-9]-[0-3][0-9] \|$/ { date++; next }
    /^\| Date \|/ { bad_date = 1 }
    /^\| Machine \| [^ |][^|]* \|$/ { machine++ }
    /^\| Build \| [^ |][^|]* \|$/ { build++ }
    /^\| Seeds \| [^ |][^|]* \|$/ { seeds++ }
    in_block && /^```$/ { in_block = 0; closed++; next }
    in_block { next }
    /^```sh study$/ { blocks++; in_block = 1; block_at = NR; next }
    /^## Command$/ { command_at = command_at ? command_at : NR; commands++ }
    /^## Figures$/ { figures_at = figures_at ? figures_at : NR; figures++ }
    /^## Reading$/ { reading_at = reading_at ? reading_at : NR; readings++ }
    $0 == b { begins++; begin_at = NR }
    $0 == e { ends++; end_at = NR }
    END {
      if (!title) print "no title (a first line \"# Title\")"
      if (date != 1) print (bad_date ? "the Date row is not YYYY-MM-DD" : "no Date row (| Date | YYYY-MM-DD |)")
      if (machine != 1) print "no Machine row (| Machine | ... |)"
      if (build != 1) print "no Build row (| Build | ... |)"
      if (seeds != 1) print "no Seeds row (| Seeds | ... |)"
      if (commands != 1) print "not one \"## Command\" heading"
      if (figures != 1) print "not one \"## Figures\" heading"
      if (readings != 1) print "not one \"## Reading\" heading"
      if (command_at && figures_at && reading_at && !(command_at < figures_at && figures_at < reading_at))
        print "the headings are not in the order Command, Figures, Reading"
      if (blocks != 1) print "not one ```sh study block (found " blocks + 0 ")"
      else if (closed != 1) print "the ```sh study block is not closed"
      else if (!(command_at < block_at && (!figures_at || block_at < figures_at)))
        print "the ```sh study block is not under \"## Command\""
      if (begins != 1) print "not one figures marker: " b
      if (ends != 1) print "not one end marker: " e
      if (begins == 1 && ends == 1) {
        if (begin_at > end_at) print "the figures markers are not in order"
        else if (figures_at && reading_at && !(figures_at < begin_at && end_at < reading_at))
          print "the figures markers are not under \"## Figures\""
      }
    }' "$1"
}

check_pages() {
  local f name problems failed=0 index="$pages/README.md"
  [ -n "$(studies)" ] || die "--check: no pages in $pages"
  [ -f "$index" ] || { echo "docs/results/README.md: missing (the index of the pages)" >&2; failed=1; }
  for f in "$pages"/*.md; do
    name="$(basename "$f")"
    [ "$name" = README.md ] && continue
    problems="$(page_problems "$f")"
    if [ -f "$index" ] && ! grep -qF "]($name)" "$index"; then
      problems+="${problems:+$'\n'}not linked from docs/results/README.md"
    fi
    if [ -n "$problems" ]; then
      failed=1
      while IFS= read -r line; do echo "docs/results/$name: $line" >&2; done <<< "$problems"
    fi
  done
  [ $failed -eq 0 ] || exit 1
  echo "study: $(studies | wc -w) pages, each whole"
}

# build_row: what --version of the built tools says, as the Build row.
build_row() {
  local version inner isa compiler default label
  version="$("$bin/hydestoc-mc" --version)"  # hydestoc-mc 0.1.0 (g++ 12.2.0 Release isa=x86-64-v3)
  inner="${version#*(}"; inner="${inner%)}"
  if [[ "$inner" == *" isa="* ]]; then
    isa="${inner##*isa=}"; compiler="${inner% isa=*}"
    default="$(sed -n 's/^set(HYDESTOC_ISA "\([^"]*\)".*/\1/p' "$root/CMakeLists.txt")"
    if [ "$isa" = "$default" ]; then label="default build ($isa)"
    elif [ "$isa" = x86-64 ]; then label="baseline build (x86-64)"
    else label="$isa build"; fi
    echo "$label, $compiler, $(echo "$version" | awk '{ print "hydestoc " $2 }')"
  else
    echo "$version"
  fi
}

# machine_row: the processor, how many, and the system.
machine_row() {
  local model family system
  model="$(awk -F: '/^model name/ { sub(/^[ \t]+/, "", $2); gsub(/[ \t]+/, " ", $2); print $2; exit }' /proc/cpuinfo)"
  family="$(awk -F: '/^cpu family/ { gsub(/[ \t]/, "", $2); print $2; exit }' /proc/cpuinfo)"
  [ -n "$model" ] || model="$(uname -m)"
  if [ -f /etc/debian_version ] && grep -q '^ID=debian' /etc/os-release 2> /dev/null; then
    system="Debian $(cut -d. -f1 /etc/debian_version)"
  else
    system="$(. /etc/os-release 2> /dev/null && echo "${PRETTY_NAME:-$(uname -s)}" || uname -s)"
  fi
  echo "$model${family:+ (family $family)}, $(nproc) CPUs, $system"
}

# study_block FILE: the commands of FILE's ```sh study block.
study_block() {
  awk 'inside && /^```$/ { exit } inside { print } /^```sh study$/ { inside = 1 }' "$1"
}

if [ "${1:-}" = --check ]; then
  [ $# -eq 1 ] || die "--check takes no other argument, got '$2'"
  check_pages
  exit 0
fi

name=""; keep=""
while [ $# -gt 0 ]; do
  case "$1" in
    --keep) [ -n "${2:-}" ] || die "--keep: expected a folder that does not exist yet"
      keep="$2"; shift 2 ;;
    -*) die "unknown option '$1' (--help: usage)" ;;
    *) [ -z "$name" ] || die "one study at a time, got '$name' and '$1'"
      name="${1%.md}"; shift ;;
  esac
done
in_source_tree || die "runs in a source tree: the results pages (docs/results/) are not installed"
[ -n "$name" ] || die "usage: launch/study.sh NAME [--keep DIR] | --check; studies: $(studies)"
page="$pages/$name.md"
if [[ "$name" == */* ]] || [ "$name" = README ] || [ ! -f "$page" ]; then
  die "no study '$name' (docs/results/$name.md); studies: $(studies)"
fi
problems="$(page_problems "$page")"
[ -z "$problems" ] || die "docs/results/$name.md is not whole, so it is not run: ${problems//$'\n'/; }"
if [ -n "$keep" ]; then
  [ ! -e "$keep" ] || die "--keep: $keep exists already; choose another folder"
  [ -d "$(dirname "$keep")" ] || die "--keep: $(dirname "$keep"): no such folder"
  keep="$(cd "$(dirname "$keep")" && pwd)/$(basename "$keep")"
fi
ensure_built

work="$(mktemp -d "${TMPDIR:-/tmp}/hydestoc-study-XXXXXX")"
finish() {
  if [ -n "$keep" ] && [ -d "$work/out" ]; then
    mv "$work/out" "$keep" && echo "study: the run's folder is $keep" >&2
  fi
  rm -rf "$work"
  rm -f "$page.tmp-$$"
}
trap finish EXIT
mkdir "$work/out"
study_block "$page" > "$work/study.sh"
echo "study $name: running its commands (docs/results/$name.md, ## Command)" >&2
started=$(date +%s)
status=0
(cd "$root" && PATH="$bin:$tuning:$root/build/tests/bench:$PATH" OUT="$work/out" \
  bash -euo pipefail "$work/study.sh") > "$work/figures" || status=$?
[ $status -eq 0 ] || die "study $name failed (exit $status) after $(( $(date +%s) - started )) s; docs/results/$name.md is as it was"

today="$(date +%F)"
DATE="$today" MACHINE="$(machine_row)" BUILD="$(build_row)" FIGURES="$work/figures" \
  BEGIN_MARKER="$begin_marker" END_MARKER="$end_marker" awk '
  function figures(   line, n, i, lines) {
    n = 0
    while ((getline line < ENVIRON["FIGURES"]) > 0) lines[++n] = line
    while (n > 0 && lines[n] ~ /^[ \t]*$/) n--          # no trailing blank lines
    for (i = 1; i <= n && lines[i] ~ /^[ \t]*$/; ) i++   # nor leading ones
    print ""
    for (; i <= n; i++) print lines[i]
    print ""
  }
  /^\| Date \|/ && !date { print "| Date | " ENVIRON["DATE"] " |"; date = 1; next }
  /^\| Machine \|/ && !machine { print "| Machine | " ENVIRON["MACHINE"] " |"; machine = 1; next }
  /^\| Build \|/ && !build { print "| Build | " ENVIRON["BUILD"] " |"; build = 1; next }
  $0 == ENVIRON["BEGIN_MARKER"] { print; figures(); skipping = 1; next }
  $0 == ENVIRON["END_MARKER"] { skipping = 0 }
  !skipping { print }' "$page" > "$page.tmp-$$"
mv "$page.tmp-$$" "$page"
# The index's row of the study takes the new date too.
index="$pages/README.md"
DATE="$today" NAME="$name" awk -F'|' -v OFS='|' '
  $0 ~ "\\(" ENVIRON["NAME"] "\\.md\\)" && NF > 3 { $3 = " " ENVIRON["DATE"] " " } { print }
' "$index" > "$index.tmp-$$" && mv "$index.tmp-$$" "$index"
echo "study $name: done in $(( $(date +%s) - started )) s; docs/results/$name.md rewritten" >&2
