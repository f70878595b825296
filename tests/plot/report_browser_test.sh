#!/bin/sh
# SPDX-License-Identifier: BSD-3-Clause
# report_browser_test.sh REPORT_SAMPLE OUT_DIR — the suite report page in a real browser.
#
# REPORT_SAMPLE (tests/plot/report_sample.cpp) writes a synthetic report; headless Chromium then
#   (a) dumps the DOM: every <svg> of the page must be there and hold shapes;
#   (b) logs the console: the page must produce no console message at all (it has no scripts,
#       so any message is the browser reporting a problem: a blocked load, a CSP violation...).
#       A negative control (the page plus a broken image and a script) must produce some, or the
#       check is blind with this Chromium and the test fails;
#   (c) takes a 1280 x 2000 screenshot, kept as OUT_DIR/report.png: a PNG of that size with
#       real content (a blank page compresses to ~10 KB).
# Without Chromium it exits 77, which ctest reports as skipped (SKIP_RETURN_CODE).
# NRTRACK_CHROMIUM=/path/to/chrome picks the browser.
set -u

sample=${1:?usage: report_browser_test.sh REPORT_SAMPLE OUT_DIR}
out=${2:?usage: report_browser_test.sh REPORT_SAMPLE OUT_DIR}
per_run_timeout=${NRTRACK_BROWSER_TIMEOUT:-90}

chromium=${NRTRACK_CHROMIUM:-}
if [ -z "$chromium" ]; then
  for name in chromium chromium-browser google-chrome-stable google-chrome; do
    if command -v "$name" >/dev/null 2>&1; then
      chromium=$(command -v "$name")
      break
    fi
  done
fi
if [ -z "$chromium" ]; then
  echo "SKIP: headless Chromium not found; install the Debian package 'chromium' (apt-get install chromium)"
  exit 77
fi

fail() {
  echo "FAIL: $*"
  exit 1
}

mkdir -p "$out" || fail "cannot create $out"
rm -f "$out/report.html" "$out/negative.html" "$out/dom.html" "$out/console.log" "$out/negative.log" \
  "$out/screenshot.log" "$out/report.png"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/nrtrack-browser-XXXXXX") || fail "cannot create a temporary folder"
trap 'rm -rf "$tmp"' EXIT INT TERM

"$sample" "$out/report.html" || fail "report_sample could not write $out/report.html"

# One browser run: a fresh profile (and home: nothing lands in the user's), no sandbox (root,
# containers), no GPU, no network chatter, and a timeout so a hang cannot stall ctest. Extra
# arguments, then the URL.
run=0
browse() {
  run=$((run + 1))
  mkdir -p "$tmp/home-$run"
  HOME="$tmp/home-$run" XDG_CONFIG_HOME="$tmp/home-$run/.config" XDG_CACHE_HOME="$tmp/home-$run/.cache" \
  timeout -k 10 "$per_run_timeout" "$chromium" --headless=new --no-sandbox --disable-gpu \
    --disable-dev-shm-usage --no-first-run --no-default-browser-check --disable-extensions \
    --disable-background-networking --disable-component-update --disable-sync --hide-scrollbars \
    --user-data-dir="$tmp/profile-$run" --virtual-time-budget=5000 "$@"
}
check_rc() {  # rc, what, log
  if [ "$1" -eq 124 ] || [ "$1" -eq 137 ]; then fail "Chromium did not finish $2 within ${per_run_timeout} s"; fi
  if [ "$1" -ne 0 ]; then
    tail -n 20 "$3"
    fail "Chromium exited with $1 during $2"
  fi
}
# Console messages as Chromium logs them with --enable-logging=stderr:
#   [pid:tid:time:INFO:CONSOLE:12] "message", source: file:///... (12)   (older: CONSOLE(12))
console_lines() { grep -E ':CONSOLE[:(]' "$1"; }

echo "browser: $("$chromium" --version 2>/dev/null | tail -n 1)"

# (b) first, the negative control: a broken reference and a failing script must be reported.
sed 's|<body>|<body><img src="nrtrack-missing.png" alt=""><script>nrtrackUndefinedFunction();</script>|' \
  "$out/report.html" >"$out/negative.html"
browse --enable-logging=stderr --v=0 --dump-dom "file://$out/negative.html" >/dev/null 2>"$out/negative.log"
check_rc $? "the negative control" "$out/negative.log"
if ! console_lines "$out/negative.log" >/dev/null; then
  fail "the negative control (a missing image, an undefined function) produced no console line: the" \
    "console check cannot see errors with this Chromium (log: $out/negative.log)"
fi
echo "ok: the negative control's errors are seen ($(console_lines "$out/negative.log" | wc -l) console lines)"

# (a) and (b): the real page's DOM and console.
browse --enable-logging=stderr --v=0 --dump-dom "file://$out/report.html" >"$out/dom.html" 2>"$out/console.log"
check_rc $? "the DOM dump" "$out/console.log"
if console_lines "$out/console.log" >/dev/null; then
  console_lines "$out/console.log"
  fail "the page produced console messages (above; log: $out/console.log)"
fi
echo "ok: no console messages"

# The whole page was parsed: its last element is there.
grep -q '<footer>' "$out/dom.html" || fail "the DOM ends before the page's footer ($out/dom.html)"
if grep -qi '<script' "$out/dom.html"; then fail "the DOM holds a <script> element"; fi
source_svgs=$(grep -o '<svg' "$out/report.html" | wc -l)
dom_svgs=$(grep -o '<svg' "$out/dom.html" | wc -l)
[ "$source_svgs" -gt 0 ] || fail "the sample report has no <svg>"
[ "$dom_svgs" -eq "$source_svgs" ] || fail "the page has $source_svgs <svg> elements, the browser's DOM $dom_svgs"
# Each <svg>...</svg> of the DOM must hold at least one shape.
empty=$(awk 'BEGIN { RS = "</svg>"; empty = 0 }
  {
    start = 0; rest = $0; offset = 0
    while ((i = index(rest, "<svg")) > 0) { start = offset + i; offset += i; rest = substr(rest, i + 1) }
    if (start == 0) next
    body = substr($0, start)
    if (body !~ /<(line|polyline|polygon|rect|path|circle|ellipse|text)[ >\/]/) empty++
  }
  END { print empty }' "$out/dom.html")
[ "$empty" -eq 0 ] || fail "$empty of $dom_svgs <svg> elements are empty in the browser's DOM"
sections=$(grep -o '<section class="card run"' "$out/dom.html" | wc -l)
source_sections=$(grep -o '<section class="card run"' "$out/report.html" | wc -l)
[ "$sections" -ge 1 ] || fail "no trajectory section in the DOM"
[ "$sections" -eq "$source_sections" ] || fail "the page has $source_sections sections, the browser's DOM $sections"
echo "ok: $dom_svgs <svg> elements, all with shapes; $sections trajectory sections"

# (c) the screenshot.
(cd "$tmp" && browse --screenshot="$out/report.png" --window-size=1280,2000 "file://$out/report.html") \
  >"$out/screenshot.log" 2>&1
check_rc $? "the screenshot" "$out/screenshot.log"
[ -s "$out/report.png" ] || fail "no screenshot at $out/report.png"
signature=$(od -An -tx1 -N8 "$out/report.png" | tr -d ' \n')
[ "$signature" = "89504e470d0a1a0a" ] || fail "$out/report.png is not a PNG"
# IHDR: width and height, big-endian, at bytes 16-23.
width=$(od -An -tu1 -j16 -N4 "$out/report.png" | awk '{ print $1 * 16777216 + $2 * 65536 + $3 * 256 + $4 }')
height=$(od -An -tu1 -j20 -N4 "$out/report.png" | awk '{ print $1 * 16777216 + $2 * 65536 + $3 * 256 + $4 }')
bytes=$(wc -c <"$out/report.png" | tr -d ' ')
[ "$width" -eq 1280 ] && [ "$height" -eq 2000 ] || fail "the screenshot is ${width}x${height}, not 1280x2000"
[ "$bytes" -ge 60000 ] || fail "the screenshot is $bytes bytes: a blank or nearly blank page"
echo "ok: screenshot $out/report.png (${width}x${height}, $bytes bytes)"
