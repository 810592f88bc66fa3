#!/bin/bash
# The full comparison sweep of one task as a SLURM job array: each array task runs one
# deterministic shard (`--shard I/N`) into its own directory; a dependent job merges them and
# writes the summary and plots. From the repository root, after scripts/build:
#
#   jid=$(sbatch --parsable --export=ALL,TASK=vine scripts/sweep.sbatch)
#   sbatch --dependency=afterok:$jid --wrap \
#     "build/cli/multigoal merge results/vine/shard-* --out results/vine/all"
#
# A shard that is cut off (time limit, preemption) resumes where it stopped when resubmitted:
# its finished runs are in its runs.csv. Change --array to use more or fewer machines; the
# shard count follows it.
#SBATCH --job-name=multigoal-sweep
#SBATCH --array=0-15
#SBATCH --cpus-per-task=2
#SBATCH --mem=4G
#SBATCH --time=08:00:00
#SBATCH --output=results/slurm-%A_%a.out
set -euo pipefail
task="${TASK:-vine}"
count="${SLURM_ARRAY_TASK_COUNT:-$((SLURM_ARRAY_TASK_MAX - SLURM_ARRAY_TASK_MIN + 1))}"
shard="$((SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN))"
build/cli/multigoal compare --task "$task" \
  --planners 'RRTConnect*+S,optimiser-discrete,optimiser-continuous' \
  --goals 1,2,5,10,20,32,64,all --select random,closest --seeds 1-3 --time 10 \
  --jobs "${SLURM_CPUS_PER_TASK:-2}" --shard "$shard/$count" --no-report \
  --out "results/$task/shard-$shard"
