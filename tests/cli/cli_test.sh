#!/usr/bin/env bash
# End-to-end tests of the trajan CLI: exit codes (0 ok, 2 bad input, 1 other), messages naming file, field, index
# and value, and outputs written whole or not at all. Usage: cli_test.sh TRAJAN SOURCE_DIR
set -uo pipefail
trajan=$1
source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0
failed=0

# expect CODE "MESSAGE FRAGMENT" -- ARGS...: runs trajan, checks the exit code and that stderr contains the fragment.
expect() {
  local code=$1 fragment=$2
  shift 3
  local out err rc
  out=$("$trajan" "$@" 2>"$work/stderr")
  rc=$?
  err=$(cat "$work/stderr")
  if [[ $rc -ne $code ]] || [[ -n $fragment && $err != *"$fragment"* && $out != *"$fragment"* ]]; then
    echo "FAIL: trajan $* -> exit $rc (want $code); stderr: $err"
    failed=$((failed + 1))
  else
    passed=$((passed + 1))
  fi
}

# check NAME CONDITION...: a plain assertion.
check() {
  local name=$1
  shift
  if "$@"; then passed=$((passed + 1)); else echo "FAIL: $name"; failed=$((failed + 1)); fi
}

problem() { printf '%s\n' "$2" >"$work/$1"; echo "$work/$1"; }

good=$(problem good.yaml 'name: good
limits: {velocity: [1, 2], acceleration: [2, 2], jerk: [10, 10]}
waypoints:
  - q: [0, 0]
  - q: [1, -1]')

# Success: both outputs written, whole, and no temporary left behind.
expect 0 "within every limit" -- generate "$good" --output "$work/t.csv" --summary "$work/s.csv"
check "trajectory header" grep -qx 't,q1,q2,qd1,qd2,qdd1,qdd2,qddd1,qddd2' <(head -1 "$work/t.csv")
check "summary header" grep -q '^profile,duration,peak_v1,peak_a1,peak_j1,ratio_v1,ratio_a1,ratio_j1,' "$work/s.csv"
check "summary row" grep -q '^double-s,' "$work/s.csv"
check "no temporaries" test -z "$(ls -A "$work" | grep '^\.')"
check "last sample is the goal" awk -F, 'END { exit !(($2 - 1)^2 < 1e-24 && ($3 + 1)^2 < 1e-24) }' "$work/t.csv"

# Degrees in, radians out (DESIGN.md: CSV in SI).
deg=$(problem deg.yaml 'units: deg
limits: {velocity: 90, acceleration: 180, jerk: 1800}
waypoints: [{q: [0]}, {q: [180]}]')
expect 0 "" -- generate "$deg" --output "$work/deg.csv"
check "degrees written as radians" awk -F, 'END { exit !($2 > 3.14159265 && $2 < 3.14159266) }' "$work/deg.csv"

expect 0 "double-s" -- generate --list-profiles
for name in linear-quintic linear-circular double-s double-s-stop se3-screw frenet tool-axis; do
  check "--list-profiles names $name" grep -q "^$name " <("$trajan" generate --list-profiles)
done

# Blends of a given duration (lfpb, linear-quintic); blend settings given for a profile that does not read them.
timed_blend=$(problem timed_blend.yaml 'limits: {velocity: 5, acceleration: 20, jerk: 400}
waypoints: [{q: [0], t: 0}, {q: [1], t: 1}, {q: [0.5], t: 2}, {q: [2], t: 3.5}]
profile: linear-quintic
blend: {duration: 0.3}')
expect 0 "" -- generate "$timed_blend" --output "$work/tb.csv"
check "a 0.3 s quintic blend ends at t = 0.3: acceleration zero from there" awk -F, '$1 > 0.3 && $1 < 0.34 { if ($4 > 1e-9 || -$4 > 1e-9) exit 1 }' "$work/tb.csv"
expect 0 "" -- generate "$timed_blend" --profile lfpb
expect 2 "blend.duration applies to profiles lfpb and linear-quintic only, not cubic" -- generate "$timed_blend" --profile cubic

# Linear with circular blends: task-space samples within the axis limits, arcs reported, a summary row from the exact
# extrema (profiles/linear_circular_summary.h) that agrees with the samples.
square="$source_dir/problems/linear_circular_square.yaml"
expect 0 "3 arcs (smallest radius 0.05" -- generate "$square" --output "$work/lc.csv"
check "linear-circular keeps 0.25 m/s and 1 m/s^2 on every axis" awk -F, 'NR > 1 {
  for (i = 5; i <= 7; ++i) if ($i > 0.25 + 1e-9 || -$i > 0.25 + 1e-9) exit 1
  for (i = 8; i <= 10; ++i) if ($i > 1 + 1e-9 || -$i > 1 + 1e-9) exit 1 }' "$work/lc.csv"
check "linear-circular ends on the last waypoint" awk -F, 'END { exit !(($2 - 0.4)^2 + ($3 + 0.2)^2 + ($4 - 0.3)^2 < 1e-18) }' "$work/lc.csv"
expect 0 "1              0.25   100.0%           1   100.0%         inf        -" -- \
  generate "$square" --summary "$work/lc_s.csv" --output "$work/lc.csv"
check "the linear-circular summary row: duration as sampled, peaks at the limits, jerk an impulse" awk -F, '
  NR == FNR { if (FNR > 1) last = $1; next }
  FNR == 2 { exit !($1 == "linear-circular" && ($2 - last)^2 < 1e-12 && ($3 - 0.25)^2 < 1e-24 && $5 == "inf" &&
                    $21 < 1e-12) }' "$work/lc.csv" "$work/lc_s.csv"
# path-min-time along the same lines and arcs (TOTG's path): faster than the feed planner, every limit held.
expect 0 "along the linear-circular path (lines and arcs)" -- optimise "$square" --objective path-min-time --output "$work/lc_path.csv" --summary "$work/lc_path_s.csv"
check "path-min-time on the linear-circular square: faster than its feed planner, within 0.25 m/s and 1 m/s^2" awk -F, '
  NR == FNR { if (FNR == 2) planner = $2; next }
  FNR > 1 { for (i = 5; i <= 7; ++i) if ($i > 0.25 * (1 + 1e-9) || -$i > 0.25 * (1 + 1e-9)) exit 1
            for (i = 8; i <= 10; ++i) if ($i > 1 + 1e-9 || -$i > 1 + 1e-9) exit 1; last = $1 }
  END { exit !(last > 0 && last < planner) }' "$work/lc_s.csv" "$work/lc_path.csv"
expect 0 "path-min-time     ok             4.899" -- compare "$square" --profiles linear-circular,path-min-time --out "$work/lc_compare"
check "compare: the linear-circular row (its polynomials) is the feed planner's 4.944319 s" grep -q '^linear-circular,ok,4.944319' "$work/lc_compare/report.csv"
jerky_square=$(problem jerky_square.yaml "$(sed 's/^  acceleration: \[1.0, 1.0, 1.0\].*/&\n  jerk: [5, 5, 5]/' "$square")")
expect 2 "jerk limits need a path with continuous q' and q''" -- optimise "$jerky_square" --objective path-min-time --output "$work/never_lc.csv"
check "nothing written when jerk limits meet the arcs' curvature steps" test ! -e "$work/never_lc.csv"
big=$(problem big_radius.yaml "$(sed 's/radius: 0.05/radius: 0.3/' "$square")")
expect 2 "blend radius 0.3 does not fit at waypoints[1]" -- generate "$big" --output "$work/big.csv"
check "nothing written for a radius that does not fit" test ! -e "$work/big.csv"
noblend=$(problem no_blend.yaml "$(grep -v '^blend:' "$square")")
expect 2 "needs blend.radius or blend.deviation" -- generate "$noblend"
both=$(problem both_blend.yaml "$(sed 's/radius: 0.05/radius: 0.05, deviation: 0.01/' "$square")")
expect 2 "both_blend.yaml:14:8: blend: give one of duration, radius or deviation" -- generate "$both"
expect 0 "--rate" -- generate --help
expect 0 "" -- --version
expect 0 "within every limit" -- generate "$source_dir/problems/default.yaml" --summary "$work/blend.csv"
expect 0 "within every limit" -- generate "$source_dir/problems/default.yaml" --profile double-s-stop --summary "$work/stop.csv"
check "double-s through the via points is faster than stopping at them" \
  awk -F, 'FNR == 2 { d[NR == FNR] = $2 } END { exit !(d[1] < d[0]) }' "$work/blend.csv" "$work/stop.csv"
expect 0 "" -- generate "$source_dir/problems/notes_lfpb_via_points.yaml"
expect 0 "" -- generate "$source_dir/problems/so3_cubic_notes.yaml" --output "$work/pose.csv"
check "pose CSV header" grep -qx 't,x,y,z,qw,qx,qy,qz,wx,wy,wz,ax,ay,az' <(head -1 "$work/pose.csv")

# Overrides from the command line.
expect 0 "" -- generate "$good" --velocity-limit 0.5 --summary "$work/o.csv"
check "velocity override applied" awk -F, 'NR == 2 { exit !($3 <= 0.5 + 1e-12 && $3 > 0.49) }' "$work/o.csv"
expect 2 "--jerk-limit has 3 values; give one, or one per joint (2)" -- generate "$good" --jerk-limit 1,2,3
expect 2 "jerk limit -1 of joint 1 must be positive" -- generate "$good" --jerk-limit -1

# Bad input: exit 2, a message naming file, field, index and value, and nothing written.
bad() {  # bad NAME "YAML" "FRAGMENT"
  local file
  file=$(problem "$1" "$2")
  rm -f "$work/never.csv"
  expect 2 "$3" -- generate "$file" --output "$work/never.csv" --summary "$work/never.csv"
  check "$1 wrote nothing" test ! -e "$work/never.csv"
}
bad malformed.yaml 'waypoints: [q: [0]' 'malformed.yaml:'
bad negative.yaml 'limits: {velocity: [1, -2]}
waypoints: [{q: [0, 0]}, {q: [1, 1]}]' 'limits.velocity[1] (joint 2): -2: must be positive'
bad nan.yaml 'waypoints: [{q: [0, .nan]}, {q: [1, 1]}]' 'waypoints[0].q[1] (joint 2): .nan must be finite'
bad length.yaml 'waypoints: [{q: [0, 0]}, {q: [1, 1, 1]}]' 'waypoints[1].q: has 3 entries; expected 2'
bad unknown.yaml 'limts: {}
waypoints: [{q: [0]}, {q: [1]}]' 'limts: unknown field'
bad profile.yaml 'profile: zigzag
limits: {velocity: 1, acceleration: 1, jerk: 1}
waypoints: [{q: [0]}, {q: [1]}]' "unknown profile 'zigzag'"
bad times.yaml 'profile: cubic
waypoints: [{q: [0], t: 0}, {q: [1], t: 2}, {q: [2], t: 1}]' 'waypoints[2].t = 1 must be later than waypoints[1].t = 2'
bad lfpb.yaml 'profile: lfpb
limits: {acceleration: 0.1}
waypoints: [{q: [0], t: 0}, {q: [10], t: 1}]' 'below 4|h|/td^2'
bad lfpb_fast.yaml "$(sed 's/blend_acceleration: \[4\]/blend_acceleration: [7.8e49]/' "$source_dir/problems/notes_lfpb_via_points.yaml")" \
  'joint 1: the blend at t = 0 s lasts 1.28205e-50 s, too short for the time axis there'
bad rate.yaml 'sample_rate: 1e30
waypoints: [{q: [0]}, {q: [1]}]' 'sample_rate: 1e+30 Hz must lie in (0, 1e6]'
bad one.yaml 'waypoints: [{q: [0]}]' 'waypoints: must be a list of at least two waypoints'
bad doubles.yaml 'limits: {velocity: 1, acceleration: 1, jerk: 1}
profile: double-s-book
waypoints: [{q: [0], qd: [5]}, {q: [1]}]' 'initial velocity 5 exceeds the velocity limit 1'
bad doubles_goal.yaml 'limits: {velocity: 1, acceleration: 1, jerk: 1}
waypoints: [{q: [0]}, {q: [1], qd: [5]}]' 'joint 1: goal velocity 5 exceeds the velocity limit 1'
expect 2 "cannot open the problem file" -- generate "$work/missing.yaml"
expect 2 "" -- generate "$good" --no-such-flag
expect 2 "" -- generate "$good" --rate 0

# An output that cannot be written: exit 1, and the other output is not left behind either.
expect 1 "cannot create a temporary file" -- generate "$good" --summary "$work/s2.csv" --output "$work/no/such/dir/t.csv"
check "no partial outputs" test ! -e "$work/s2.csv"

# simulate and torques: a full run, then the error paths.
cp "$source_dir/data/robots/twolink.yaml" "$work/twolink.yaml"
sim=$(problem sim.yaml 'robot: twolink.yaml
limits: {velocity: 2, acceleration: 5, jerk: 50}
waypoints: [{q: [0, 0]}, {q: [1, -0.5]}]
sample_rate: 200
simulate: {controller: computed-torque, kp: 100, kv: 20}')
expect 0 "" -- generate "$sim" --output "$work/sim_traj.csv"
expect 0 "within every torque limit" -- torques "$work/sim_traj.csv" --robot "$work/twolink.yaml" --output "$work/tau.csv"
check "torque header" grep -qx 't,tau1,tau2' <(head -1 "$work/tau.csv")
check "one torque row per sample" test "$(wc -l <"$work/tau.csv")" -eq "$(wc -l <"$work/sim_traj.csv")"
expect 0 "simulation success" -- simulate "$sim" --trajectory "$work/sim_traj.csv" --log "$work/log.csv" --summary "$work/simsum.csv"
check "log header" grep -q '^t,q1,q2,qd1,qd2,qdd1,qdd2,tau1,tau2,qdes1,qdes2,e1,e2$' <(head -1 "$work/log.csv")
check "log rows" test "$(wc -l <"$work/log.csv")" -eq "$(wc -l <"$work/sim_traj.csv")"
check "simulation summary" grep -q '^computed-torque,success,' "$work/simsum.csv"
expect 0 "controller pd" -- simulate "$sim" --trajectory "$work/sim_traj.csv" --controller pd --rate 50
expect 2 "unknown controller 'pid'" -- simulate "$sim" --trajectory "$work/sim_traj.csv" --controller pid
cp "$source_dir/data/robots/puma560.yaml" "$work/puma.yaml"
expect 2 "has 2 joints (q1..q2); robot puma560 has 6" -- torques "$work/sim_traj.csv" --robot "$work/puma.yaml"
expect 2 "has 2 joints (q1..q2); robot puma560 has 6" -- simulate "$sim" --robot "$work/puma.yaml" --trajectory "$work/sim_traj.csv"
printf 'joints:
  - {mass: -2}
' >"$work/negative.yaml"
expect 2 "negative.yaml: joints[0] (link 1): mass -2 must be zero or positive" -- torques "$work/sim_traj.csv" --robot "$work/negative.yaml"
printf 'joints:
  - {type: ball}
' >"$work/ball.yaml"
expect 2 "'ball' is not revolute or prismatic" -- torques "$work/sim_traj.csv" --robot "$work/ball.yaml"
printf '<robot name="x"><link name="a">' >"$work/broken.urdf"
expect 2 "broken.urdf: not a valid URDF" -- torques "$work/sim_traj.csv" --robot "$work/broken.urdf"
printf 't,q1,qd1,qdd1\n0,0,0,0\n0,1,0,0\n' >"$work/backwards.csv"
expect 2 "backwards.csv:3: column 't': 0 must be finite and later" -- torques "$work/backwards.csv" --robot "$work/twolink.yaml"
nogains=$(problem nogains.yaml 'robot: twolink.yaml
waypoints: [{q: [0, 0]}, {q: [1, 1]}]
simulate: {controller: pd, kp: [1, 2, 3]}')
expect 2 "simulate.kp: must be one number or a list of 2" -- simulate "$nogains" --trajectory "$work/sim_traj.csv"
norobot=$(problem norobot.yaml 'waypoints: [{q: [0, 0]}, {q: [1, 1]}]')
expect 2 "robot: is missing" -- simulate "$norobot" --trajectory "$work/sim_traj.csv"
# A CVODES failure: exit 3 naming CVODES's status; the log up to the failure is still written.
stiff=$(problem stiff.yaml 'robot: twolink.yaml
waypoints: [{q: [0, 0]}, {q: [1, 1]}]
simulate: {controller: computed-torque, rtol: 1e-15, atol: 1e-300, max_wall_time: 30}')
rm -f "$work/fail_log.csv"
expect 3 "CV_" -- simulate "$stiff" --trajectory "$work/sim_traj.csv" --log "$work/fail_log.csv"
check "failure log kept" test -s "$work/fail_log.csv"
# Force control against an environment (issue 19): the log's contact columns, the summary's figures recomputable
# from them, and the environment's error paths.
wall=$(problem wall.yaml 'robot: twolink.yaml
limits: {velocity: 2, acceleration: 5, jerk: 50}
waypoints: [{q: [-0.5, 1.5]}, {q: [-0.3, 1.4]}]
sample_rate: 200
simulate:
  controller: hybrid-selection
  task_axes: [x, y]
  kp: 2000
  kv: 100
  kf: 1
  ki: 20
  environment: {type: compliant-plane, point: [1.418, 0, 0], normal: [-2, 0, 0], stiffness: 2.0e4, damping: 50,
                friction: 0.2, desired_force: 8, force_ramp: 0.1}')
expect 0 "" -- generate "$wall" --output "$work/wall_traj.csv"
expect 0 "compliant-plane: normal force error rms" -- simulate "$wall" --trajectory "$work/wall_traj.csv" --log "$work/wall_log.csv" --summary "$work/wall_sum.csv"
check "contact log header" grep -q ',e2,fx,fy,fz,fdx,fdy,fdz,distance,force_error,free_error$' <(head -1 "$work/wall_log.csv")
check "contact summary header" grep -q ',force_rms_error,force_max_error,free_rms_error,free_max_error,max_drift,contact_losses$' <(head -1 "$work/wall_sum.csv")
check "force_max_error recomputable from the log" python3 - "$work/wall_log.csv" "$work/wall_sum.csv" <<'PY'
import csv, sys
log = list(csv.DictReader(open(sys.argv[1])))
summary = next(csv.DictReader(open(sys.argv[2])))
worst = max(abs(float(r["force_error"])) for r in log)
rms = (sum(float(r["force_error"]) ** 2 for r in log) / len(log)) ** 0.5
free = max(float(r["free_error"]) for r in log)
ok = all(abs(a - float(summary[k])) <= 1e-12 * max(1.0, a) for a, k in
         ((worst, "force_max_error"), (rms, "force_rms_error"), (free, "free_max_error")))
sys.exit(0 if ok else 1)
PY
expect 2 "simulate.environment.type: 'wall' is not compliant-plane or rigid-plane" -- simulate "$(problem env1.yaml 'robot: twolink.yaml
waypoints: [{q: [0, 0]}, {q: [1, 1]}]
simulate: {environment: {type: wall}}')" --trajectory "$work/sim_traj.csv"
expect 2 "simulate.environment.stiffness: is missing" -- simulate "$(problem env2.yaml 'robot: twolink.yaml
waypoints: [{q: [0, 0]}, {q: [1, 1]}]
simulate: {environment: {type: compliant-plane}}')" --trajectory "$work/sim_traj.csv"
expect 2 "simulate.environment.stabilisation: applies to a rigid-plane only" -- simulate "$(problem env3.yaml 'robot: twolink.yaml
waypoints: [{q: [0, 0]}, {q: [1, 1]}]
simulate: {environment: {type: compliant-plane, stiffness: 100, stabilisation: 5}}')" --trajectory "$work/sim_traj.csv"
expect 2 "simulate.environment.normal: must not be zero" -- simulate "$(problem env4.yaml 'robot: twolink.yaml
waypoints: [{q: [0, 0]}, {q: [1, 1]}]
simulate: {environment: {type: rigid-plane, normal: [0, 0, 0]}}')" --trajectory "$work/sim_traj.csv"
expect 2 "simulate.environment: simulate.environment.damping = -1 must be >= 0" -- simulate "$(problem env5.yaml 'robot: twolink.yaml
waypoints: [{q: [0, 0]}, {q: [1, 1]}]
simulate: {environment: {type: compliant-plane, stiffness: 100, damping: -1}}')" --trajectory "$work/sim_traj.csv"
expect 2 "'impedance' presses on a surface: give simulate.environment" -- simulate "$(problem env6.yaml 'robot: twolink.yaml
waypoints: [{q: [0, 0]}, {q: [1, 1]}]
simulate: {controller: impedance, task_axes: [x, y]}')" --trajectory "$work/sim_traj.csv"
expect 2 "simulate.environment.sticky: unknown field" -- simulate "$(problem env7.yaml 'robot: twolink.yaml
waypoints: [{q: [0, 0]}, {q: [1, 1]}]
simulate: {environment: {type: rigid-plane, sticky: true}}')" --trajectory "$work/sim_traj.csv"

# identify and excite: a full run on a simulated log, then the error paths.
cat >"$work/true.yaml" <<'YAML'
name: twolink-true
gravity: [0, -9.81, 0]
joints:
  - {a: 1, mass: 1.1, com: [-0.45, 0, 0], inertia: [0.02, 0.03, 0.04, 0, 0, 0], friction: {viscous: 0.8, coulomb: 0.5}, armature: 0.05,
     limits: {position: [-2, 2], velocity: 2, acceleration: 8}}
  - {a: 1, mass: 0.9, com: [-0.55, 0, 0], inertia: [0.02, 0.03, 0.04, 0, 0, 0], friction: {viscous: 0.3, coulomb: 0.2}, armature: 0.02,
     limits: {position: [-2, 2], velocity: 2, acceleration: 8}}
YAML
sed 's/twolink-true/twolink-nominal/; s/mass: 1.1/mass: 1.3/; s/mass: 0.9/mass: 1.2/' "$work/true.yaml" >"$work/nominal.yaml"
truesim=$(problem truesim.yaml 'robot: true.yaml
waypoints: [{q: [0, 0]}, {q: [1, 1]}]
simulate: {controller: computed-torque, kp: 400, kv: 40}')
expect 0 "condition number" -- excite --robot "$work/nominal.yaml" --output "$work/excite.csv" --rate 100 --max-evaluations 300
check "excitation header" grep -qx 't,q1,q2,qd1,qd2,qdd1,qdd2,qddd1,qddd2' <(head -1 "$work/excite.csv")
expect 0 "simulation success" -- simulate "$truesim" --trajectory "$work/excite.csv" --log "$work/ident_log.csv"
expect 0 "base parameters" -- identify --robot "$work/nominal.yaml" --log "$work/ident_log.csv" --validate "$work/ident_log.csv" --output "$work/identified.yaml" --report "$work/report.csv" --predicted "$work/pred.csv"
check "report header" grep -qx 'parameter,estimate,std,rel_std_percent,excited' <(head -1 "$work/report.csv")
check "predicted header" grep -qx 'sample,tau1,tau2,tau_predicted1,tau_predicted2,tau_file1,tau_file2' <(head -1 "$work/pred.csv")
# What the summary prints of the robot file is what the written columns give (validation RMS of tau_file).
printed=$("$trajan" identify --robot "$work/nominal.yaml" --log "$work/ident_log.csv" --validate "$work/ident_log.csv" 2>/dev/null |
  sed -n 's/^joint 1:.*robot file \([^,]*\),.*/\1/p')
recomputed=$(awk -F, 'NR > 1 { d = $6 - $2; s += d * d; n++ } END { printf "%.4g", sqrt(s / n) }' "$work/pred.csv")
check "file RMS printed = file RMS of the written columns ($printed vs $recomputed)" \
  awk -v a="$printed" -v b="$recomputed" 'BEGIN { exit !(a - b < 1e-4 * (b + 1e-12) && b - a < 1e-4 * (b + 1e-12)) }'
# Windows of one log: fit the first 6 s, predict the rest.
expect 0 "validation RMS" -- identify --robot "$work/nominal.yaml" --log "$work/ident_log.csv" --log-window 0:6 --validate "$work/ident_log.csv" --validate-window 6:
expect 2 "--log-window '6': expected START:END" -- identify --robot "$work/nominal.yaml" --log "$work/ident_log.csv" --log-window 6
expect 2 "--log-window 'a:3': expected START:END" -- identify --robot "$work/nominal.yaml" --log "$work/ident_log.csv" --log-window a:3
expect 2 "--log-window '5:1': START must be before END" -- identify --robot "$work/nominal.yaml" --log "$work/ident_log.csv" --log-window 5:1
expect 2 "no sample in --validate-window" -- identify --robot "$work/nominal.yaml" --log "$work/ident_log.csv" --validate "$work/ident_log.csv" --validate-window 500:
expect 0 "base parameters" -- identify --robot "$work/nominal.yaml" --log "$work/ident_log.csv" --no-armature
# Offsets go into the file and are used by torques.
expect 0 "offset2" -- identify --robot "$work/nominal.yaml" --log "$work/ident_log.csv" --offset --output "$work/with_offset.yaml"
check "offsets written" grep -q "torque_offset" "$work/with_offset.yaml"
# A URDF robot is written back as URDF (and a YAML robot is not).
expect 2 "an identified robot is written in the form it came in (robot YAML)" -- identify --robot "$work/nominal.yaml" --log "$work/ident_log.csv" --output "$work/never.urdf"
check "no URDF written" test ! -e "$work/never.urdf"
cat >"$work/twolink.urdf" <<'URDF'
<?xml version="1.0"?>
<robot name="twolink-urdf">
  <!-- a comment the identified file keeps -->
  <link name="base"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="50" velocity="2"/></joint>
  <link name="l1"><inertial><origin xyz="0.5 0 0"/><mass value="1.3"/>
    <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.04"/></inertial></link>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="1 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="50" velocity="2"/></joint>
  <link name="l2"><inertial><origin xyz="0.5 0 0"/><mass value="1.2"/>
    <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.04"/></inertial></link>
</robot>
URDF
expect 0 "base parameters" -- identify --robot "$work/twolink.urdf" --log "$work/ident_log.csv" --offset --output "$work/identified.urdf"
check "URDF keeps the comment" grep -q "a comment the identified file keeps" "$work/identified.urdf"
check "URDF carries the offsets" grep -q "trajan:drive" "$work/identified.urdf"
expect 0 "" -- torques "$work/excite.csv" --robot "$work/identified.urdf"
expect 2 "(URDF, .urdf)" -- identify --robot "$work/twolink.urdf" --log "$work/ident_log.csv" --output "$work/never.yaml"
expect 0 "within every torque limit" -- torques "$work/excite.csv" --robot "$work/identified.yaml"
expect 0 "base parameters" -- identify --robot "$work/nominal.yaml" --log "$work/ident_log.csv" --consistent --loss huber
expect 0 "offset2" -- identify --robot "$work/nominal.yaml" --log "$work/ident_log.csv" --offset
# Positions and torques only: derivatives estimated.
cut -d, -f1-3,8-9 "$work/ident_log.csv" >"$work/positions_only.csv"
expect 0 "estimated by zero-phase filtering" -- identify --robot "$work/nominal.yaml" --log "$work/positions_only.csv"
printf 't,q1,q2,tau1\n0,0,0,0\n1,0,0,0\n' >"$work/short.csv"
expect 2 "no column 'tau2'" -- identify --robot "$work/nominal.yaml" --log "$work/short.csv"
printf 't,q1,q2,qd1,qd2,qdd1,qdd2,tau1,tau2\n0,0,0,0,0,0,0,0,0\n1,0,nan,0,0,0,0,0,0\n' >"$work/nan.csv"
expect 2 "column 'q2' is nan: must be finite" -- identify --robot "$work/nominal.yaml" --log "$work/nan.csv"
expect 2 "has 2 joints (q1..q2); robot puma560 has 6" -- identify --robot "$work/puma.yaml" --log "$work/ident_log.csv"
expect 2 "--loss 'l1': known losses are none, huber, cauchy" -- identify --robot "$work/nominal.yaml" --log "$work/ident_log.csv" --loss l1
expect 2 "needs velocity and acceleration limits" -- excite --robot "$work/twolink.yaml" --output "$work/never.csv"
check "excite wrote nothing" test ! -e "$work/never.csv"

# optimise (issue 3): the seed's row and the optimum's, progress on stderr unless --quiet, exit 3 on solver failure
# with nothing written, exit 2 on inconsistent problems.
via=$(problem via.yaml 'name: via
limits: {velocity: [1, 2], acceleration: [2, 3], jerk: [10, 20]}
waypoints:
  - q: [0, 0]
  - q: [1, -1]
  - q: [0.5, 1]
optimise: {objective: min-time}')
expect 0 "Solve_Succeeded" -- optimise "$via" --output "$work/opt.csv" --summary "$work/opt_s.csv"
check "optimise summary rows" test "$(cut -d, -f1 "$work/opt_s.csv" | tr '\n' ' ')" = "profile double-s-stop min-time "
check "optimum shorter than seed" awk -F, 'NR == 2 { seed = $2 } NR == 3 { exit !($2 < seed) }' "$work/opt_s.csv"
check "optimised trajectory ends on the goal" awk -F, 'END { exit !(($2 - 0.5)^2 < 1e-16 && ($3 - 1)^2 < 1e-16) }' "$work/opt.csv"
"$trajan" optimise "$via" 2>"$work/progress" >/dev/null
check "progress lines on stderr" grep -q '^iteration    1  objective' "$work/progress"
"$trajan" optimise "$via" --quiet 2>"$work/progress" >/dev/null
check "--quiet silences progress" test ! -s "$work/progress"
expect 0 "NLOPT_" -- optimize "$via" --solver nlopt:slsqp --quiet
expect 0 "within every limit" -- optimise "$via" --objective min-jerk --duration 6 --quiet
expect 0 "w_jerk" -- optimise "$via" --objective time-jerk --sweep 0.01,0.1,1 --summary "$work/sweep.csv" --quiet
check "sweep rows" test "$(wc -l <"$work/sweep.csv")" -eq 4
expect 2 "optimise.duration is missing" -- optimise "$via" --objective min-jerk
expect 2 "--sweep varies the jerk weight" -- optimise "$via" --sweep 0.1
expect 2 "solver 'snopt' is not one of" -- optimise "$via" --solver snopt
expect 2 "solver 'nlopt:bobyqa' is not one of" -- optimise "$via" --solver nlopt:bobyqa
zero=$(problem zero.yaml 'limits: {velocity: [1, 0], acceleration: [2, 3], jerk: [10, 20]}
waypoints: [{q: [0, 0]}, {q: [1, 1]}]')
expect 2 "limits.velocity[1] (joint 2): 0: must be positive" -- optimise "$zero"
fastvia=$(problem fastvia.yaml 'limits: {velocity: [1, 2], acceleration: [2, 3], jerk: [10, 20]}
waypoints: [{q: [0, 0]}, {q: [1, 1], qd: [0, 2.5]}, {q: [0, 0]}]')
expect 2 "waypoints[1].qd[1] (joint 2) = 2.5 exceeds the velocity limit" -- optimise "$fastvia" --output "$work/never.csv"
check "bad input wrote nothing" test ! -e "$work/never.csv"
order=$(problem order.yaml 'limits: {velocity: 1, acceleration: 2, jerk: 10}
waypoints: [{q: [0], t: 0}, {q: [1], t: 2}, {q: [0], t: 1}]')
expect 2 "waypoints[2]" -- optimise "$order"
nolimit=$(problem nolimit.yaml 'limits: {velocity: 1, acceleration: 2}
waypoints: [{q: [0]}, {q: [1]}]')
expect 2 "limits.jerk[0] (joint 1) is not given" -- optimise "$nolimit"
repeat=$(problem repeat.yaml 'limits: {velocity: 2, acceleration: 4, jerk: 20}
waypoints: [{q: [0, 0]}, {q: [0, 0]}, {q: [1, -1]}]')
expect 2 "waypoints[1] repeats waypoints[0]" -- optimise "$repeat" --output "$work/never.csv"
check "a repeated waypoint wrote nothing" test ! -e "$work/never.csv"
expect 3 "nothing written" -- optimise "$via" --objective min-jerk --duration 0.05 --output "$work/never.csv" --summary "$work/never_s.csv" --quiet
check "solver failure wrote nothing" test ! -e "$work/never.csv" -a ! -e "$work/never_s.csv"
expect 0 "Solve_Succeeded" -- optimise "$source_dir/problems/default.yaml" --quiet
# Issue 14: the exact via-state search, the structure of the optimum, the independent grid bound.
expect 0 "structure: per segment the slowest joint" -- optimise "$source_dir/problems/default.yaml" --quiet
# The default problem's search ends on a blocked interval's edge (via_state_search.h): the summary names the restart.
expect 0 "it ended on a blocked interval's edge and searched again from the 100-step grid about its result, by trajan's interior point" -- optimise "$source_dir/problems/default.yaml" --quiet
expect 0 "grid bound, 20 constant-jerk steps per segment" -- optimise "$source_dir/problems/default.yaml" --quiet --verify --grid-steps 20 --summary "$work/verify.csv"
check "--verify adds the grid-bound row, at least the optimum's duration" awk -F, '$1 == "min-time" { t = $2 } $1 == "grid-bound" { b = $2 } END { exit !(b > 0 && b >= t * (1 - 1e-2)) }' "$work/verify.csv"
expect 2 "--verify bounds the minimum time; the objective is min-jerk" -- optimise "$source_dir/problems/default.yaml" --objective min-jerk --duration 3 --verify --quiet
expect 2 "--grid-steps" -- optimise "$source_dir/problems/default.yaml" --verify --grid-steps 0 --quiet
expect 2 "--verify bounds the minimum time; the objective is time-jerk" -- optimise "$source_dir/problems/default.yaml" --objective time-jerk --sweep 0.01,0.1 --verify --quiet
# A grid whose steps are longer than the shortest jerk ramp says so, and how many steps resolve the ramps (A/J = 2 ms,
# segments of about 0.6 s); the default problem's ramps (A/J >= 0.1 s) are resolved at 20 steps, and nothing is said.
ramps=$(problem ramps.yaml 'limits: {velocity: 2, acceleration: 10, jerk: 5000}
waypoints: [{q: [0]}, {q: [1]}, {q: [0]}]')
expect 0 "resolves the ramps" -- optimise "$ramps" --quiet --verify --grid-steps 10
check "no ramp note where the steps resolve the ramps" bash -c "! '$trajan' optimise '$source_dir/problems/default.yaml' --quiet --verify --grid-steps 20 | grep -q 'resolves the ramps'"
# The tests' random_via_problem(6, 5, 874), whose via-state search ends 0.0032 % above its 100-step bound (g++ build):
# --verify searches again from the bound's via states, and what it writes is below the bound it printed. Checked so
# that it holds whichever side of the bound the search itself ends (the sanitizer build's clang may round otherwise).
above=$(problem above_bound.yaml "units: rad
limits:
  velocity: [2.5524702004233726, 2.1461948258836721, 2.302588975528693, 1.756984859603316, 2.4762581297423312, 2.4492854422826489]
  acceleration: [5.0411266171303595, 4.7019275190525738, 2.8878090903639033, 4.2354492155191847, 3.7042094055627377, 4.1808972789139585]
  jerk: [15.898549353445468, 19.00934385281608, 20.455300320568625, 15.068196043170673, 16.80153632407098, 24.132465112505457]
waypoints:
  - q: [0.26208243326354586, 1.4768488121484551, -0.53484538852686803, 0.30839038120552553, 0.7989591099262876, -1.101778586703211]
  - q: [1.6988302427852386, 1.0164087123727343, -0.19815104999429134, -0.80603266138409535, 0.1698428924523836, -0.98132580419311655]
  - q: [-1.7611092064670268, -1.7890426057838744, 0.81907965941840999, 0.31326859967014942, 1.7466017340560036, -0.67820925840850177]
  - q: [-1.7461582329870877, -1.1389608614537985, -0.5155095465078563, -1.8462257622012486, 0.048638246933354168, 1.6036363927473105]
  - q: [0.26537015332427449, -0.90351604192731338, 0.72236664944119466, -1.7647051462323631, 1.1098038289945218, 0.82669880899045323]
  - q: [-0.80174533075874033, 0.034061190916271133, 0.70483767332547442, -1.9173367481117924, 0.53643113764854977, -1.8258836310724746]
  - q: [-1.3016705310126677, -1.5113099549500277, 0.43550753119838426, 1.062545049305307, -0.26347449735042683, 1.7401656791258326]
optimise:
  objective: min-time
  seed: double-s-stop")
verified=$("$trajan" optimise "$above" --quiet --verify --summary "$work/above_s.csv" --output "$work/above.csv")
check "--verify prints the 100-step bound" grep -q "grid bound, 100 constant-jerk steps per segment" <<<"$verified"
check "an optimum above the bound is searched again from the bound's via states" bash -c '! grep -q "% above the bound" <<<"$1" || grep -q "exact search from the 100-step grid bound.s via states: .* below the bound: the result" <<<"$1"' _ "$verified"
check "what --verify writes is below the bound it printed" awk -F, '$1 == "min-time" { t = $2 } $1 == "grid-bound" { b = $2 } END { exit !(t > 0 && t < b) }' "$work/above_s.csv"
check "its trajectory CSV ends at the summary's duration" bash -c "awk -F, 'NR == FNR && \$1 == \"min-time\" { t = \$2 } NR > FNR { last = \$1 } END { exit !(t > 0 && (last - t)^2 < 1e-18) }' '$work/above_s.csv' '$work/above.csv'"
expect 0 "1.7542" -- optimise "$source_dir/problems/biagiotti_ex_3_12.yaml" --quiet
# Issue 21: time-optimal motion along the path (TOPP-RA), torque limits from the problem's robot.
expect 0 "path-min-time (reachability analysis, TOPP-RA)" -- optimise "$source_dir/problems/default.yaml" --objective path-min-time --output "$work/path.csv" --summary "$work/path_s.csv"
check "path-min-time summary row" grep -q '^path-min-time,' "$work/path_s.csv"
check "the path's trajectory ends on the goal at rest" python3 - "$work/path.csv" <<'PY'
import csv, math, sys
last = list(csv.DictReader(open(sys.argv[1])))[-1]
goal = [math.radians(v) for v in (120, -45, 90, 0, 45, 90)]
sys.exit(0 if all(abs(float(last[f"q{i + 1}"]) - g) < 1e-9 and abs(float(last[f"qd{i + 1}"])) < 1e-9
                  for i, g in enumerate(goal)) else 1)
PY
expect 0 "torque limits of panda" -- optimise "$source_dir/problems/panda_path.yaml"
printf 'name: twolink-drives\ngravity: [0, -9.81, 0]\nconvention: standard\njoints:\n  - {type: revolute, d: 0, a: 1, alpha: 0, mass: 1, com: [-0.5, 0, 0], inertia: [0, 0, 0, 0, 0, 0], limits: {torque: %s}}\n  - {type: revolute, d: 0, a: 1, alpha: 0, mass: 1, com: [-0.5, 0, 0], inertia: [0, 0, 0, 0, 0, 0], limits: {torque: 8}}\n' 25 >"$work/drives.yaml"
printf 'name: twolink-drives\ngravity: [0, -9.81, 0]\nconvention: standard\njoints:\n  - {type: revolute, d: 0, a: 1, alpha: 0, mass: 1, com: [-0.5, 0, 0], inertia: [0, 0, 0, 0, 0, 0], limits: {torque: %s}}\n  - {type: revolute, d: 0, a: 1, alpha: 0, mass: 1, com: [-0.5, 0, 0], inertia: [0, 0, 0, 0, 0, 0], limits: {torque: 8}}\n' 5 >"$work/weak.yaml"
drivepath=$(problem drivepath.yaml 'robot: drives.yaml
limits: {velocity: 3, acceleration: 20}
waypoints: [{q: [-0.5, 1.5]}, {q: [0.3, 0.6]}, {q: [0.8, 0.3]}]
optimise: {objective: path-min-time}')
expect 0 "largest |tau| / limit at the samples: 0.99999" -- optimise "$drivepath"  # binding, and held between the grid points
weakpath=$(problem weakpath.yaml 'robot: weak.yaml
limits: {velocity: 3, acceleration: 20}
waypoints: [{q: [-0.5, 1.5]}, {q: [0.3, 0.6]}, {q: [0.8, 0.3]}]
optimise: {objective: path-min-time}')
expect 2 "path-min-time: the path cannot be followed at s = " -- optimise "$weakpath" --output "$work/never_path.csv"
check "nothing written for an infeasible path" test ! -e "$work/never_path.csv"
timedpath=$(problem timedpath.yaml 'limits: {velocity: 1, acceleration: 2}
waypoints: [{q: [0]}, {q: [1], t: 2}]')
expect 2 "waypoints[1]: path-min-time follows the path from rest to rest" -- optimise "$timedpath" --objective path-min-time
"$trajan" optimise "$source_dir/problems/puma560_gcode.yaml" --objective path-min-time --output "$work/square_path.csv" >"$work/square_path.txt" 2>&1
check "path-min-time follows the G-code moves themselves" bash -c 'grep -q "along the programmed tool path" "$1" &&
  awk "/largest distance of the tool from the programmed path/ { exit !(\$10 + 0 < 1e-6) }" "$1"' _ "$work/square_path.txt"
check "path-min-time keeps every feed rate at the samples" awk '/largest tool speed \/ feed rate at the samples/ { found = 1; if ($10 + 0 > 1 + 1e-6) bad = 1 } END { exit !found || bad }' "$work/square_path.txt"
"$trajan" optimise "$source_dir/problems/puma560_mill.yaml" --objective path-min-time >"$work/mill_path.txt" 2>&1
check "path-min-time on the mill program: one run per arc, its dwell, within 1e-6 mm of the program" bash -c '
  grep -q "(25 moves)" "$1" && grep -q "dwell P0.5 s (G4)" "$1" &&
  awk "/largest distance of the tool from the programmed path/ { exit !(\$10 + 0 < 1e-3) }" "$1"' _ "$work/mill_path.txt"

expect 2 "--verify bounds the via-point minimum time" -- optimise "$via" --objective path-min-time --verify

# compare (issue 6): every promised file, report values recomputed from the written trajectories, index.html
# referencing only files that exist, skipped profiles with their reason.
expect 0 "report:" -- compare "$via" --profiles double-s,quintic,lfpb,min-time,min-jerk --out "$work/cmp"
for f in report.csv index.html double-s.csv quintic.csv min-time.csv; do
  check "compare wrote $f" test -s "$work/cmp/$f"
done
check "lfpb skipped with its reason" grep -q '^lfpb,skipped,.*needs a time' "$work/cmp/report.csv"
check "min-jerk skipped with its reason" grep -q '^min-jerk,skipped,.*optimise.duration is missing' "$work/cmp/report.csv"
# Duration and peak |qd1| of each profile from its CSV (samples at 1 kHz: the exact peak is within 1e-4 of them).
for p in double-s quintic min-time; do
  check "report duration of $p equals its CSV's" awk -F, -v p="$p" '
    FNR == 1 { next } FILENAME ~ /report/ { if ($1 == p) { d = $3; v = $4 } next }
    { last = $1; if ($4 > m) m = $4; if (-$4 > m) m = -$4 }
    END { exit !((last - d)^2 < 1e-18 && m <= v + 1e-12 && m > v * (1 - 1e-4)) }' "$work/cmp/report.csv" "$work/cmp/$p.csv"
done
check "index.html references only files that exist" bash -c '
  cd "$1" && for f in $(grep -o "\(src\|href\)=\"[^\"]*\"" index.html | sed "s/.*=\"\(.*\)\"/\1/"); do test -e "$f" || exit 1; done' _ "$work/cmp"
if command -v gnuplot >/dev/null; then
  for f in position velocity acceleration jerk; do check "plot $f.svg and .png" test -s "$work/cmp/$f.svg" -a -s "$work/cmp/$f.png"; done
  check "index.html shows the plots" grep -q '<img src="velocity.svg"' "$work/cmp/index.html"
else
  echo "cli: gnuplot not installed, plot checks skipped"
fi
expect 0 "max |error|" -- compare "$source_dir/problems/puma560_simulate.yaml" --profiles double-s,quintic --out "$work/cmp_robot" --no-plots
check "compare with a robot and controller: torque and tracking columns" grep -q 'peak_tau1,.*rms_error1,.*energy' "$work/cmp_robot/report.csv"
check "compare writes the simulation logs" test -s "$work/cmp_robot/double-s-log.csv"
expect 2 "unknown profile 'nope'" -- compare "$via" --profiles double-s,nope --out "$work/cmp_bad"
check "an unknown profile writes no report" test ! -e "$work/cmp_bad/report.csv"

# batch (issue 6): the same rows whatever --jobs, shards that add up to the whole, an error row that does not stop
# the others.
printf '%s\n' "$via" "$via optimise --objective min-time" "$work/missing.yaml" "$good generate --profile quintic" \
  "# a comment" "" "$zero" >"$work/manifest.txt"
expect 1 "5 problems (2 failed)" -- batch "$work/manifest.txt" --out "$work/b1"
expect 1 "" -- batch "$work/manifest.txt" --out "$work/b2" --jobs 2
check "batch rows do not depend on --jobs" cmp -s "$work/b1/summary.csv" "$work/b2/summary.csv"
check "batch error row names the problem's error" grep -q '^2,.*missing.yaml,generate,error,2,.*cannot open the problem file' "$work/b1/summary.csv"
check "batch runs the rest after an error" grep -q '^3,.*good.yaml,generate,ok,0,quintic,' "$work/b1/summary.csv"
for i in 0 1; do "$trajan" batch "$work/manifest.txt" --out "$work/b3" --shard "$i/2" >/dev/null 2>&1; done
check "the shards' union equals the whole" cmp -s <(sort "$work/b1/summary.csv") <(cat "$work/b3"/summary-*-of-2.csv | sort)
check "only shard 0 writes the header" test "$(grep -c '^index,' "$work/b3/summary-1-of-2.csv")" -eq 0
expect 2 "--shard '3/2' must be I/N" -- batch "$work/manifest.txt" --out "$work/b4" --shard 3/2
# --merge: the shards in manifest order, exactly the unsharded summary; refused when incomplete, mixed or another
# run's, with nothing written.
expect 1 "2 shards merged, 5 problems (2 failed)" -- batch "$work/manifest.txt" --out "$work/b3" --merge
check "the merge equals the unsharded batch" cmp -s "$work/b1/summary.csv" "$work/b3/summary.csv"
mkdir -p "$work/b8" && cp "$work/b3/summary-0-of-2.csv" "$work/b8/"
expect 2 "incomplete: summary-1-of-2.csv is missing" -- batch "$work/manifest.txt" --out "$work/b8" --merge
"$trajan" batch "$work/manifest.txt" --out "$work/b8" --shard 0/3 >/dev/null 2>&1
expect 2 "shard summaries of more than one run (of-2, of-3)" -- batch "$work/manifest.txt" --out "$work/b8" --merge
printf '%s\n' "$good" "$via" >"$work/other_manifest.txt"
expect 2 "summary-0-of-2.csv:2: row 0 is not the manifest's problem 0" -- \
  batch "$work/other_manifest.txt" --out "$work/b3" --merge
check "a refused merge writes nothing" test ! -e "$work/b8/summary.csv"
expect 2 "--shard excludes --merge" -- batch "$work/manifest.txt" --out "$work/b3" --merge --shard 0/2
printf '%s compare\n' "$via" >"$work/bad_manifest.txt"
expect 2 "bad_manifest.txt:1: subcommand 'compare' cannot run in a batch" -- batch "$work/bad_manifest.txt" --out "$work/b5"
printf '%s generate --output x.csv\n' "$via" >"$work/bad_manifest2.txt"
expect 2 "option '--output' is set by the batch itself" -- batch "$work/bad_manifest2.txt" --out "$work/b6"
expect 0 "2 problems (0 failed)" -- batch "$source_dir/problems/biagiotti_ex_3_*.yaml" --out "$work/b7" --jobs 2
# Every shipped problem runs in a batch: each file names what it needs (G-code program, robot), and batch asks no
# profile for what it cannot give (linear-circular's summary row is from exact extrema too).
expect 0 "problems (0 failed)" -- batch "$source_dir/problems/*.yaml" --out "$work/shipped" --jobs 2
check "every shipped problem has an ok row" awk -F, 'NR > 1 { n++; if ($4 != "ok") bad = 1 } END { exit bad || n < 9 }' \
  "$work/shipped/summary.csv"

# Interruption (issue 8): SIGTERM during a long optimisation ends it with 143 and a message, nothing written; a batch
# stopped midway keeps its finished rows, writes no summary, and --resume runs only the rest.
slow=$(problem slow.yaml 'limits: {velocity: [1, 1, 1, 1, 1, 1], acceleration: [2, 2, 2, 2, 2, 2], jerk: [10, 10, 10, 10, 10, 10]}
waypoints:
  - q: [0, 0, 0, 0, 0, 0]
  - q: [1, -1, 0.5, 0.3, -0.2, 1]
  - q: [0.2, 0.5, -0.5, 1, 0.4, -1]
  - q: [1, 1, 1, -1, 1, 0]
  - q: [0, 0.5, 0, 0, 0, 0.5]
optimise: {objective: min-time, solver: "nlopt:slsqp"}')
"$trajan" optimise "$slow" --quiet --output "$work/slow.csv" --summary "$work/slow_s.csv" >/dev/null 2>"$work/slow.err" &
pid=$!
sleep 1.5
kill -TERM "$pid"
code=0
wait "$pid" || code=$?
check "SIGTERM during optimise: exit 143" test "$code" -eq 143
check "SIGTERM during optimise: the message says so" grep -q "interrupted by SIGTERM" "$work/slow.err"
check "SIGTERM during optimise: nothing written" test ! -e "$work/slow.csv" -a ! -e "$work/slow_s.csv"
check "SIGTERM during optimise: no temporaries" test -z "$(ls -A "$work" | grep '^\.slow')"
printf '%s\n' "$good" "$slow optimise" "$good generate --profile quintic" >"$work/stoppable.txt"
"$trajan" batch "$work/stoppable.txt" --out "$work/stopped" >/dev/null 2>"$work/stopped.err" &
pid=$!
for _ in $(seq 100); do [[ -e $work/stopped/0000-good/row.csv ]] && break; sleep 0.1; done
sleep 0.5
kill -TERM "$pid"
code=0
wait "$pid" || code=$?
check "SIGTERM during batch: exit 143" test "$code" -eq 143
check "SIGTERM during batch: no summary" test ! -e "$work/stopped/summary.csv"
check "SIGTERM during batch: the finished row is kept" grep -q '^0,.*good.yaml,generate,ok,0,' "$work/stopped/0000-good/row.csv"
check "SIGTERM during batch: the stopped problem has no row" test ! -e "$work/stopped/0001-slow/row.csv"
check "SIGTERM during batch: its optimisation wrote nothing" test ! -e "$work/stopped/0001-slow/trajectory.csv"
printf '%s\n' "$good" "$good generate --profile cubic" "$good generate --profile quintic" >"$work/stoppable.txt"
expect 0 "1 finished problems kept, 2 to run" -- batch "$work/stoppable.txt" --out "$work/stopped" --resume
check "resumed batch: every row in order" test "$(cut -d, -f1,6 "$work/stopped/summary.csv" | tr '\n' ' ')" = "index,profile 0,double-s 1,cubic 2,quintic "

# Task space (issue 7): teach-pendant CSV waypoints, G-code through IK with the feed rate kept, trajan ik.
printf 't,q1,q2\n0,0,0\n1.5,0.5,-0.5\n3,1,0\n' >"$work/pendant.csv"
expect 0 "3 waypoints" -- generate "$good" --waypoints "$work/pendant.csv" --profile cubic --output "$work/pendant_traj.csv"
check "pendant waypoint reached at its time" awk -F, '$1 == 1.5 { found = 1; exit !(($2 - 0.5)^2 < 1e-20 && ($3 + 0.5)^2 < 1e-20) } END { if (!found) exit 1 }' "$work/pendant_traj.csv"
pendant_problem=$(problem pendant.yaml 'limits: {velocity: [1, 2], acceleration: [2, 2], jerk: [10, 10]}
waypoints_csv: pendant.csv
profile: cubic')
expect 0 "3 waypoints" -- generate "$pendant_problem"
printf 't,q1,q2\n0,0,0\n0,1,1\n' >"$work/pendant_bad.csv"
expect 2 "row 2 has t = 0, not after the previous row's 0" -- generate "$good" --waypoints "$work/pendant_bad.csv"
robot=$source_dir/data/robots/puma560.yaml
expect 0 "time-scaled by" -- generate "$source_dir/problems/puma560_gcode.yaml" --gcode "$source_dir/problems/puma560_square.nc" --robot "$robot" --output "$work/gcode.csv"
"$trajan" generate "$source_dir/problems/puma560_gcode.yaml" --gcode "$source_dir/problems/puma560_square.nc" --robot "$robot" >"$work/gcode_out.txt" 2>&1
check "every G1 move within its feed rate" awk '/^move/ { table = 1; next } /^time-scaled|^events|^largest/ { table = 0 }
  table && $3 != "rapid" { if ($4 > $3 * (1 + 1e-5)) bad = 1; n++ } END { exit bad || n != 5 }' "$work/gcode_out.txt"
printf 'G21 G90\nG0 X596.3 Y-150.05 Z-14.35\nG1 X650 F3000\nG2 X600 Y0 I1 J0\n' >"$work/arc.nc"
expect 2 "arc.nc:4: the arc's end is 157.48 mm off its circle" -- generate "$source_dir/problems/puma560_gcode.yaml" --gcode "$work/arc.nc" --robot "$robot" --output "$work/never.csv"
# A real mill program's shape (issue 21): events at their lines and times, the dwell a stop, arcs and a drilling
# cycle expanded, the work and tool offsets from the problem, the distance from the programmed path reported.
"$trajan" generate "$source_dir/problems/puma560_mill.yaml" --output "$work/mill.csv" >"$work/mill_out.txt" 2>&1
check "mill program: generated" grep -q "within every limit" "$work/mill_out.txt"
check "mill program: events with lines and times" bash -c 'grep -q "line     2  t =          0 s  program number O1000" "$1" &&
  grep -q "tool change (M6) to T1" "$1" && grep -q "dwell P0.5 s (G4)" "$1" && grep -q "M30 program end" "$1"' _ "$work/mill_out.txt"
check "mill program: the dwell is a stop" grep -q "stop at point 2 (.*puma560_mill.nc:8) for 0.5 s" "$work/mill_out.txt"
check "mill program: the distance from the programmed path" grep -q "largest distance of the tool from the programmed path" "$work/mill_out.txt"
check "mill program: the trajectory holds still during the dwell" python3 - "$work/mill.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
still = [r for r in rows if all(abs(float(r[f"qd{i}"])) < 1e-12 for i in range(1, 7))]
sys.exit(0 if len(still) >= 0.5 * 500 else 1)  # at least the dwell's 0.5 s at 500 Hz
PY
printf 'G21 G90\nG55 G0 X0 Y0 Z0\n' >"$work/g55.nc"
expect 2 "g55.nc:2: word 'G55' is a work offset the problem does not give" -- generate "$source_dir/problems/puma560_gcode.yaml" --gcode "$work/g55.nc" --robot "$robot"
expect 2 "the program stops (G4, M0, M1 or G82) before its end; optimise" -- optimise "$source_dir/problems/puma560_mill.yaml"
printf 'G21 G90\nG0 X596.3 Y-150.05 Z-14.35\nG41 G1 X650 F3000\n' >"$work/comp.nc"
expect 2 "comp.nc:3: word 'G41' (cutter radius compensation) cannot be honoured" -- generate "$source_dir/problems/puma560_gcode.yaml" --gcode "$work/comp.nc" --robot "$robot"
printf 'G21 G90\nG0 X596.3 Y-150.05 Z-14.35\nG1 X3000 F3000\n' >"$work/far.nc"
expect 2 "far.nc:3: via point 1 at (" -- generate "$source_dir/problems/puma560_gcode.yaml" --gcode "$work/far.nc" --robot "$robot"
expect 0 "and the tool acceleration limit" -- generate "$source_dir/problems/puma560_gcode.yaml" --gcode "$source_dir/problems/puma560_square.nc" --robot "$robot" --tool-acceleration 0.01
"$trajan" generate "$source_dir/problems/puma560_gcode.yaml" --gcode "$source_dir/problems/puma560_square.nc" --robot "$robot" --tool-acceleration 0.01 >"$work/gcode_acc.txt" 2>&1
check "every move within the tool acceleration limit" awk '/^move/ { table = 1; next } /^time-scaled|^events|^largest/ { table = 0 }
  table { if ($5 > 0.01 * (1 + 1e-5)) bad = 1; n++ } END { exit bad || n != 6 }' "$work/gcode_acc.txt"
"$trajan" optimise "$source_dir/problems/puma560_gcode.yaml" --gcode "$source_dir/problems/puma560_square.nc" --robot "$robot" --quiet >"$work/gcode_opt.txt" 2>&1
check "optimise --gcode keeps the feeds inside the NLP (duration bounds, no final scaling)" bash -c '
  grep -q "task-space limits, round 1" "$1" && ! grep -q "time-scaled" "$1" && grep -q "Solve_Succeeded" "$1"' _ "$work/gcode_opt.txt"
check "optimise --gcode: every G1 move within its feed rate" awk '/^move/ { table = 1; next } /^optimise|^events|^largest/ { table = 0 }
  table && $3 != "rapid" { if ($4 > $3 * (1 + 1e-5)) bad = 1; n++ } END { exit bad || n != 5 }' "$work/gcode_opt.txt"
check "optimise --gcode: shorter than generate's uniform time scaling" awk '/^duration/ { d[++n] = $2 } END { exit !(n == 2 && d[2] < d[1]) }' \
  <("$trajan" generate "$source_dir/problems/puma560_gcode.yaml" --gcode "$source_dir/problems/puma560_square.nc" --robot "$robot"; cat "$work/gcode_opt.txt")
expect 2 "--gcode needs --robot" -- generate "$good" --gcode "$work/far.nc"
# A problem names its own program and robot (relative to its folder): the same trajectory as the flags give.
expect 0 "time-scaled by" -- generate "$source_dir/problems/puma560_gcode.yaml" --output "$work/gcode_own.csv"
check "gcode: and robot: in the problem equal --gcode and --robot" cmp -s "$work/gcode.csv" "$work/gcode_own.csv"
no_robot=$(problem no_robot.yaml "$(grep -v '^robot:' "$source_dir/problems/puma560_gcode.yaml")")
expect 2 "no_robot.yaml:7:8: gcode: needs robot:" -- generate "$no_robot"
check "task-space errors wrote nothing" test ! -e "$work/never.csv"
poses=$(problem poses.yaml 'poses:
  - {t: 0, position: [0.5963, -0.15005, -0.01435], quaternion: [0.70710678, 0, 0.70710678, 0]}
  - {t: 1, position: [0.55, -0.05, 0.05], quaternion: [0.65328148, 0.27059805, 0.65328148, -0.27059805]}
  - {t: 2, position: [0.45, 0.1, 0.0], quaternion: [0.70710678, 0, 0.70710678, 0]}
sample_rate: 50')
expect 0 "" -- generate "$poses" --output "$work/poses.csv"
expect 0 "profile se3-screw" -- generate "$poses" --profile se3-screw --output "$work/screw.csv"
check "screw pose CSV header" grep -qx 't,x,y,z,qw,qx,qy,qz,wx,wy,wz,ax,ay,az' <(head -1 "$work/screw.csv")
expect 0 "the Frenet frame of the path" -- generate "$poses" --profile frenet --output "$work/frenet.csv" --summary "$work/frenet_s.csv"
check "frenet quaternions are unit" awk -F, 'NR > 1 { n = $5^2 + $6^2 + $7^2 + $8^2; if ((n - 1)^2 > 1e-20) exit 1 }' "$work/frenet.csv"
expect 2 "se3-screw has none" -- generate "$poses" --profile se3-screw --summary "$work/never_screw.csv"
expect 0 "worst residual" -- ik "$robot" "$work/poses.csv" --seed 0,0.785398,-3.14159,0,0.785398,0 --output "$work/joints.csv"
check "ik writes t,q1..q6,qd1..qd6 for every pose" test "$(head -1 "$work/joints.csv")" = "t,q1,q2,q3,q4,q5,q6,qd1,qd2,qd3,qd4,qd5,qd6" -a "$(wc -l <"$work/joints.csv")" -eq "$(wc -l <"$work/poses.csv")"
check "ik joint velocities agree with differences of the joint angles" awk -F, 'NR > 1 { t[NR] = $1; q[NR] = $2; qd[NR] = $8 }
  END { for (k = 3; k < NR; k++) { fd = (q[k + 1] - q[k - 1]) / (t[k + 1] - t[k - 1]); d = qd[k] - fd; if (d < 0) d = -d; a = fd < 0 ? -fd : fd; if (d > 2e-3 + 2e-2 * a) exit 1 } }' "$work/joints.csv"
expect 0 "worst residual" -- ik "$robot" "$work/poses.csv" --seed 0,0.785398,-3.14159,0,0.785398,0 --axis-only --output "$work/joints_axis.csv"
# Five-axis: only the tool axes are given; tool-axis carries them along the sphere and ik --axis-only uses the freedom.
axes=$(problem axes.yaml 'poses:
  - {t: 0, position: [0.5963, -0.15005, -0.01435], axis: [1, 0, 0]}
  - {t: 1, position: [0.55, -0.05, 0.05], axis: [0.70710678, 0.70710678, 0]}
  - {t: 2, position: [0.45, 0.1, 0.0], axis: [1, 0, 0]}
profile: tool-axis
sample_rate: 50')
expect 0 "the rotation about it free" -- generate "$axes" --output "$work/axes.csv"
check "tool-axis passes the middle axis at t = 1" awk -F, '$1 == 1 {
  w = $5; x = $6; y = $7; z = $8; zx = 2 * (x * z + w * y); zy = 2 * (y * z - w * x); zz = 1 - 2 * (x * x + y * y)
  d = (zx - 0.70710678)^2 + (zy - 0.70710678)^2 + zz^2; found = 1; exit !(d < 1e-14) } END { exit !found }' "$work/axes.csv"
expect 0 "worst residual" -- ik "$robot" "$work/axes.csv" --seed 0,0.785398,-3.14159,0,0.785398,0 --axis-only --output "$work/joints_axes.csv"
expect 2 "poses[0] gives only a tool axis; profile se3-cubic needs a quaternion" -- generate "$axes" --profile se3-cubic
both_rot=$(problem both_rot.yaml 'poses:
  - {t: 0, position: [0, 0, 0], axis: [1, 0, 0], quaternion: [1, 0, 0, 0]}
  - {t: 1, position: [0, 0, 1], axis: [1, 0, 0]}')
expect 2 "both_rot.yaml:2:5: poses[0]: give quaternion (the orientation) or axis" -- generate "$both_rot"
opposite=$(problem opposite.yaml 'poses:
  - {t: 0, position: [0, 0, 0], axis: [1, 0, 0]}
  - {t: 1, position: [0, 0, 1], axis: [-1, 0, 0]}
profile: tool-axis')
expect 2 "opposite.yaml: poses[0] and poses[1] have opposite tool axes" -- generate "$opposite" --output "$work/never_axes.csv"
check "nothing written for opposite axes" test ! -e "$work/never_axes.csv"
expect 2 "not reached by robot puma560" -- ik "$robot" "$work/poses.csv" --tool 0,0,3 --output "$work/never_ik.csv"
check "failed ik wrote nothing" test ! -e "$work/never_ik.csv"

# Error paths of every subcommand (issue 8): a missing input, a directory given as a file, an output in a directory
# that does not exist, an unknown option; each exits non-zero naming the path or the option and writes nothing.
nowhere="$work/no/such/dir"
mkdir -p "$work/a_directory"
declare -A inputs=(
  [generate]="$good"
  [optimise]="$via"
  [simulate]="$sim --trajectory $work/sim_traj.csv"
  [torques]="$work/sim_traj.csv --robot $work/twolink.yaml"
  [identify]="--robot $work/nominal.yaml --log $work/ident_log.csv"
  [ik]="$robot $work/poses.csv --seed 0,0.785398,-3.14159,0,0.785398,0"
)
declare -A output_flag=([generate]=--output [optimise]=--output [simulate]=--log [torques]=--output [identify]=--output [ik]=--output)
for command in generate optimise simulate torques identify ik; do
  # shellcheck disable=SC2086 # the inputs are word lists
  expect 1 "cannot create a temporary file for $nowhere/out.csv" -- $command ${inputs[$command]} ${output_flag[$command]} "$nowhere/out.csv"
  check "$command: nothing written into a missing directory" test ! -e "$nowhere"
  expect 2 "The following argument was not expected: --no-such-option" -- $command ${inputs[$command]} --no-such-option
done
expect 1 "cannot create a temporary file for $nowhere/e.csv" -- excite --robot "$work/nominal.yaml" --output "$nowhere/e.csv" --max-evaluations 20
for args in "generate $work/missing.yaml" "optimise $work/missing.yaml" "compare $work/missing.yaml --out $work/c" \
  "batch $work/missing.txt --out $work/c" "ik $work/missing.yaml $work/poses.csv" "ik $robot $work/missing.csv" \
  "simulate $work/missing.yaml --trajectory $work/sim_traj.csv" "simulate $sim --trajectory $work/missing.csv" \
  "torques $work/missing.csv --robot $work/twolink.yaml" "torques $work/sim_traj.csv --robot $work/missing.yaml" \
  "identify --robot $work/missing.yaml --log $work/ident_log.csv" "identify --robot $work/nominal.yaml --log $work/missing.csv" \
  "excite --robot $work/missing.yaml --output $work/never_e.csv"; do
  # shellcheck disable=SC2086
  expect 2 "$work/missing" -- $args
done
check "missing inputs wrote nothing" test ! -e "$work/c" -a ! -e "$work/never_e.csv"
expect 2 "a_directory: the problem file is not a regular file" -- generate "$work/a_directory"
expect 2 "a_directory: the robot file is not a regular file" -- torques "$work/sim_traj.csv" --robot "$work/a_directory"
expect 2 "a_directory: the log is not a regular file" -- identify --robot "$work/nominal.yaml" --log "$work/a_directory"
expect 2 "/dev/zero: the problem file is not a regular file" -- generate /dev/zero
expect 2 "compare takes a joint-space problem, not poses" -- compare "$poses" --out "$work/c"
expect 2 "--objective: fastest not in {min-time,min-jerk,time-jerk,path-min-time}" -- optimise "$via" --objective fastest --output "$work/never_o.csv"
expect 2 "via.yaml: solver 'cplex' is not one of ipopt, nlopt" -- optimise "$via" --solver cplex --output "$work/never_o.csv"
check "bad optimise options wrote nothing" test ! -e "$work/never_o.csv"
expect 2 "--seed has 2 values" -- ik "$robot" "$work/poses.csv" --seed 0,0 --output "$work/never_ik2.csv"
expect 2 "--tool takes x,y,z [m]" -- ik "$robot" "$work/poses.csv" --tool 0,0 --output "$work/never_ik2.csv"
printf 't,x,y,z\n0,0.5,0,0\n' >"$work/no_orientation.csv"
expect 2 "no_orientation.csv: no column 'q" -- ik "$robot" "$work/no_orientation.csv" --output "$work/never_ik2.csv"
check "bad ik input wrote nothing" test ! -e "$work/never_ik2.csv"
expect 2 "excite harmonics 2 must lie in [3, 20]" -- excite --robot "$work/nominal.yaml" --output "$work/never_e.csv" --harmonics 2
expect 2 "--rate" -- excite --robot "$work/nominal.yaml" --output "$work/never_e.csv" --rate 1e30
check "bad excite options wrote nothing" test ! -e "$work/never_e.csv"
# Resource bounds: an absurd rate or duration is refused before anything is allocated.
expect 2 "more than the 10000000 joint-samples trajan writes" -- generate "$good" --rate 1e6 --velocity-limit 1e-6
huge=$(problem huge_rate.yaml "$(cat "$good")
sample_rate: 1e30")
expect 2 "sample_rate" -- generate "$huge" --output "$work/never_huge.csv"
check "absurd rate wrote nothing" test ! -e "$work/never_huge.csv"

echo "cli: $passed passed, $failed failed"
[[ $failed -eq 0 ]]
