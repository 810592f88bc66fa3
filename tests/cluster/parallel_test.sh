#!/usr/bin/env bash
# cluster_parallel (issue 18): the sharded sweep with GNU parallel. Three shards of a small
# deterministic sweep (common.sh) run as `multigoal compare --shard {}/3`, `multigoal merge`
# joins them, and the merged runs.csv must equal the same sweep run in one process (every
# column but the two measured in seconds; row order aside). Prints each shard's run time from
# parallel's job log. Leaves nothing behind: its files live in one temporary directory.
#
#   parallel_test.sh MULTIGOAL     (ctest: ctest -R cluster_parallel; MULTIGOAL_DATA_DIR set)
set -euo pipefail
test_name=cluster_parallel
limit=90  # seconds for the whole test (ctest's TIMEOUT is 120)
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
# shellcheck source=tests/cluster/common.sh
source "$here/common.sh"

[ $# -eq 1 ] || { echo "usage: $0 MULTIGOAL" >&2; exit 2; }
mg="$(realpath -- "$1")"
[ -x "$mg" ] || die "$mg: not an executable"
command -v parallel >/dev/null || skip "GNU parallel is not installed (scripts/setup-deps installs it)"

shards=3
tmp="$(mktemp -d "${TMPDIR:-/tmp}/multigoal-parallel.XXXXXX")"
had_home=0; [ -e "$HOME/.parallel" ] && had_home=1
cleanup() {
  local rc=$?
  rm -rf -- "$tmp"
  # GNU parallel keeps state in $PARALLEL_HOME (set below); nothing may appear in $HOME.
  if [ "$had_home" -eq 0 ] && [ -e "$HOME/.parallel" ]; then
    echo "$test_name: FAIL: $HOME/.parallel was created" >&2
    [ "$rc" -eq 0 ] && rc=1
  fi
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 129' HUP; trap 'exit 130' INT; trap 'exit 143' TERM
export PARALLEL_HOME="$tmp/parallel-home" TMPDIR="$tmp"
mkdir -p "$PARALLEL_HOME"

t_all="$(now)"
reference_sweep "$mg" "$tmp/reference"

# The shards: -q quotes every word of the command for the shell parallel runs it in (the
# planner name holds a '*'); {} is the shard index. One worker per shard, $slots at a time.
t0="$(now)"
mapfile -t indices < <(seq 0 $((shards - 1)))
timeout "$(remaining)" parallel --will-cite -q -j "$slots" --halt now,fail=1 --joblog "$tmp/joblog" \
  "$mg" compare "${sweep_args[@]}" --jobs 1 --shard "{}/$shards" --no-report \
  --out "$tmp/sweep/shard-{}" ::: "${indices[@]}" >"$tmp/shards.log" 2>&1 ||
  { cat "$tmp/shards.log" >&2; die "a shard failed"; }
say "$shards shards with parallel -j $slots: $(elapsed "$t0") s in all"
# The job log: Seq Host Starttime JobRuntime Send Receive Exitval Signal Command (tab-separated).
tail -n +2 "$tmp/joblog" | sort -n |
  awk -F'\t' -v n="$shards" -v name="$test_name" \
    '{ printf "%s: shard %d/%d: %.2f s (exit %s)\n", name, $1 - 1, n, $4, $7 }'
awk -F'\t' 'NR > 1 && ($7 != 0 || $8 != 0) { bad = 1 } END { exit bad }' "$tmp/joblog" ||
  die "a shard exited non-zero (job log: $(cat "$tmp/joblog"))"

# Every shard holds its share of the runs (index modulo the shard count), none more.
for i in $(seq 0 $((shards - 1))); do
  want=$(( (SWEEP_RUNS - i + shards - 1) / shards ))
  got="$(whole_runs "$tmp/sweep/shard-$i/runs.csv")"
  [ "$got" -eq "$want" ] || die "shard $i holds $got runs, expected $want"
done

t0="$(now)"
timeout "$(remaining)" "$mg" merge "$tmp"/sweep/shard-* --out "$tmp/sweep/all" >"$tmp/merge.log" 2>&1 ||
  { cat "$tmp/merge.log" >&2; die "merge failed"; }
say "merge (with the report): $(elapsed "$t0") s"
same_sweep "$tmp/reference" "$tmp/sweep/all" "parallel, $shards shards"
say "PASS in $(elapsed "$t_all") s"
