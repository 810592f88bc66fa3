#!/usr/bin/env bash
# cluster_slurm (issue 18): the sharded sweep on a real scheduler.
#
# Starts a private one-node SLURM on loopback (Debian's slurm-wlm, with its own munged, key and
# socket, so nothing system-wide is touched), then submits a small deterministic sweep
# (common.sh) through scripts/sweep.sbatch itself:
#   1. a job array of 4 shards and the dependent merge job (afterok), as the README does; the
#      merged runs.csv must equal the same sweep run in one process (every column but the two
#      measured in seconds; row order aside);
#   2. preemption: one array task is cancelled (scancel) once its shard has finished a run,
#      the array is resubmitted into the same directory, the cut shard resumes, and the merge
#      is again whole and equal to the one-process sweep;
#   3. bad input: SHARDS other than the array's size and an OUT whose parent is missing both
#      fail before writing anything, with one line naming the problem; a merge of shards of
#      two different sweeps fails with exit code 3.
# Prints the shards' run times (sweep.sbatch's own line in each job log). Every daemon it starts
# is stopped by its PID on exit, and the temporary directory is removed; the test fails if any
# process of its cluster outlives it.
#
#   slurm_test.sh MULTIGOAL REPOSITORY   (ctest: ctest -R cluster_slurm; MULTIGOAL_DATA_DIR set)
#
# Needs root (slurmd runs jobs as their submitter, munged runs as the munge user); skipped
# (exit 77) without root or without the packages (scripts/setup-deps installs them).
set -euo pipefail
test_name=cluster_slurm
limit=240  # seconds for the whole test: below ctest's TIMEOUT (300), so the cleanup always runs
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
# shellcheck source=tests/cluster/common.sh
source "$here/common.sh"

[ $# -eq 2 ] || { echo "usage: $0 MULTIGOAL REPOSITORY" >&2; exit 2; }
mg="$(realpath -- "$1")"
sweep_sbatch="$(realpath -- "$2")/scripts/sweep.sbatch"
[ -x "$mg" ] || die "$mg: not an executable"
[ -f "$sweep_sbatch" ] || die "$sweep_sbatch: missing"
for c in munged munge unmunge slurmctld slurmd sbatch squeue scancel scontrol sinfo setpriv; do
  command -v "$c" >/dev/null || skip "$c not found (scripts/setup-deps installs slurm-wlm and munge)"
done
[ "$(id -u)" -eq 0 ] || skip "needs root: slurmd runs jobs as their submitter, munged as munge"
id munge >/dev/null 2>&1 || skip "no munge user (the munge package creates it)"

# A SLURM job around this test (ctest inside an allocation) must not leak into the private one.
while read -r v; do unset "$v"; done < <(compgen -e | grep '^SLURM_' || true)

host="$(hostname -s)"
cpus="$(nproc)"
cpt=$((cpus / slots)); [ "$cpt" -ge 1 ] || cpt=1  # CPUs per shard: $slots shards at once

tmp="$(mktemp -d "${TMPDIR:-/tmp}/multigoal-slurm.XXXXXX")"
# slurm.conf takes the paths as they are, and a UNIX socket path has at most 107 bytes.
if ! [[ "$tmp" =~ ^[A-Za-z0-9/._-]+$ ]] || [ ${#tmp} -gt 80 ]; then
  rm -rf -- "$tmp"
  die "temporary directory '$tmp': use a short TMPDIR of plain characters"
fi
chmod 711 "$tmp"  # munged, running as munge, must reach its directory inside
mkdir -p "$tmp/logs" "$tmp/state" "$tmp/spool" "$tmp/run" "$tmp/work"
sock="$tmp/munge/munge.socket"
conf="$tmp/slurm.conf"
export SLURM_CONF="$conf"  # every client command (sbatch, squeue, ...) talks to this cluster

munged_pid="" slurmctld_pid="" slurmd_pid=""

# running PID: the process exists and is not a zombie.
running() {
  local s
  [ -n "$1" ] && s="$(ps -o stat= -p "$1" 2>/dev/null)" && [ -n "$s" ] && [ "${s:0:1}" != Z ]
}
# live_daemons: the PIDs of the munge and SLURM daemons and job step daemons now running.
live_daemons() {
  local name pid
  for name in munged slurmctld slurmd slurmstepd; do
    for pid in $(pgrep -x "$name"); do running "$pid" && echo "$pid"; done
  done | sort
}
# ours: the live processes that this test's cluster started: those naming its directory, and
# daemons that were not there before it.
ours() {
  local pid
  { for pid in $(pgrep -f -- "$tmp"); do running "$pid" && echo "$pid"; done
    comm -13 <(echo "$before") <(live_daemons); } | grep . | sort -un
}
before="$(live_daemons)"  # such daemons already there are not ours

# stop NAME PID: SIGTERM, up to 10 s to exit, then SIGKILL; reaps it (each is our child).
stop() {
  local name="$1" pid="$2" i
  [ -n "$pid" ] || return 0
  if running "$pid"; then
    kill -TERM "$pid" 2>/dev/null
    for i in $(seq 100); do running "$pid" || break; sleep 0.1; done
    if running "$pid"; then
      echo "$test_name: $name (pid $pid) ignored SIGTERM: SIGKILL" >&2
      kill -KILL "$pid" 2>/dev/null
    fi
  fi
  wait "$pid" 2>/dev/null
  return 0
}

cleanup() {
  local rc=$? ids i leftovers
  set +e
  if running "$slurmctld_pid"; then
    # After a failure part-way: cancel what is still queued or running, and let it end.
    ids="$(squeue -h -o %A 2>/dev/null | sort -u)"
    if [ -n "$ids" ]; then
      # shellcheck disable=SC2086  # job ids: numbers, one per word
      scancel $ids
      for i in $(seq 150); do [ -z "$(squeue -h -o %A 2>/dev/null)" ] && break; sleep 0.2; done
    fi
  fi
  stop slurmd "$slurmd_pid"
  stop slurmctld "$slurmctld_pid"
  stop munged "$munged_pid"
  # Nothing of this cluster may outlive the test: no process naming its directory, and no
  # SLURM or munge daemon that was not there before. A job's step daemon (slurmstepd, a child
  # of init) may take a moment to exit after its job: up to 10 s.
  for i in $(seq 100); do [ -z "$(ours)" ] && break; sleep 0.1; done
  leftovers="$(ours)"
  if [ -n "$leftovers" ]; then
    echo "$test_name: FAIL: left running, now killed:" >&2
    # shellcheck disable=SC2086  # PIDs: numbers, one per word
    ps -o pid=,args= -p "$(echo $leftovers | tr ' ' ,)" >&2
    # shellcheck disable=SC2086
    kill -KILL $leftovers 2>/dev/null
    [ "$rc" -eq 0 ] && rc=1
  fi
  if [ "$rc" -ne 0 ] && [ "$rc" -ne 77 ]; then
    for f in "$tmp"/logs/slurmctld.log "$tmp"/logs/slurmd.log "$tmp"/munge/munged.log; do
      [ -f "$f" ] && { echo "--- last lines of $(basename "$f")" >&2; tail -n 15 "$f" >&2; }
    done
  fi
  rm -rf -- "$tmp"
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 129' HUP; trap 'exit 130' INT; trap 'exit 143' TERM

# until_ok SECONDS_MAX WHAT COMMAND...: run COMMAND every 0.1 s until it succeeds.
until_ok() {
  local max="$1" what="$2" end; shift 2
  end=$((SECONDS + max))
  until "$@" >/dev/null; do
    [ "$SECONDS" -lt "$end" ] || die "$what: not within $max s"
    sleep 0.1
  done
}

# ---- the cluster ---------------------------------------------------------------------------

# munge: a private daemon with its own key, socket, pid, log and seed files.
mkdir -m 755 "$tmp/munge"
(umask 077 && dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none)
chown -R munge:munge "$tmp/munge"
setpriv --reuid=munge --regid=munge --init-groups \
  munged --foreground --socket="$sock" --key-file="$tmp/munge/munge.key" \
  --pid-file="$tmp/munge/munged.pid" --log-file="$tmp/munge/munged.log" \
  --seed-file="$tmp/munge/munged.seed" </dev/null >"$tmp/logs/munged.out" 2>&1 &
munged_pid=$!
munge_roundtrip() {
  running "$munged_pid" || die "munged exited: $(tail -n 3 "$tmp/logs/munged.out")"
  munge -n -S "$sock" 2>/dev/null | unmunge -S "$sock" >/dev/null 2>&1
}
until_ok 15 "munged answering on $sock" munge_roundtrip

# Two ports nobody listens on (a connection to them is refused).
port_free() { ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }
pick_port() {
  local p i
  for i in $(seq 100); do
    p=$((20000 + RANDOM % 30000))
    [ "$p" != "${1:-}" ] && port_free "$p" && { echo "$p"; return 0; }
  done
  return 1
}
ctld_port="$(pick_port)" || die "no free port"
slurmd_port="$(pick_port "$ctld_port")" || die "no free port"

# Memory: a little less than slurmd will find, so that the node is not drained for it; the
# script's --mem=4G is kept where the machine has that much.
mem_mb=$(( $(awk '/^MemTotal:/ { print $2 }' /proc/meminfo) * 9 / 10 / 1024 ))
mem_opt=(); [ "$mem_mb" -ge 4096 ] || mem_opt=(--mem="$((mem_mb / 2))M")
: >"$tmp/plugstack.conf"  # no SPANK plugins from /etc/slurm
cat >"$conf" <<EOF
# Written by tests/cluster/slurm_test.sh: a private one-node cluster on loopback.
ClusterName=multigoaltest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
CommunicationParameters=NoCtldInAddrAny,NoInAddrAny
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$sock
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/run/slurmctld.pid
SlurmdPidFile=$tmp/run/slurmd.pid
SlurmctldLogFile=$tmp/logs/slurmctld.log
SlurmdLogFile=$tmp/logs/slurmd.log
PlugStackConfig=$tmp/plugstack.conf
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
MailProg=$(type -P true)
ReturnToService=2
KillWait=5
MinJobAge=600
NodeName=$host NodeHostname=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=multigoal Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF

t_all="$(now)"
slurmctld -D -f "$conf" </dev/null >"$tmp/logs/slurmctld.out" 2>&1 &
slurmctld_pid=$!
slurmd -D -f "$conf" -N "$host" </dev/null >"$tmp/logs/slurmd.out" 2>&1 &
slurmd_pid=$!
node_idle() {
  running "$slurmctld_pid" || die "slurmctld exited: $(tail -n 3 "$tmp/logs/slurmctld.out")"
  running "$slurmd_pid" || die "slurmd exited: $(tail -n 3 "$tmp/logs/slurmd.out")"
  [ "$(sinfo -h -n "$host" -o %T 2>/dev/null)" = idle ]
}
until_ok 30 "node $host idle (slurmctld pid $slurmctld_pid, slurmd pid $slurmd_pid)" node_idle
# Loopback only: both daemons listen on 127.0.0.1 and nowhere else.
if command -v ss >/dev/null; then
  for p in "$ctld_port" "$slurmd_port"; do
    addrs="$(ss -Htln "sport = :$p" | awk '{ print $4 }' | sort -u)"
    [ "$addrs" = "127.0.0.1:$p" ] || die "port $p listens on '$addrs', not 127.0.0.1 only"
  done
fi
say "$(sinfo --version) up in $(elapsed "$t_all") s: node $host, $cpus CPUs, $cpt per shard," \
    "ports $ctld_port and $slurmd_port on 127.0.0.1, private munged"

# ---- helpers -------------------------------------------------------------------------------

# submit NAME ARRAY [VAR=VALUE...]: sweep.sbatch as a job array running the test's sweep, with
# the settings VAR=VALUE on top (sweep.sbatch reads them from the environment sbatch passes);
# prints the job id. The job logs are $tmp/logs/NAME-JOB_TASK.out.
sweep_vars=(TASK PLANNERS GOALS SELECT SEEDS BUDGET QUERIES QUERY_LIST OUT MULTIGOAL JOBS SHARDS)
unset_vars=(); for v in "${sweep_vars[@]}"; do unset_vars+=(-u "$v"); done
submit() {
  local name="$1" array="$2" id; shift 2
  id="$(env "${unset_vars[@]}" TASK="$SWEEP_TASK" QUERY_LIST="$SWEEP_QUERY_LIST" \
          PLANNERS="$SWEEP_PLANNERS" GOALS="$SWEEP_GOALS" SELECT="$SWEEP_SELECT" \
          SEEDS="$SWEEP_SEEDS" BUDGET="$SWEEP_BUDGET" MULTIGOAL="$mg" JOBS=1 "$@" \
        sbatch --parsable --array="$array" --cpus-per-task="$cpt" ${mem_opt[@]+"${mem_opt[@]}"} \
          --chdir="$tmp/work" --output="$tmp/logs/$name-%A_%a.out" "$sweep_sbatch")" ||
    die "sbatch of $name failed"
  echo "${id%%;*}"
}

# submit_merge NAME DEPENDENCY SWEEP_DIR: the README's dependent merge job, into SWEEP_DIR/all.
# The shard glob is left for the job's shell to expand when it runs; the paths are quoted.
submit_merge() {
  local name="$1" dep="$2" dir="$3" cmd id
  cmd="$(printf '%q' "$mg") merge $(printf '%q' "$dir")/shard-* --out $(printf '%q' "$dir/all")"
  id="$(sbatch --parsable --dependency="$dep" --kill-on-invalid-dep=yes --chdir="$tmp/work" \
          --output="$tmp/logs/$name-%j.out" --wrap "$cmd")" || die "sbatch of $name failed"
  echo "${id%%;*}"
}

# wait_jobs JOBID...: until none of them is pending or running.
wait_jobs() {
  local ids q
  ids="$(IFS=,; echo "$*")"
  while :; do
    q="$(squeue -h -j "$ids" -o %i)" || die "squeue -j $ids failed"
    [ -z "$q" ] && return 0
    [ "$SECONDS" -lt "$limit" ] || die "still queued or running after $limit s: $(tr '\n' ' ' <<<"$q")"
    sleep 0.2
  done
}

# states JOBID: "TASK STATE EXITCODE" per array task, by task ("-" for a job that is no array).
states() {
  scontrol -o show job "$1" | awk '{
    t = "-"; s = e = "?"
    for (i = 1; i <= NF; i++) {
      k = $i; sub(/=.*/, "", k); v = $i; sub(/^[^=]*=/, "", v)
      if (k == "ArrayTaskId") t = v; else if (k == "JobState") s = v; else if (k == "ExitCode") e = v
    }
    print t, s, e }' | sort -n
}
# expect_states WHAT JOBID LINE...: the job ended as LINE... (see states).
expect_states() {
  local what="$1" id="$2" want got; shift 2
  want="$(printf '%s\n' "$@")"
  got="$(states "$id")"
  [ "$got" = "$want" ] || die "$what: job $id ended as [$(tr '\n' ' ' <<<"$got")], expected [$(tr '\n' ' ' <<<"$want")]"
}
all_completed() { local i; for i in $(seq 0 $(($1 - 1))); do echo "$i COMPLETED 0:0"; done; }

# shard_times NAME JOBID: sweep.sbatch's timing line of each task of the job.
shard_times() {
  local f
  for f in "$tmp/logs/$1-$2_"*.out; do
    grep -h '^sweep.sbatch: shard' "$f" || die "$f: no timing line"
  done | sort -t' ' -k3,3n | sed "s/^/$test_name:   /"
}

# ---- 1. the README's flow: array of shards, dependent merge ---------------------------------

shards=4
reference_sweep "$mg" "$tmp/reference"

t0="$(now)"
jid="$(submit sweep "0-$((shards - 1))" OUT="$tmp/sweep" SHARDS=$shards)"
mid="$(submit_merge sweep-merge "afterok:$jid" "$tmp/sweep")"
wait_jobs "$jid" "$mid"
mapfile -t ok < <(all_completed $shards)
expect_states "the array" "$jid" "${ok[@]}"
expect_states "the merge" "$mid" "- COMPLETED 0:0"
say "array of $shards shards + dependent merge (jobs $jid, $mid): $(elapsed "$t0") s from submission to merged; shards:"
shard_times sweep "$jid"
same_sweep "$tmp/reference" "$tmp/sweep/all" "SLURM array, $shards shards"

# ---- 2. preemption: cancel one task mid-shard, resubmit, merge again ------------------------

victim=1
share=$(( (SWEEP_RUNS - victim + shards - 1) / shards ))  # the victim shard's runs
t0="$(now)"
jid="$(submit cut "0-$((shards - 1))" OUT="$tmp/cut" SHARDS=$shards)"
runs_csv="$tmp/cut/shard-$victim/runs.csv"
# Cancel the task once its shard has a finished run in its runs.csv.
polls=0
until [ "$(whole_runs "$runs_csv")" -ge 1 ]; do
  [ "$SECONDS" -lt "$limit" ] || die "shard $victim wrote no run within $limit s"
  # Every second: the task is still pending or running (-r: one line per array task).
  if [ $((++polls % 20)) -eq 0 ] && ! squeue -h -r -j "$jid" -o %K | grep -x "$victim" >/dev/null; then
    die "task $victim ended before its shard wrote a run: $(states "$jid" | tr '\n' ' ')"
  fi
  sleep 0.05
done
scancel "${jid}_$victim"
wait_jobs "$jid"
state="$(states "$jid" | awk -v t="$victim" '$1 == t { print $2 }')"
[ "$state" = CANCELLED ] || die "task $victim ended $state before it was cancelled: lengthen the sweep's runs"
others="$(states "$jid" | awk -v t="$victim" '$1 != t && ($2 != "COMPLETED" || $3 != "0:0")')"
[ -z "$others" ] || die "the other tasks of the cut array: $others"
kept="$(whole_runs "$runs_csv")"
[ "$kept" -lt "$share" ] || die "the cancelled shard has all $share runs: the cancel came too late"
say "preemption: scancel ${jid}_$victim with $kept of its $share runs done (CANCELLED after $(elapsed "$t0") s)"

t0="$(now)"
jid2="$(submit resubmit "0-$((shards - 1))" OUT="$tmp/cut" SHARDS=$shards)"
mid="$(submit_merge resubmit-merge "afterok:$jid2" "$tmp/cut")"
wait_jobs "$jid2" "$mid"
expect_states "the resubmitted array" "$jid2" "${ok[@]}"
expect_states "the merge after the resubmission" "$mid" "- COMPLETED 0:0"
grep -q "$kept from before" "$tmp/logs/resubmit-${jid2}_$victim.out" ||
  die "the resubmitted shard $victim did not resume from its $kept runs"
say "resubmitted array + merge (jobs $jid2, $mid): $(elapsed "$t0") s; the finished shards skip, shard $victim resumes:"
shard_times resubmit "$jid2"
same_sweep "$tmp/reference" "$tmp/cut/all" "SLURM, shard $victim cancelled and resubmitted"

# ---- 3. bad input ----------------------------------------------------------------------------

jid_shards="$(submit bad-shards 0-1 OUT="$tmp/bad-shards" SHARDS=4)"
jid_out="$(submit bad-out 0 OUT="$tmp/missing/sweep")"
jid_other="$(submit other 0 OUT="$tmp/other" BUDGET="--iterations 500" QUERY_LIST=3 GOALS=1 \
             SELECT=closest SEEDS=1)"
wait_jobs "$jid_shards" "$jid_out" "$jid_other"

# A shard count that does not match the array: every task fails, one line, nothing written.
expect_states "SHARDS=4 with --array=0-1" "$jid_shards" "0 FAILED 2:0" "1 FAILED 2:0"
for t in 0 1; do
  got="$(cat "$tmp/logs/bad-shards-${jid_shards}_$t.out")"
  [ "$got" = "sweep.sbatch: SHARDS=4 but the job array has 2 tasks (--array); make them equal" ] ||
    die "SHARDS mismatch, task $t: '$got'"
done
[ ! -e "$tmp/bad-shards" ] || die "SHARDS mismatch: $tmp/bad-shards was written"
say "SHARDS=4 with --array=0-1: both tasks FAILED (exit 2): $got"

# OUT's parent missing on the node: an error naming the directory and the node, nothing written.
expect_states "OUT's parent missing" "$jid_out" "0 FAILED 3:0"
got="$(cat "$tmp/logs/bad-out-${jid_out}_0.out")"
want="sweep.sbatch: $tmp/missing: no such directory on $(hostname) (the parent of OUT=$tmp/missing/sweep must exist there: is the shared filesystem mounted?)"
[ "$got" = "$want" ] || die "missing OUT parent: '$got'"
[ ! -e "$tmp/missing" ] || die "missing OUT parent: $tmp/missing was created"
say "OUT with a missing parent: FAILED (exit 3): ${got//$tmp/\$TMP}"

# Shards of two different sweeps (another budget): merge refuses, exit 3, as a SLURM job too.
expect_states "the other sweep" "$jid_other" "0 COMPLETED 0:0"
rc=0
out="$(timeout "$(remaining)" sbatch --parsable --wait --chdir="$tmp/work" --output="$tmp/logs/bad-merge-%j.out" \
         --wrap "$(printf '%q ' "$mg" merge "$tmp/sweep/shard-0" "$tmp/other/shard-0" --out "$tmp/bad-merge")")" ||
  rc=$?
got="$(cat "$tmp/logs/bad-merge-${out%%;*}.out")"
[ "$rc" -eq 3 ] || die "merge of two sweeps: exit $rc, expected 3 ($got)"
[[ "$got" == *"/other/shard-0/sweep.txt: not the sweep of $tmp/sweep/shard-0: it holds a sweep with other checkpoints or goals"* ]] ||
  die "merge of two sweeps: '$got'"
[ ! -e "$tmp/bad-merge" ] || die "merge of two sweeps: $tmp/bad-merge was written"
say "merge of two sweeps: exit 3: ${got//$tmp/\$TMP}"

say "PASS in $(elapsed "$t_all") s (cleanup follows)"
