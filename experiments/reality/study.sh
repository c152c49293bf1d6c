#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The reality study of docs/reality.md: for each robot and robot profile, on
# loco-robotd's MuJoCo engine (calibration in real time, trials at 10x, reset requests, its
# tracker), the simulator-only gait on the robot, calibration and the
# prediction error of five gaits, the gait optimised on the calibrated
# simulator, and refinement from it. Every step is a loco verb; the JSON each
# prints is kept in OUT/ROBOT/PROFILE/ and reality_table.py turns them into
# the tables.
#
#   experiments/reality/study.sh [--loco DIR] [--out DIR] [--robots "snake5 cross"]
#                                [--profiles "none slippery ..."] [--port P] [--quick]
#                                [--fit-solver quickstep]
#
# --fit-solver: the ODE stepper of the calibration fit, and so of the
# calibrated physics (docs/reality.md: the lizard's replays on the exact
# stepper take over 15 s each, a fit of some 270 of them over an hour).
#
# --quick (a check of the script, not a measurement): 200 evaluations,
# quick probes, 4 refinement trials, 3 s gaits.
set -euo pipefail
cd "$(dirname "$0")/../.."

bin=build/release/bin
out=build/reality
robots="snake5 cross s-shape lizard"
profiles="none slippery noisy-sensors worn-snake5 heavy-snake5 tired-servos carpet"
quick=0
fit_solver=()
port=47310 # fixed, so that a refinement's record (it names the robot's URL) resumes
while (($#)); do
  case "$1" in
    --loco) bin=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --robots) robots=$2; shift 2 ;;
    --profiles) profiles=$2; shift 2 ;;
    --port) port=$2; shift 2 ;;
    --quick) quick=1; shift ;;
    --fit-solver) fit_solver=(--solver "$2"); shift 2 ;;
    *) echo "study.sh: unknown option $1" >&2; exit 2 ;;
  esac
done

evaluations=2000 other_evaluations=1000 trials=40 quick_flag=() seconds=()
if ((quick)); then
  evaluations=200 other_evaluations=100 trials=4 quick_flag=(--quick) seconds=(--seconds 3)
fi

profile_file() {
  case "$1" in
    none) echo "" ;;
    tired-servos|carpet) echo "robots/profiles/study/$1.json" ;;
    *) echo "robots/profiles/$1.json" ;;
  esac
}

# A profile with per-module lists fits only the robot it was written for.
profile_fits() {
  local file=$1 robot=$2
  [[ -z $file ]] && return 0
  ! grep -q '_scale' "$file" || [[ $(basename "$file") == *"-$robot.json" ]]
}

daemon_pid=""
stop_daemon() {
  if [[ -n $daemon_pid ]]; then
    kill "$daemon_pid" 2>/dev/null || true
    wait "$daemon_pid" 2>/dev/null || true
  fi
  daemon_pid=""
}
trap stop_daemon EXIT

# Starts loco-robotd for ROBOT with PROFILE, robot time SCALE times wall
# time; sets $url and $pose (its tracker).
start_daemon() {
  local robot=$1 file=$2 log=$3 scale=$4
  local args=(--robot "robots/$robot.grid" --engine mujoco --listen "tcp://127.0.0.1:$port" --no-key --allow-reset
              --tracker --time-scale "$scale" --quiet)
  [[ -n $file ]] && args+=(--profile "$file")
  coproc ROBOTD { exec "$bin/loco-robotd" "${args[@]}" 2> "$log"; }
  daemon_pid=$ROBOTD_PID
  local line
  read -r -t 20 line <&"${ROBOTD[0]}" || { echo "loco-robotd did not start (see $log)" >&2; exit 1; }
  # "listening URL pose URL": the tracker is on the link's port + 1.
  url=$(awk '{print $2}' <<< "$line")
  pose=$(awk '{print $4}' <<< "$line")
}

# The five gaits whose predictions calibration is judged by, per robot and
# independent of the profile: the simulator-only gait (the default method,
# the full budget), the shipped reference gait, and three more methods/seeds.
simulator_gaits() {
  local robot=$1 dir=$2
  mkdir -p "$dir"
  [[ -f $dir/g1.json ]] || "$bin/loco" optimize "robots/$robot.grid" --evaluations "$evaluations" --seed 1 --out "$dir/g1.json" > "$dir/g1.log"
  [[ -f $dir/g2.json ]] || cp "tests/data/reference-gaits/$robot.json" "$dir/g2.json"
  [[ -f $dir/g3.json ]] || "$bin/loco" optimize "robots/$robot.grid" --method pso --evaluations "$other_evaluations" --seed 2 --out "$dir/g3.json" > "$dir/g3.log"
  [[ -f $dir/g4.json ]] || "$bin/loco" optimize "robots/$robot.grid" --method ga --evaluations "$other_evaluations" --seed 3 --out "$dir/g4.json" > "$dir/g4.log"
  [[ -f $dir/g5.json ]] || "$bin/loco" optimize "robots/$robot.grid" --evaluations "$other_evaluations" --seed 4 --out "$dir/g5.json" > "$dir/g5.log"
}

# step OUT COMMAND...: runs COMMAND into OUT unless OUT is already there;
# a failed command leaves no OUT behind.
step() {
  local out=$1
  shift
  [[ -s $out ]] && return 0
  if ! "$@" > "$out.part"; then
    rm -f "$out.part"
    return 1
  fi
  mv "$out.part" "$out"
}

trial() { "$bin/loco" trial "$@" --to "$url" --pose-from "$pose" --reset "${seconds[@]}" --json; }

for robot in $robots; do
  gaits="$out/$robot/gaits"
  simulator_gaits "$robot" "$gaits"
  for profile in $profiles; do
    file=$(profile_file "$profile")
    profile_fits "$file" "$robot" || continue
    dir="$out/$robot/$profile"
    [[ -f $dir/done ]] && continue
    mkdir -p "$dir"
    echo "== $robot on MuJoCo, profile $profile"
    # Calibration streams its probes as setpoints at the wall clock's stream
    # period: a robot running faster than real time would starve between
    # them, so it runs at 1x; the trials at 10x.
    if [[ ! -s $dir/calibration.json && -s $dir/recording.json ]]; then
      # A fit stopped half-way: fit its recording again, without the robot.
      step "$dir/calibration.json" "$bin/loco" calibrate --from-recording "$dir/recording.json" --robot "robots/$robot.grid" \
        "${fit_solver[@]}" --out "$dir/cal.json" --json
    fi
    if [[ ! -s $dir/calibration.json ]]; then
      start_daemon "$robot" "$file" "$dir/robotd-calibration.log" 1
      step "$dir/calibration.json" "$bin/loco" calibrate --to "$url" --pose-from "$pose" --reset "${quick_flag[@]}" "${fit_solver[@]}" \
        --out "$dir/cal.json" --recording "$dir/recording.json" --json
      stop_daemon
    fi
    start_daemon "$robot" "$file" "$dir/robotd.log" 10
    # Each step keeps its output and is skipped when that is there, so a
    # study stopped half-way (or a trial the tracker refused) goes on.
    # 1. The simulator-only gait on the robot.
    step "$dir/sim-trial.json" trial "$gaits/g1.json"
    # 2. Calibration (above), then each of the five gaits predicted with the
    #    default and the calibrated physics (two trials, one per prediction).
    for g in 1 2 3 4 5; do
      step "$dir/g$g-default.json" trial "$gaits/g$g.json"
      step "$dir/g$g-calibrated.json" trial "$gaits/g$g.json" --sim-config "$dir/cal.json"
    done
    # 3. The gait optimised on the calibrated simulator, on the robot.
    [[ -s $dir/cal-gait.json ]] || "$bin/loco" optimize "robots/$robot.grid" --sim-config "$dir/cal.json" \
      --evaluations "$evaluations" --seed 1 --out "$dir/cal-gait.json" > "$dir/cal-gait.log"
    step "$dir/cal-trial.json" trial "$dir/cal-gait.json"
    # 4. Refinement on the robot from that gait (resumed from its record).
    resume=()
    [[ -s $dir/refine-record.jsonl ]] && resume=(--resume "$dir/refine-record.jsonl")
    step "$dir/refine.json" "$bin/loco" refine "$dir/cal-gait.json" --to "$url" --pose-from "$pose" --reset \
      --trials "$trials" "${seconds[@]}" --record "$dir/refine-record.jsonl" "${resume[@]}" --out "$dir/refined.json" --json
    stop_daemon
    touch "$dir/done"
  done
done
echo "study.sh: results in $out; tables: experiments/reality/reality_table.py $out"
