#!/usr/bin/env bash
# The compare page as a browser renders it (issue 17): Debian's chromium, headless, parses index.html of a real
# comparison (the PUMA 560 problem: torques, tracking, profiles over a limit) and renders it to a PNG. The DOM the
# browser built must hold what the page promises: the duration chart's bars (one per profile with figures), the
# overview and per-joint tables with every row, the marked over-limit cells, no full-precision number.
# Usage: page_test.sh TRAJAN SOURCE_DIR CHROMIUM
set -uo pipefail
trajan=$1 source_dir=$2 chromium=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0 failed=0
check() {
  local name=$1
  shift
  if "$@"; then passed=$((passed + 1)); else echo "FAIL: $name"; failed=$((failed + 1)); fi
}
browser() { "$chromium" --headless --no-sandbox --disable-gpu --hide-scrollbars "$@" 2>/dev/null; }

"$trajan" compare "$source_dir/problems/puma560_simulate.yaml" --out "$work/cmp" >"$work/compare.txt" 2>&1
check "compare wrote the page" test -s "$work/cmp/index.html"
browser --dump-dom "file://$work/cmp/index.html" >"$work/dom.html"
ok_rows=$(awk -F, 'NR > 1 && $2 == "ok"' "$work/cmp/report.csv" | wc -l)
rows=$(($(wc -l <"$work/cmp/report.csv") - 1))
joints=6
check "the browser parsed the page" grep -q "<h2>Per joint</h2>" "$work/dom.html"
check "one bar per profile with figures ($ok_rows)" test "$(grep -o '<rect' "$work/dom.html" | wc -l)" -eq "$ok_rows"
# The overview: a header and a row per profile; per joint: a header and a row per joint of each profile with figures.
check "every table row there" test "$(grep -o '<tr>' "$work/dom.html" | wc -l)" -eq $((1 + rows + 1 + ok_rows * joints))
over_page=$(grep -o 'class="over"' "$work/cmp/index.html" | wc -l)
check "over-limit cells marked (and kept by the browser)" bash -c \
  '[[ $0 -gt 0 && $(grep -o "class=\"over\"" "$1" | wc -l) -eq $0 ]]' "$over_page" "$work/dom.html"
check "no full-precision numbers on the page" bash -c '! grep -qE "[0-9]\.[0-9]{9,}" "$0"' "$work/dom.html"
browser --window-size=1200,1600 --screenshot="$work/page.png" "file://$work/cmp/index.html" >/dev/null
# PNG signature, then the IHDR width and height (big-endian at bytes 16..23).
check "rendered to a 1200 x 1600 PNG" bash -c '
  [[ $(od -An -tx1 -N8 "$0" | tr -d " \n") == 89504e470d0a1a0a ]] &&
  [[ $(od -An -tu1 -j16 -N8 "$0" | awk "{ print \$3 * 256 + \$4, \$7 * 256 + \$8 }") == "1200 1600" ]]' "$work/page.png"
check "the render is not blank (over 20 kB)" test "$(stat -c %s "$work/page.png")" -gt 20000
echo "page: $passed passed, $failed failed"
[[ $failed -eq 0 ]]
