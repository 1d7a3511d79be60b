#!/usr/bin/env bash
# Loads a report.html in a real browser (Debian's chromium, headless) and checks what a reader
# sees: every image decodes, every in-page link has its target, every link to a file beside the
# report exists, and the page raises no error (script errors, console.error, failed loads).
# Usage: browser_check.sh REPORT_DIR SCREENSHOT.png
set -u
report_dir=$1
screenshot=$2
fail() { echo "FAIL (browser): $*"; exit 1; }
browser=$(command -v chromium || command -v chromium-browser) || fail "chromium is not installed (scripts/install-deps.sh --tests installs it)"
[ -s "$report_dir/report.html" ] || fail "no $report_dir/report.html"
probe="$report_dir/.browser-probe.html"  # beside the report, so that relative links resolve alike
trap 'rm -f "$probe"' EXIT
python3 - "$report_dir/report.html" "$probe" <<'PY'
import sys
page = open(sys.argv[1], encoding="utf-8").read()
# First on the page: record every error before the report's own content can raise one.
catch = ("<script>window.__errors=[];addEventListener('error',e=>__errors.push(e.message||('cannot load '+"
         "String(e.target&&(e.target.src||e.target.href)).slice(0,80))),true);(()=>{const ce=console.error;console.error=(...a)=>"
         "{__errors.push(a.join(' '));ce(...a);};})();</script>")
# Last: once loaded, the verdict as one line of text in the DOM ("PROBE" joined at run time, so the
# script's own text never matches).
judge = ("<script>addEventListener('load',()=>{const bad=[...__errors],files=[];for(const i of document.images)"
         "if(!(i.complete&&i.naturalWidth>0))bad.push('image '+(i.alt||i.src.slice(0,40)));"
         "for(const a of document.querySelectorAll('a[href]')){const h=a.getAttribute('href');"
         "if(h.startsWith('#')){if(!document.getElementById(decodeURIComponent(h.slice(1))))bad.push('link '+h);}"
         "else if(/^[a-z]+:/i.test(h))bad.push('link out of the report '+h);else files.push(h);}"
         "const o=document.createElement('pre');o.textContent=['PENDULAR','PROBE'].join('-')+' '+document.images.length+"
         "' images\\n'+files.map(f=>'FILE '+f).join('\\n')+'\\n'+bad.map(b=>'BAD '+b).join('\\n');document.body.appendChild(o);});</script>")
head = page.find("<head>")
page = page[:head + 6] + catch + page[head + 6:] if head >= 0 else catch + page
end = page.rfind("</body>")
page = page[:end] + judge + page[end:] if end >= 0 else page + judge
open(sys.argv[2], "w", encoding="utf-8").write(page)
PY
flags=(--headless --no-sandbox --disable-gpu --hide-scrollbars --virtual-time-budget=10000)
dom=$(timeout 120 "$browser" "${flags[@]}" --dump-dom "file://$(realpath "$probe")" 2> /dev/null) || fail "chromium did not load the report"
probe_text=$(sed -n '/PENDULAR-PROBE [0-9]/,/<\/pre>/p' <<< "$dom" | sed 's/<\/pre>.*//')
[ -n "$probe_text" ] || fail "the page never finished loading (no probe result)"
images=$(head -1 <<< "$probe_text" | awk '{print $2}')
[ "$images" -ge 1 ] || fail "the report shows no image"
bad=$(grep '^BAD ' <<< "$probe_text" | sed 's/&amp;/\&/g; s/&lt;/</g; s/&gt;/>/g')
[ -z "$bad" ] || fail "$(tr '\n' ';' <<< "$bad")"
files=0
while read -r _ target; do
  [ -n "$target" ] || continue
  files=$((files + 1))
  [ -s "$report_dir/$target" ] || fail "the report links $target, which is missing beside it"
done < <(grep '^FILE ' <<< "$probe_text")
mkdir -p "$(dirname "$screenshot")"
timeout 120 "$browser" "${flags[@]}" --window-size=1280,1600 --screenshot="$screenshot" "file://$(realpath "$report_dir/report.html")" \
  > /dev/null 2>&1 || fail "chromium could not take a screenshot"
[ -s "$screenshot" ] || fail "no screenshot written"
echo "browser: report.html loads in chromium with $images images, $files linked files, no error; screenshot $screenshot"
