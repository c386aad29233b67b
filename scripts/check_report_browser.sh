#!/usr/bin/env bash
# Opens a toposafe report in headless Chromium with the network blocked and checks that it loads
# with no error (script errors, failed resource loads, console.error) and that every <img> decoded
# (naturalWidth > 0). Takes a screenshot of the unmodified page.
#
# usage: scripts/check_report_browser.sh REPORT.html SCREENSHOT.png [MIN_IMAGES]
# exit 0 = ok, 1 = check failed, 3 = chromium missing. Prints one JSON line with what it saw.
set -euo pipefail
html=$(realpath "${1:?usage: check_report_browser.sh REPORT.html SCREENSHOT.png [MIN_IMAGES]}")
shot=$(realpath -m "${2:?screenshot path}")
min_images=${3:-1}
chromium=$(command -v chromium || command -v chromium-browser || true)
[ -n "$chromium" ] || { echo "chromium not found (apt-get install -y chromium)" >&2; exit 3; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# A probe copy: the same page with a recorder script first in <head> (the report itself has none).
probe='<script>window.__errs=[];window.addEventListener("error",function(e){var t=e.target;
__errs.push(t&&t!==window&&(t.src||t.href)?"failed to load "+String(t.src||t.href).slice(0,80):String(e.message))},true);
var __ce=console.error;console.error=function(){__errs.push("console.error: "+Array.prototype.join.call(arguments," "));__ce.apply(console,arguments)};
window.addEventListener("load",function(){var p=document.createElement("pre");p.id="__check";
p.textContent=JSON.stringify({errors:__errs,images:Array.prototype.map.call(document.images,function(i){return [i.naturalWidth,i.naturalHeight,i.getBoundingClientRect().width]})});
document.body.appendChild(p)})</script>'
python3 - "$html" "$tmp/probe.html" "$probe" <<'PY'
import sys
src, dst, probe = sys.argv[1:4]
page = open(src, encoding="utf-8").read()
i = page.find("<head>")
if i < 0:
    sys.exit("no <head> in " + src)
open(dst, "w", encoding="utf-8").write(page[: i + 6] + probe + page[i + 6 :])
PY

flags=(--headless --no-sandbox --disable-gpu --disable-background-networking --disable-component-update
  --disable-sync --no-first-run --disable-extensions --host-resolver-rules="MAP * ~NOTFOUND"
  --virtual-time-budget=10000)
"$chromium" "${flags[@]}" --user-data-dir="$tmp/profile1" --dump-dom "file://$tmp/probe.html" \
  >"$tmp/dom.html" 2>"$tmp/stderr1" || { cat "$tmp/stderr1" >&2; exit 1; }
"$chromium" "${flags[@]}" --user-data-dir="$tmp/profile2" --window-size=1280,2000 --hide-scrollbars \
  --screenshot="$shot" "file://$html" >/dev/null 2>"$tmp/stderr2" || { cat "$tmp/stderr2" >&2; exit 1; }
[ -s "$shot" ] || { echo "no screenshot written" >&2; exit 1; }

python3 - "$tmp/dom.html" "$min_images" <<'PY'
import html, json, re, sys
dom = open(sys.argv[1], encoding="utf-8").read()
m = re.search(r'<pre id="__check">(.*?)</pre>', dom, re.S)
if not m:
    sys.exit("the page did not finish loading (no probe output)")
seen = json.loads(html.unescape(m.group(1)))
print(json.dumps(seen))
bad = [i for i, (w, h, shown) in enumerate(seen["images"]) if w <= 0 or h <= 0 or shown <= 0]
if seen["errors"]:
    sys.exit("page errors: " + "; ".join(seen["errors"]))
if len(seen["images"]) < int(sys.argv[2]):
    sys.exit(f"only {len(seen['images'])} images, expected at least {sys.argv[2]}")
if bad:
    sys.exit(f"images not visible (naturalWidth 0): {bad}")
PY
