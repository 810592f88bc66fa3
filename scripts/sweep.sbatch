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
# array's task count: change --array to use more or fewer machines.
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

# The array: shard index and count. Nothing is written before these checks.
[ -n "${SLURM_ARRAY_TASK_ID:-}" ] ||
  fail 2 "not a job array task (submit with sbatch; --array sets the shards)"
count="${SLURM_ARRAY_TASK_COUNT:-$((SLURM_ARRAY_TASK_MAX - SLURM_ARRAY_TASK_MIN + 1))}"
shard="$((SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN))"
if [ -n "${SHARDS:-}" ] && [ "$SHARDS" != "$count" ]; then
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

# BUDGET is two words, an option and its value; split it without globbing or evaluating it.
[[ "$budget" =~ ^--(time|iterations)\ +[^[:space:]]+$ ]] ||
  fail 2 "BUDGET='$budget' is not '--time SECONDS' or '--iterations I'"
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
