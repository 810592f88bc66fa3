#!/bin/bash
# The full comparison sweep of one task as a SLURM job array: each array task runs one
# deterministic shard (`--shard I/N`) into its own directory; a dependent job merges them and
# writes the summary and plots. From the repository root, after scripts/build:
#
#   mkdir -p results   # the job logs go there (#SBATCH --output below)
#   jid=$(sbatch --parsable --export=ALL,TASK=vine scripts/sweep.sbatch)
#   sbatch --dependency=afterok:$jid --wrap \
#     "build/cli/multigoal merge results/vine/shard-* --out results/vine/all"
#
# Settings come from the environment (sbatch passes it on; export a value that holds commas,
# such as GOALS=1,5, rather than writing it into --export=...). Unset, each has the full
# sweep's value:
#   TASK        vine                  the task (cubicle or vine)
#   PLANNERS    RRTConnect*+S,optimiser-discrete,optimiser-continuous
#   GOALS       1,2,5,10,20,32,64,all
#   SELECT      random,closest
#   SEEDS       1-3
#   BUDGET      --time 10             or --iterations I (reproducible to the bit)
#   QUERIES     (all queries)         a count, spread evenly over the task's queries
#   QUERY_LIST  (all queries)         indices, e.g. 3,12 (not together with QUERIES)
#   OUT         results/$TASK         the sweep's directory; shard I goes to OUT/shard-I
#   MULTIGOAL   build/cli/multigoal   the multigoal command
#   JOBS        $SLURM_CPUS_PER_TASK  worker processes per shard (2 without it)
#   SHARDS      (the array's size)    the shard count you mean; if set, it must equal the
#                                     array's task count, else the task fails before writing
#
# The shard index is the array index less the array's first index, the shard count the
# array's task count: change --array to use more or fewer machines, keeping its indices
# consecutive (A-B; a step or a gap fails every task before writing).
#
# Output directory: OUT and OUT/shard-I are created when missing, but OUT's parent directory
# must already exist on the node (results/ above, which the job logs need anyway). A missing
# parent is an error naming the node: it usually means the shared filesystem is not mounted
# there, and creating the path would scatter shards over node-local disks.
#
# A shard that is cut off (time limit, preemption, scancel) resumes where it stopped when
# resubmitted into the same OUT: its finished runs are in its runs.csv, a torn last run is
# dropped. Resubmit the whole array (the same --array and settings): the finished shards find
# all their runs there and exit in seconds. A merge that depended on the cut array never runs
# (afterok fails for good once a task failed): submit it again with afterok on the resubmission.
#SBATCH --job-name=multigoal-sweep
#SBATCH --array=0-15
#SBATCH --cpus-per-task=2
#SBATCH --mem=4G
#SBATCH --time=08:00:00
#SBATCH --output=results/slurm-%A_%a.out
set -euo pipefail

fail() {  # fail CODE MESSAGE: one line on stderr (the job log), then exit CODE
  echo "sweep.sbatch: $2" >&2
  exit "$1"
}

# shown VALUE: VALUE for a one-line message, never evaluated: as given in single quotes, or in
# bash's $'...' quoting (printf %q) where it holds a control character such as a newline.
shown() {
  if [[ "$1" == *[[:cntrl:]]* ]]; then printf '%q' "$1"; else printf "'%s'" "$1"; fi
}

# digits NAME VALUE: fail 2 unless VALUE (the setting NAME's) is 1 to 9 decimal digits. Every
# number from the environment passes this before bash arithmetic sees it: $(( X )) evaluates
# X's value as an expression, recursively, so a value such as 'A[$(command)]' would run the
# command. Digits only (no sign, space or expression), and few enough to stay far below
# 2^63; the arithmetic then reads them as 10#VALUE, so a leading zero is not octal.
digits() {
  [[ "$2" =~ ^[0-9]{1,9}$ ]] || fail 2 "$1=$(shown "$2"): not a non-negative integer"
}

# The array: shard index and count. Nothing is written before these checks. SLURM sets all
# four variables in an array task; an empty one counts as unset.
[ -n "${SLURM_ARRAY_TASK_ID:-}" ] ||
  fail 2 "not a job array task (submit with sbatch; --array sets the shards)"
for v in SLURM_ARRAY_TASK_ID SLURM_ARRAY_TASK_MIN SLURM_ARRAY_TASK_MAX SLURM_ARRAY_TASK_COUNT; do
  [ -z "${!v:-}" ] || digits "$v" "${!v}"
done
[ -n "${SLURM_ARRAY_TASK_MIN:-}" ] ||
  fail 2 "SLURM_ARRAY_TASK_MIN is not set (the array's first index; SLURM sets it with SLURM_ARRAY_TASK_ID)"
id=$((10#$SLURM_ARRAY_TASK_ID))
min=$((10#$SLURM_ARRAY_TASK_MIN))
if [ -n "${SLURM_ARRAY_TASK_MAX:-}" ]; then
  max=$((10#$SLURM_ARRAY_TASK_MAX))
  [ "$max" -ge "$min" ] ||
    fail 2 "SLURM_ARRAY_TASK_MAX=$max is below SLURM_ARRAY_TASK_MIN=$min"
fi
if [ -n "${SLURM_ARRAY_TASK_COUNT:-}" ]; then
  count=$((10#$SLURM_ARRAY_TASK_COUNT))
  [ "$count" -ge 1 ] || fail 2 "SLURM_ARRAY_TASK_COUNT=$count: the job array has no tasks"
  # The shard index is the array index less the first one, so the indices must be consecutive:
  # with a step or a gap (--array=0-15:4, --array=0,2) some tasks would have no shard.
  [ -z "${max:-}" ] || [ $((max - min + 1)) -eq "$count" ] ||
    fail 2 "SLURM_ARRAY_TASK_COUNT=$count but SLURM_ARRAY_TASK_MIN=$min and SLURM_ARRAY_TASK_MAX=$max span $((max - min + 1)) indices: give --array consecutive indices (A-B, no step or gap)"
elif [ -n "${max:-}" ]; then
  count=$((max - min + 1))
else
  fail 2 "neither SLURM_ARRAY_TASK_COUNT nor SLURM_ARRAY_TASK_MAX is set (the array's size)"
fi
shard=$((id - min))
[ "$shard" -ge 0 ] || fail 2 "SLURM_ARRAY_TASK_ID=$id is below SLURM_ARRAY_TASK_MIN=$min"
[ "$shard" -lt "$count" ] ||
  fail 2 "SLURM_ARRAY_TASK_ID=$id is shard $shard of a job array of $count tasks from SLURM_ARRAY_TASK_MIN=$min"
if [ -n "${SHARDS:-}" ]; then
  digits SHARDS "$SHARDS"
  [ $((10#$SHARDS)) -eq "$count" ] ||
    fail 2 "SHARDS=$SHARDS but the job array has $count tasks (--array); make them equal"
fi

# The sweep, defaults as in the full run.
task="${TASK:-vine}"
planners="${PLANNERS:-RRTConnect*+S,optimiser-discrete,optimiser-continuous}"
goals="${GOALS:-1,2,5,10,20,32,64,all}"
select="${SELECT:-random,closest}"
seeds="${SEEDS:-1-3}"
budget="${BUDGET:---time 10}"
out="${OUT:-results/$task}"
multigoal="${MULTIGOAL:-build/cli/multigoal}"
jobs="${JOBS:-${SLURM_CPUS_PER_TASK:-2}}"
# --jobs takes a plain count; multigoal checks its range (1 and up).
if [ -n "${JOBS:-}" ]; then digits JOBS "$jobs"
elif [ -n "${SLURM_CPUS_PER_TASK:-}" ]; then digits SLURM_CPUS_PER_TASK "$jobs"
fi
jobs=$((10#$jobs))

# BUDGET is two words, an option and its value; split it without globbing or evaluating it.
[[ "$budget" =~ ^--(time|iterations)\ +[^[:space:]]+$ ]] ||
  fail 2 "BUDGET=$(shown "$budget") is not '--time SECONDS' or '--iterations I'"
read -r -a budget_args <<<"$budget"

queries=()
if [ -n "${QUERIES:-}" ] && [ -n "${QUERY_LIST:-}" ]; then
  fail 2 "QUERIES and QUERY_LIST are both set; give one"
elif [ -n "${QUERIES:-}" ]; then
  queries=(--queries "$QUERIES")
elif [ -n "${QUERY_LIST:-}" ]; then
  queries=(--query-list "$QUERY_LIST")
fi

[ -x "$multigoal" ] || fail 3 "$multigoal: not an executable on $(hostname) (MULTIGOAL)"
parent="$(dirname -- "$out")"
[ -d "$parent" ] ||
  fail 3 "$parent: no such directory on $(hostname) (the parent of OUT=$out must exist there: is the shared filesystem mounted?)"

started="$(date +%s.%N)"
"$multigoal" compare --task "$task" ${queries[@]+"${queries[@]}"} \
  --planners "$planners" \
  --goals "$goals" --select "$select" --seeds "$seeds" "${budget_args[@]}" \
  --jobs "$jobs" --shard "$shard/$count" --no-report \
  --out "$out/shard-$shard"
finished="$(date +%s.%N)"
# One line for the job log; the cluster test reads its timings from it.
awk -v s="$started" -v f="$finished" -v i="$shard" -v n="$count" -v t="$task" \
  -v h="$(hostname)" 'BEGIN { printf "sweep.sbatch: shard %s/%s of %s done on %s in %.2f s\n", i, n, t, h, f - s }'
