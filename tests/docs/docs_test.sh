#!/usr/bin/env bash
# The documentation holds (tests/docs/check_docs.py BUILD_DIR passes), and
# the check fails, naming the place, for a broken link, a flag a tool does
# not have and a README over its cap.
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:?usage: docs_test.sh BUILD_DIR}"
check=(/usr/bin/python3 "$root/tests/docs/check_docs.py" "$build")
work=$(mktemp -d "${TMPDIR:-/tmp}/hydestoc-docs-XXXXXX")
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

out=$("${check[@]}" 2>&1) || fail "the documentation does not hold:"$'\n'"$out"

# expect_refused REL WHAT: REL altered as $work/altered fails, naming WHAT.
expect_refused() {
  out=$("${check[@]}" --as "$1=$work/altered" 2>&1) && fail "$1 altered ($2) passed"
  grep -qF -- "$2" <<< "$out" || fail "$1 altered: no '$2' in: $out"
}
{ cat "$root/docs/guidance.md"; echo "See [the rules](no-such-page.md)."; } > "$work/altered"
expect_refused docs/guidance.md "docs/guidance.md:$(($(wc -l < "$root/docs/guidance.md") + 1)): link 'no-such-page.md' resolves to nothing"
{ cat "$root/docs/campaigns.md"; printf '\n```sh\nhydestoc-mc --episodes 3 --no-such-flag 1\n```\n'; } > "$work/altered"
expect_refused docs/campaigns.md "'hydestoc-mc' has no flag --no-such-flag in its --help"
{ cat "$root/README.md"; yes "" | head -n 251; } > "$work/altered"
expect_refused README.md "lines: the front page has at most 250"
echo "ok: the documentation holds; a broken link, a missing flag and a long README fail, named"
