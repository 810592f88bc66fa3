#!/usr/bin/env bash
# The page in a real browser (ctest view_page_in_browser): plans cubicle query 0 with three
# planners and vine query 0 with two (RRTConnect*+S and RRTConnect, 32 goals each), writes
# each task's page with `multigoal view`, checks its size (target: under 2 MB) and runs
# test_view_page.mjs on it in headless chromium, which saves the screenshot the README shows.
# Usage: test_view_page.sh MULTIGOAL WEB_DIR OUT_DIR
set -euo pipefail
multigoal="$1"
web="$2"
out="$3"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
rm -rf "$out"
mkdir -p "$out"
"$multigoal" plan --task cubicle --query 0 --planner 'RRTConnect*+S' --iterations 3000 --out "$out/cubicle_rrtcs" >/dev/null
"$multigoal" plan --task cubicle --query 0 --planner RRTConnect --goals 1 --iterations 3000 --out "$out/cubicle_rrtc" >/dev/null
"$multigoal" plan --task cubicle --query 0 --planner optimiser-discrete --iterations 600 --out "$out/cubicle_opt" >/dev/null
"$multigoal" view --task cubicle --query 0 --path "$out/cubicle_rrtcs" --path "$out/cubicle_rrtc" \
  --path "$out/cubicle_opt" --out "$out/cubicle.html"
"$multigoal" plan --task vine --query 0 --planner 'RRTConnect*+S' --iterations 20000 --out "$out/vine_rrtcs" >/dev/null
"$multigoal" plan --task vine --query 0 --planner RRTConnect --iterations 60000 --out "$out/vine_rrtc" >/dev/null
"$multigoal" view --task vine --query 0 --path "$out/vine_rrtcs" --path "$out/vine_rrtc" --out "$out/vine.html"
for task in cubicle vine; do
  bytes=$(stat -c %s "$out/$task.html")
  echo "$task.html: $bytes bytes"
  if [ "$bytes" -ge 2000000 ]; then
    echo "FAIL $task.html is $bytes bytes, over the 2 MB target" >&2
    exit 1
  fi
done
node "$here/test_view_page.mjs" "$web" "$out/cubicle.html" "$out/cubicle_rrtcs/path.csv" "$out/view_cubicle.png"
node "$here/test_view_page.mjs" "$web" "$out/vine.html" "$out/vine_rrtcs/path.csv" "$out/view_vine.png"
