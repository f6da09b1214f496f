#!/usr/bin/env bash
# Checks, in a headless Chromium without network, that the formulas of the manual
# built by doc/build_manual.sh render: on each page checked, MathJax must have
# typeset every formula, without error, and no raw TeX may be left in the text.
# Pages checked: the user manual (index.html) and the two reference pages with the
# most formulas; with ALL_PAGES=1, every page that has a formula (a browser start
# costs seconds, and every page loads MathJax from the same place). Also writes a
# screenshot of the first page, <manual>/manual_screenshot.png, for a human to look
# at. Needs chromium and python3 (apt-get install chromium python3).
#
#   bash doc/check_manual_render.sh [manual directory = build-doc]
set -euo pipefail

manual_dir=$(cd "${1:-build-doc}" && pwd)
command -v chromium > /dev/null || { echo "check_manual_render.sh: chromium not found (apt-get install chromium)" >&2; exit 2; }
command -v python3 > /dev/null || { echo "check_manual_render.sh: python3 not found (apt-get install python3)" >&2; exit 2; }
[ -f "$manual_dir/index.html" ] || { echo "check_manual_render.sh: no $manual_dir/index.html (run doc/build_manual.sh first)" >&2; exit 2; }

profile=$(mktemp -d)
trap 'rm -rf "$profile"' EXIT
# No network, no updates, no first-run pages; the virtual time budget lets MathJax finish.
browser() {
  chromium --headless --no-sandbox --disable-gpu --disable-background-networking \
    --disable-component-update --disable-sync --no-first-run --user-data-dir="$profile" \
    --proxy-server=127.0.0.1:9 --virtual-time-budget=30000 "$@" 2> /dev/null
}

# Pages with formulas, the most formulas first; index.html first in any case.
pages=$(cd "$manual_dir" && grep -c -e '\\(' -e '\\\[' ./*.html | grep -v ':0$' | sort -t: -k2,2nr | cut -d: -f1 |
        grep -v '^./index.html$' || true)
[ "${ALL_PAGES:-0}" = 1 ] || pages=$(echo "$pages" | head -n 2)
pages="./index.html $pages"
status=0
for page in $pages; do
  page="$manual_dir/${page#./}"
  browser --dump-dom "file://$page" > "$profile/dom.html"
  python3 - "$page" "$profile/dom.html" <<'EOF' || status=1
import re, sys
page, dom = sys.argv[1], open(sys.argv[2], encoding="utf-8").read()
source = open(page, encoding="utf-8").read()
# The formulas doxygen wrote, \( ... \) and \[ ... \], outside <script> elements.
def text_outside_scripts(html):
    return re.sub(r"<script\b.*?</script>", "", html, flags=re.S)
written = len(re.findall(r"\\\(|\\\[", text_outside_scripts(source)))
# MathJax replaces each by a <script type="math/tex"> holding the TeX and a rendered span.
typeset = set(re.findall(r'<script type="math/tex(?:; mode=display)?" id="MathJax-Element-(\d+)"', dom))
rendered = set(re.findall(r'<span class="MathJax" id="MathJax-Element-(\d+)-Frame"', dom)) & typeset
text = text_outside_scripts(dom)
raw = re.findall(r"\\\(|\\\)|\\\[|\\\]|\\f\$|\\f\[", text)
errors = text.count("Math Processing Error") + len(re.findall(r'class="[^"]*merror', text))
name = page.rsplit("/", 1)[-1]
problems = []
if len(typeset) < written:
    problems.append("%d of %d formulas typeset" % (len(typeset), written))
if len(rendered) < len(typeset):
    problems.append("%d of %d typeset formulas rendered" % (len(rendered), len(typeset)))
if raw:
    problems.append("raw TeX left in the text: %d delimiters" % len(raw))
if errors:
    problems.append("%d MathJax errors" % errors)
if problems:
    print("check_manual_render.sh: %s: %s" % (name, "; ".join(problems)), file=sys.stderr)
    sys.exit(1)
print("%s: %d formulas rendered" % (name, len(rendered)))
EOF
done
browser --hide-scrollbars --window-size=1200,1600 --screenshot="$manual_dir/manual_screenshot.png" \
  "file://$manual_dir/index.html" > /dev/null
[ -s "$manual_dir/manual_screenshot.png" ] || { echo "check_manual_render.sh: no screenshot written" >&2; exit 1; }
if [ "$status" -ne 0 ]; then
  echo "check_manual_render.sh: FAILED" >&2
  exit 1
fi
echo "check_manual_render.sh: every formula renders; screenshot $manual_dir/manual_screenshot.png"
