#!/usr/bin/env bash
# The page in a real browser (ctest view_page_in_browser): plans cubicle query 5 as the demo
# does and vine query 0 with two planners (RRTConnect*+S and RRTConnect, 32 goals each), writes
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
# The cubicle page is the demo's (scripts/demo): query 5 planned to 32 random goal
# configurations and to one; its screenshot is the README's picture.
for n in 1 32; do
  "$multigoal" plan --task cubicle --query 5 --planner 'RRTConnect*+S' --goals "$n" --select random \
    --seed 1 --iterations 20000 --out "$out/cubicle_random$n" >/dev/null
done
"$multigoal" view --task cubicle --query 5 --path "$out/cubicle_random32" \
  --label "32 random goal configurations" --path "$out/cubicle_random1" \
  --label "1 random goal configuration" --out "$out/cubicle.html"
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
node "$here/test_view_page.mjs" "$web" "$out/cubicle.html" "$out/cubicle_random32/path.csv" "$out/view_cubicle.png"
node "$here/test_view_page.mjs" "$web" "$out/vine.html" "$out/vine_rrtcs/path.csv" "$out/view_vine.png"
