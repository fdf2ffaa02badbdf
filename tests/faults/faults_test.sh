#!/usr/bin/env bash
# Faults and load (issue 18): file-size limits (EFBIG, SIGXFSZ) and a full disk (ENOSPC) on every output of every
# subcommand, stale temporaries of killed runs, concurrent writers, killed batch workers, a batch killed with SIGKILL
# at random moments and resumed, two batches on one --out, and a load test whose summary must not depend on --jobs.
# Usage: faults_test.sh TRAJAN SOURCE_DIR. TRAJAN_LOAD_PROBLEMS sets the load test's size (default 300 in CI; the
# README's figures are from 10000), TRAJAN_KILL_MOMENTS the number of random SIGKILL moments (default 6).
set -uo pipefail
trajan=$1
source_dir=$2
load_problems=${TRAJAN_LOAD_PROBLEMS:-300}
kill_moments=${TRAJAN_KILL_MOMENTS:-6}
work=$(mktemp -d)
mounted=""
cleanup() {
  [[ -n $mounted ]] && umount "$mounted" 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT
passed=0
failed=0
check() {
  local name=$1
  shift
  if "$@"; then passed=$((passed + 1)); else echo "FAIL: $name"; failed=$((failed + 1)); fi
}
no_temporaries() { ! compgen -G "$1/.*.trajan-*" >/dev/null; }
RANDOM=1801  # the kill moments are random, but the same in every run

default="$source_dir/problems/default.yaml"
puma="$source_dir/data/robots/puma560.yaml"

# --- File-size limit on every output of every subcommand: exit non-zero naming the file, the previous version
# untouched, no temporary left. ulimit -f 1 allows 1 KiB; SIGXFSZ is ignored by trajan, so the write fails with EFBIG.
"$trajan" generate "$default" --output "$work/good.csv" --summary "$work/good_summary.csv" >/dev/null 2>&1
printf 'previous version\n' >"$work/previous"
simulate="$source_dir/problems/puma560_simulate.yaml"
"$trajan" generate "$simulate" --output "$work/puma.csv" >/dev/null 2>&1
"$trajan" simulate "$simulate" --trajectory "$work/puma.csv" --log "$work/sim_log.csv" >/dev/null 2>&1
"$trajan" generate "$source_dir/problems/so3_cubic_notes.yaml" --output "$work/poses.csv" >/dev/null 2>&1
cat >"$work/excite_robot.yaml" <<'YAML'
name: twolink
joints:
  - {a: 1, mass: 1, com: [-0.5, 0, 0], inertia: [0.02, 0.03, 0.04, 0, 0, 0], limits: {position: [-2, 2], velocity: 2, acceleration: 8}}
  - {a: 1, mass: 1, com: [-0.5, 0, 0], inertia: [0.02, 0.03, 0.04, 0, 0, 0], limits: {position: [-2, 2], velocity: 2, acceleration: 8}}
YAML
declare -a runs=(
  "generate $default --output @"
  "generate $default --summary @"
  "optimise $default --quiet --output @"
  "optimise $default --quiet --summary @"
  "simulate $simulate --trajectory $work/puma.csv --log @"
  "torques $work/puma.csv --robot $puma --output @"
  "identify --robot $puma --log $work/sim_log.csv --output @"
  "identify --robot $puma --log $work/sim_log.csv --report @"
  "identify --robot $puma --log $work/sim_log.csv --validate $work/sim_log.csv --predicted @"
  "ik $puma $work/poses.csv --output @"
  "excite --robot $work/excite_robot.yaml --output @ --max-evaluations 50"
)
efbig=0
for run in "${runs[@]}"; do
  target="$work/limited_$efbig.out"
  cp "$work/previous" "$target"
  # shellcheck disable=SC2086
  out=$( (ulimit -f 1; "$trajan" ${run//@/$target}) 2>&1)
  rc=$?
  efbig=$((efbig + 1))
  check "EFBIG: trajan ${run%% *} exits non-zero ($rc)" test "$rc" -ne 0
  check "EFBIG: trajan ${run%% *} names the file and the reason: $out" grep -q "limited_.*File too large" <<<"$out"
  check "EFBIG: trajan ${run%% *} leaves the previous version" cmp -s "$work/previous" "$target"
  check "EFBIG: trajan ${run%% *} leaves no temporary" no_temporaries "$work"
done
# Outputs that are folders: compare's report, trajectories and plots (all or nothing).
for run in "compare $default --profiles double-s,lfpb --no-plots --out @"; do
  target="$work/limited_dir_$efbig"
  # shellcheck disable=SC2086
  out=$( (ulimit -f 1; "$trajan" ${run//@/$target}) 2>&1)
  rc=$?
  efbig=$((efbig + 1))
  check "EFBIG: trajan ${run%% *} exits non-zero ($rc)" test "$rc" -ne 0
  check "EFBIG: trajan ${run%% *} names the file and the reason: $out" grep -q "limited_dir.*File too large" <<<"$out"
  check "EFBIG: trajan ${run%% *} writes no summary" bash -c "! find '$target' -name 'report.csv' -o -name 'summary.csv' | grep -q ."
  check "EFBIG: trajan ${run%% *} leaves no temporary" bash -c "! find '$target' -name '.*.trajan-*' | grep -q ."
done
# A batch: each problem that cannot write is an error row with its child's reason; the small summary still fits.
out=$( (ulimit -f 1; "$trajan" batch "$default" --out "$work/limited_batch") 2>&1)
rc=$?
efbig=$((efbig + 1))
check "EFBIG: trajan batch exits non-zero ($rc)" test "$rc" -ne 0
check "EFBIG: the batch's row names the file and the reason" grep -q ',error,1,.*trajectory.csv: File too large' "$work/limited_batch/summary.csv"
check "EFBIG: trajan batch leaves no temporary" bash -c "! find '$work/limited_batch' -name '.*.trajan-*' | grep -q ."
# A run killed by a signal it cannot handle (SIGKILL, a power cut) leaves its temporary; the next write of that target
# removes it (trajan's own pattern, a dead pid), and never takes it for a result.
printf 'half a file' >"$work/.stale.csv.trajan-999999-abcdef"      # a dead pid: trajan's own, stale
printf 'someone else' >"$work/.stale.csv.other-file"                # not trajan's pattern: never touched
sleep 300 &
alive=$!
printf 'in progress' >"$work/.stale.csv.trajan-$alive-ghijkl"         # a live process's: left alone
"$trajan" generate "$default" --output "$work/stale.csv" >/dev/null 2>&1
check "stale temporary of a dead process removed" test ! -e "$work/.stale.csv.trajan-999999-abcdef"
check "a live process's temporary kept" test -e "$work/.stale.csv.trajan-$alive-ghijkl"
check "a file of another pattern kept" test -e "$work/.stale.csv.other-file"
check "the result is the new file" cmp -s "$work/stale.csv" "$work/good.csv"
kill "$alive" 2>/dev/null
rm -f "$work/.stale.csv."*

# --- A full disk (ENOSPC) on every file output, where root may mount a small tmpfs: the previous versions are
# written first, then the rest of the file system is filled, so that no new file fits.
enospc="not tested (this machine refuses to mount a tmpfs)"
mkdir -p "$work/small"
if mount -t tmpfs -o size=256k tmpfs "$work/small" 2>/dev/null; then
  mounted="$work/small"
  for ((k = 0; k < ${#runs[@]}; k++)); do printf 'previous version\n' >"$work/small/full_$k.out"; done
  dd if=/dev/zero of="$work/small/filler" bs=1k 2>/dev/null
  for ((k = 0; k < ${#runs[@]}; k++)); do
    run=${runs[$k]}
    target="$work/small/full_$k.out"
    # shellcheck disable=SC2086
    out=$("$trajan" ${run//@/$target} 2>&1)
    rc=$?
    check "ENOSPC: trajan ${run%% *} exits non-zero ($rc)" test "$rc" -ne 0
    check "ENOSPC: trajan ${run%% *} names the file and the reason: $out" grep -q "full_$k.out.*No space left on device" <<<"$out"
    check "ENOSPC: trajan ${run%% *} leaves the previous version" grep -qx "previous version" "$target"
  done
  check "ENOSPC: no temporary left" no_temporaries "$work/small"
  umount "$work/small" && mounted=""
  enospc="injected on all ${#runs[@]} file outputs (a full 256 KiB tmpfs)"
fi

# --- Concurrent writers: two processes writing the same file leave one complete file of one of them.
"$trajan" generate "$default" --profile lfpb --output "$work/lfpb.csv" >/dev/null 2>&1
for round in 1 2 3 4 5; do
  "$trajan" generate "$default" --output "$work/shared.csv" >/dev/null 2>&1 &
  first=$!
  "$trajan" generate "$default" --profile lfpb --output "$work/shared.csv" >/dev/null 2>&1
  wait "$first"
  check "concurrent writers, round $round: one whole file of one writer" \
    bash -c "cmp -s '$work/shared.csv' '$work/good.csv' || cmp -s '$work/shared.csv' '$work/lfpb.csv'"
done
check "concurrent writers: no temporary left" no_temporaries "$work"

# --- Batches. A manifest of small problems of every kind, some failing (bad limits: exit 2; an optimisation).
mkdir -p "$work/load"
profiles=(double-s lfpb trapezoid cubic quintic double-s-stop linear-quintic bang-bang)
profile_of() { echo "${profiles[$(($1 % ${#profiles[@]}))]}"; }
make_problem() {  # index -> a problem file; every 7th is broken; the profiles that follow given times get them
  local i=$1 v=$((90 + i % 40)) a=$((200 + i % 150)) j=$((2000 + i % 900)) q=$((10 + i % 70)) t1="" t2=""
  [[ $((i % 7)) -eq 6 ]] && a=-$a
  case $(profile_of "$i") in lfpb | cubic | quintic | linear-quintic) t1=", t: 0" t2=", t: 1.5" t3=", t: 3" ;; *) t3="" ;; esac
  cat >"$work/load/p$i.yaml" <<YAML
name: load-$i
units: deg
limits: {velocity: [$v, $v, $v], acceleration: [$a, $a, $a], jerk: [$j, $j, $j]}
waypoints:
  - {q: [0, 0, 0]$t1}
  - {q: [$q, -$q, $((q / 2))]$t2}
  - {q: [$((q / 3)), $q, -$q]$t3}
YAML
}
manifest() {  # count -> manifest on stdout
  for ((i = 0; i < $1; i++)); do
    [[ -f $work/load/p$i.yaml ]] || make_problem "$i"
    if [[ $((i % 50)) -eq 25 ]]; then
      echo "load/p$i.yaml optimise --objective min-time"
    else
      echo "load/p$i.yaml generate --profile $(profile_of "$i")"
    fi
  done
}
manifest 40 >"$work/small.txt"
"$trajan" batch "$work/small.txt" --jobs 2 --out "$work/reference" >/dev/null 2>&1
check "reference batch written" test -s "$work/reference/summary.csv"

# A worker killed with SIGKILL is an error row naming the signal; the others go on.
sed -n 1,6p "$work/small.txt" >"$work/kill_worker.txt"
echo "load/p26.yaml optimise --objective min-time --solver nlopt" >>"$work/kill_worker.txt"
"$trajan" batch "$work/kill_worker.txt" --jobs 2 --out "$work/kill_worker" >/dev/null 2>&1 &
batch=$!
for _ in $(seq 200); do
  victim=$(pgrep -f "optimise .*p26.yaml --objective min-time --solver nlopt" | head -1)
  [[ -n $victim ]] && break
  sleep 0.05
done
[[ -n $victim ]] && kill -KILL "$victim"
wait "$batch"
check "killed worker: an error row naming SIGKILL" grep -q ',error,137,.*killed by SIGKILL (signal 9)' "$work/kill_worker/summary.csv"
check "killed worker: the other problems done" test "$(grep -c ',ok,' "$work/kill_worker/summary.csv")" -ge 5

# The batch itself killed with SIGKILL at random moments, then resumed: exactly the uninterrupted summary.
moments=""
for ((k = 0; k < kill_moments; k++)); do
  out="$work/killed_$k"
  delay=$(printf '0.%03d' $((RANDOM % 1000)))
  moments+="$delay "
  "$trajan" batch "$work/small.txt" --jobs 2 --out "$out" >/dev/null 2>&1 &
  batch=$!
  sleep "$delay"
  kill -KILL "$batch" 2>/dev/null
  wait "$batch" 2>/dev/null
  "$trajan" batch "$work/small.txt" --jobs 2 --out "$out" --resume >/dev/null 2>&1
  check "SIGKILL after ${delay} s, then --resume: the uninterrupted summary" \
    cmp -s "$work/reference/summary.csv" "$out/summary.csv"
  check "SIGKILL after ${delay} s: no temporary left behind after the resume" \
    bash -c "! find '$out' -name '.*.trajan-*' | grep -q ."
done

# Two batches on the same --out: the second refuses (the folder is locked), never interleaves.
"$trajan" batch "$work/small.txt" --jobs 1 --out "$work/locked" >/dev/null 2>&1 &
first=$!
for _ in $(seq 100); do [[ -e $work/locked/0000-p0/output.txt ]] && break; sleep 0.05; done  # running, lock held
out=$("$trajan" batch "$work/small.txt" --jobs 1 --out "$work/locked" 2>&1)
rc=$?
wait "$first"
check "second batch on one --out refused ($rc): $out" bash -c "[[ $rc -ne 0 && '$out' == *'another trajan batch is running'* ]]"
check "the first batch's summary intact" cmp -s "$work/reference/summary.csv" "$work/locked/summary.csv"

# Load: the summary is the same for --jobs 1, 2 and 8; memory stays bounded; figures for the README.
manifest "$load_problems" >"$work/load.txt"
figures=""
for jobs in 1 2 8; do
  out=$("$trajan" batch "$work/load.txt" --jobs "$jobs" --out "$work/load_$jobs" 2>"$work/progress_$jobs.txt")
  figures+="  --jobs $jobs: $(grep 'problems/s' <<<"$out" | sed 's/^batch: //')"$'\n'
  rss=$(sed -n 's/.*peak RSS \([0-9]*\) MB (batch).*/\1/p' <<<"$out")
  check "load, --jobs $jobs: batch peak RSS below 200 MB (${rss:-?} MB)" test "${rss:-999}" -lt 200
done
# Progress (stderr is not a terminal here): counts with an ETA while running, the final counts agreeing with the
# summary.
errors=$(grep -c ',error,' "$work/load_1/summary.csv")
check "load: the last progress line counts every problem and failure" \
  grep -qx "batch: $load_problems/$load_problems done, $errors failed in [0-9]* s" <(tail -1 "$work/progress_1.txt")
check "load: every progress line while running has an ETA" \
  bash -c "! sed '1d;\$d' '$work/progress_1.txt' | grep -v 'ETA [0-9]* s$' | grep -q ."
check "load: summaries identical for --jobs 1 and 2" cmp -s "$work/load_1/summary.csv" "$work/load_2/summary.csv"
check "load: summaries identical for --jobs 1 and 8" cmp -s "$work/load_1/summary.csv" "$work/load_8/summary.csv"
check "load: every problem has its row" test "$(($(wc -l <"$work/load_1/summary.csv") - 1))" -eq "$load_problems"
check "load: every broken problem is an error row naming its bad limit" \
  test "$(grep -c ',error,2,.*must be positive' "$work/load_1/summary.csv")" -eq "$((load_problems / 7))"
others=$(grep ',error,' "$work/load_1/summary.csv" | grep -vc 'must be positive')

echo "faults: $load_problems problems in the load test ($((load_problems / 7)) broken; $others other refusals, e.g. a blend that cannot fit its time)"
printf '%s' "$figures"
echo "faults: SIGKILL moments tried (s): $moments"
echo "faults: $efbig file-size faults injected; ENOSPC $enospc"
echo "faults: $passed passed, $failed failed"
[[ $failed -eq 0 ]]
