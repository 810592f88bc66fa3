#!/usr/bin/env bash
# cluster_sbatch_env: scripts/sweep.sbatch refuses hostile or malformed numbers from its
# environment before it uses them. bash arithmetic evaluates a variable's value as an
# expression, recursively, so an unchecked SLURM_ARRAY_TASK_ID='SLURM_ARRAY_TASK_MIN[$(cmd)]'
# in $(( ... )) would run cmd. Each case runs sweep.sbatch with bash, without SLURM and without
# a build, in an environment of only PATH and the case's variables, and expects:
#   - a bad value: exit 2, nothing on stdout, exactly one line on stderr naming the variable,
#     the marker file its value would `touch` not created, and nothing written;
#   - good values (leading zeros too, which are decimal, not octal): past the checks, to the
#     executable check (MULTIGOAL=/nonexistent, exit 3), or through a stand-in MULTIGOAL that
#     records the --shard and --jobs it is given.
# Prints one line per case and `N passed, M failed` last; exits 1 on any failure. Its files live
# in one temporary directory, removed on exit.
#
#   sbatch_env_test.sh REPOSITORY   (ctest: ctest -R cluster_sbatch_env)
set -euo pipefail
test_name=cluster_sbatch_env

[ $# -eq 1 ] || { echo "usage: $0 REPOSITORY" >&2; exit 2; }
sbatch="$(realpath -- "$1")/scripts/sweep.sbatch"
[ -f "$sbatch" ] || { echo "$test_name: $sbatch: missing" >&2; exit 2; }

tmp="$(mktemp -d "${TMPDIR:-/tmp}/multigoal-sbatch-env.XXXXXX")"
trap 'rm -rf -- "$tmp"' EXIT
work="$tmp/work"      # the script's working directory and OUT's parent: must stay empty
marker="$tmp/marker"  # what a hostile value would create
mkdir "$work"
m="$(printf '%q' "$marker")"  # the marker's path as a word inside the hostile values
touch_m="\$(touch $m)"        # a command substitution that creates the marker

passed=0
failed=0

# check DESCRIPTION RC WORD VAR=VALUE...: sweep.sbatch, with only PATH and VAR=VALUE... in its
# environment, exits RC with one line on stderr that holds WORD; for RC 2 or 3 nothing on
# stdout. Neither the marker nor anything in the working directory may appear.
check() {
  local what="$1" want_rc="$2" word="$3" rc=0 out err problems=()
  shift 3
  rm -f -- "$marker" "$tmp/args"
  (cd "$work" && env -i PATH="$PATH" "$@" timeout 20 bash "$sbatch" >"$tmp/stdout" 2>"$tmp/stderr") ||
    rc=$?
  out="$(cat "$tmp/stdout")"
  err="$(cat "$tmp/stderr")"
  [ "$rc" -eq "$want_rc" ] || problems+=("exit $rc, expected $want_rc")
  if [ "$want_rc" -ne 0 ]; then
    [ "$(wc -l <"$tmp/stderr")" -eq 1 ] && [[ "$err" != *$'\n'* ]] ||
      problems+=("stderr is not one line")
    [[ "$err" == *"$word"* ]] || problems+=("stderr does not name $word")
    [ -z "$out" ] || problems+=("stdout not empty")
  fi
  [ ! -e "$marker" ] || problems+=("THE VALUE WAS EXECUTED: $marker was created")
  [ -z "$(ls -A "$work")" ] || problems+=("wrote into the working directory: $(ls -A "$work")")
  if [ ${#problems[@]} -eq 0 ]; then
    passed=$((passed + 1))
    printf '%s: ok: %s: exit %s: %s\n' "$test_name" "$what" "$rc" "$(s="${err:-$out}"; echo "${s//$tmp/\$TMP}")"
  else
    failed=$((failed + 1))
    printf '%s: FAIL: %s: %s\n' "$test_name" "$what" "$(IFS=';'; echo "${problems[*]}")"
    printf '%s:   stderr: %s\n' "$test_name" "$(sed -n '1,5p' "$tmp/stderr")"
  fi
}

id=SLURM_ARRAY_TASK_ID
min=SLURM_ARRAY_TASK_MIN
max=SLURM_ARRAY_TASK_MAX
n=SLURM_ARRAY_TASK_COUNT
nox=MULTIGOAL=/nonexistent  # a valid case stops at the executable check, exit 3
out=OUT="$work/out"

# ---- hostile values: each would run `touch MARKER` if bash arithmetic saw it ----------------
check "ID as an array subscript" 2 "$id=" \
  "$id=SLURM_ARRAY_TASK_MIN[$touch_m]" $min=0 $n=2 $nox "$out"
check "MIN as an array subscript" 2 "$min=" $id=1 "$min=a[$touch_m]" $n=2 $nox "$out"
check "MAX as an array subscript (no COUNT)" 2 "$max=" $id=1 $min=0 "$max=a[$touch_m]" $nox "$out"
# The same with a variable that is set: under set -u an unset one ('a' above) stops bash
# before it reaches the subscript, a set one does not.
check "MIN as a subscript of a set variable" 2 "$min=" $id=1 "$min=${id}[$touch_m]" $n=2 $nox "$out"
check "MAX as a subscript of a set variable (no COUNT)" 2 "$max=" \
  $id=1 $min=0 "$max=${id}[$touch_m]" $nox "$out"
check "COUNT as an array subscript" 2 "$n=" $id=0 $min=0 "$n=a[$touch_m]" $nox "$out"
check "SHARDS a command substitution" 2 "SHARDS=" $id=1 $min=0 $n=2 "SHARDS=$touch_m" $nox "$out"
check "JOBS with a command after ;" 2 "JOBS=" $id=1 $min=0 $n=2 "JOBS=2;touch $m" $nox "$out"
check "SLURM_CPUS_PER_TASK a command substitution (no JOBS)" 2 "SLURM_CPUS_PER_TASK=" \
  $id=1 $min=0 $n=2 "SLURM_CPUS_PER_TASK=$touch_m" $nox "$out"
check "BUDGET over two lines" 2 "BUDGET=" $id=1 $min=0 $n=2 "BUDGET=--time 10"$'\n'"$touch_m" \
  $nox "$out"

# ---- malformed numbers ----------------------------------------------------------------------
check "COUNT an expression" 2 "$n=" $id=1 $min=0 "$n=1+1" $nox "$out"
check "MAX with a leading space" 2 "$max=" $id=1 $min=0 "$max= 3" $nox "$out"
check "MIN negative" 2 "$min=" $id=0 "$min=-1" $n=2 $nox "$out"
check "ID of 10 digits" 2 "$id=" $id=1234567890 $min=0 $n=2 $nox "$out"
check "ID over two lines" 2 "$id=" "$id=1"$'\n'"2" $min=0 $n=2 $nox "$out"
check "SHARDS an expression" 2 "SHARDS=" $id=1 $min=0 $n=2 "SHARDS=1+1" $nox "$out"

# ---- numbers that do not make a shard -------------------------------------------------------
check "ID below MIN" 2 "$id=" $id=1 $min=2 $n=2 $nox "$out"
check "ID past the last shard" 2 "$id=" $id=2 $min=0 $n=2 $nox "$out"
check "COUNT 0" 2 "$n=" $id=0 $min=0 $n=0 $nox "$out"
check "MAX below MIN" 2 "$max=" $id=3 $min=3 $max=2 $nox "$out"
check "indices with a step (--array=0-12:4)" 2 "$n=" $id=0 $min=0 $max=12 $n=4 $nox "$out"
check "MIN unset" 2 "$min" $id=0 $n=1 $nox "$out"
check "neither COUNT nor MAX" 2 "$max" $id=0 $min=0 $nox "$out"
check "SHARDS not the array's size" 2 \
  "SHARDS=4 but the job array has 2 tasks (--array); make them equal" \
  $id=1 $min=0 $n=2 SHARDS=4 $nox "$out"

# ---- good values: past the checks -----------------------------------------------------------
check "valid (ID=1 MIN=0 COUNT=2)" 3 "/nonexistent: not an executable" $id=1 $min=0 $n=2 $nox "$out"
check "valid with leading zeros (ID=08 MIN=00 MAX=09 SHARDS=010)" 3 \
  "/nonexistent: not an executable" $id=08 $min=00 $max=09 SHARDS=010 $nox "$out"

# A stand-in multigoal that records its arguments: the shard and jobs reach it as decimal.
stand_in="$tmp/multigoal"
printf '#!/bin/sh\nprintf "%%s\\n" "$@" >%q\n' "$tmp/args" >"$stand_in"
chmod +x "$stand_in"
check "valid through a stand-in multigoal (ID=08 MIN=00 COUNT=09 JOBS=03)" 0 "" \
  $id=08 $min=00 $n=09 JOBS=03 MULTIGOAL="$stand_in" "$out"
got="$([ -f "$tmp/args" ] && tr '\n' ' ' <"$tmp/args")" || true
if [[ "$got" == *" --jobs 3 --shard 8/9 "* ]]; then
  passed=$((passed + 1))
  echo "$test_name: ok: the stand-in got --jobs 3 --shard 8/9"
else
  failed=$((failed + 1))
  echo "$test_name: FAIL: the stand-in got: ${got:-(nothing)}"
fi

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
