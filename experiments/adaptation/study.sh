#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The adaptation study of docs/adaptation.md: per robot, a gait library
# (every single stuck-at-0 failure, the default method, 1,000 evaluations
# per scenario, seed 7); then on loco-robotd (the ODE emulator, --time-scale,
# reset requests, its tracker) every single stuck-at-0 failure struck at
# three gait times into a 30 s run of (a) the healthy gait kept, (b) the
# thesis's robust gait (loco optimize --failures all:1 --aggregate mean, the
# budget of one library gait) and the library's robust gait (as many
# candidates as all its gaits), (c) the library with switching; the scenario's own
# gait with the failure from the start; and healthy minutes for false
# alarms. Every step is a loco verb whose JSON is kept in OUT/ROBOT/, and
# adaptation_table.py turns them into the tables.
#
#   experiments/adaptation/study.sh [--loco DIR] [--out DIR] [--robots "snake3 lizard"]
#                                   [--onsets "4 7 10"] [--healthy-minutes M] [--port P]
#                                   [--time-scale F]
#                                   [--modes stuck=0] [--robust-evaluations N]
#                                   [--sequence "5:3:stuck=0+12:6:stuck=0"]... [--quick]
#
# --time-scale: robot time per wall time (default 10, as the tables of
# docs/adaptation.md were measured). A robot the machine cannot step that
# fast skips time, loco-robotd says so in OUT/ROBOT/robotd*.log and the
# study runs those trials again: the lizard lying flat needs
# --time-scale 2 here.
#
# --quick (a check of the script, not a measurement): 100 evaluations per
# scenario, one onset, one healthy minute.
set -euo pipefail
cd "$(dirname "$0")/../.."

bin=build/release/bin
out=build/adaptation
robots="snake3 snake4 snake5 cross s-shape lizard"
onsets="4 7 10"
minutes=10
port=47330
modes=stuck=0
evaluations=1000
sequences=() # failures one after the other: "5:3:stuck=0+12:6:stuck=0"
robust=() # the library's robust gait: as many candidates as all its gaits unless given
scale=10
seconds=30
after=20 # seconds measured after the onset
while (($#)); do
  case "$1" in
    --loco) bin=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --robots) robots=$2; shift 2 ;;
    --onsets) onsets=$2; shift 2 ;;
    --healthy-minutes) minutes=$2; shift 2 ;;
    --port) port=$2; shift 2 ;;
    --time-scale) scale=$2; shift 2 ;;
    --modes) modes=$2; shift 2 ;;
    --sequence) sequences+=("$2"); shift 2 ;;
    --robust-evaluations) robust=(--robust-evaluations "$2"); shift 2 ;;
    --quick) evaluations=100 onsets=4 minutes=1; shift ;;
    *) echo "study.sh: unknown option $1" >&2; exit 2 ;;
  esac
done

daemon_pid=""
stop_daemon() {
  if [[ -n $daemon_pid ]]; then
    kill "$daemon_pid" 2>/dev/null || true
    wait "$daemon_pid" 2>/dev/null || true
  fi
  daemon_pid=""
}
trap stop_daemon EXIT

# Starts loco-robotd for ROBOT with the failures FAIL_AT (--fail-at values,
# may be empty) and sets $url and $pose (its tracker).
start_daemon() {
  local robot=$1 log=$2
  shift 2
  local args=(--robot "robots/$robot.grid" --listen "tcp://127.0.0.1:$port" --no-key --allow-reset
              --tracker --time-scale "$scale" --quiet)
  for f in "$@"; do args+=(--fail-at "$f"); done
  # Appended: a warning that the machine dropped robot time must survive the next daemon.
  coproc ROBOTD { exec "$bin/loco-robotd" "${args[@]}" 2>> "$log"; }
  daemon_pid=$ROBOTD_PID
  local line
  read -r -t 20 line <&"${ROBOTD[0]}" || { echo "loco-robotd did not start (see $log)" >&2; exit 1; }
  url=$(awk '{print $2}' <<< "$line")
  pose=$(awk '{print $4}' <<< "$line")
}

# step OUT COMMAND...: runs COMMAND into OUT unless OUT is already there.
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

trial() { "$bin/loco" trial "$@" --to "$url" --pose-from "$pose" --reset --json; }

# How many times LOG says the robot dropped time (the machine fell behind).
dropped_count() {
  local n
  n=$(grep -c 'robot time dropped' "$1" 2>/dev/null) || true
  echo "${n:-0}"
}

# under_daemon LOG "OUTPUTS" FUNCTION FAIL_AT...: runs FUNCTION's trials on
# a daemon with these failures. A daemon that dropped robot time meanwhile
# measured a robot that skipped time: its OUTPUTS go and FUNCTION runs again
# on a new daemon (three attempts).
under_daemon() {
  local log=$1 outputs=$2 group=$3
  shift 3
  local attempt before
  for attempt in 1 2 3; do
    before=$(dropped_count "$log")
    start_daemon "$robot" "$log" "$@"
    local ok=1
    "$group" || ok=0
    stop_daemon
    ((ok && $(dropped_count "$log") == before)) && return 0
    echo "study.sh: $robot: a trial failed or the robot dropped time (the machine is too busy); those trials run again" >&2
    # shellcheck disable=SC2086 # a list of paths without blanks
    rm -f $outputs
  done
  echo "study.sh: $robot: three attempts failed: lower --time-scale, or see $log" >&2
  return 1
}

variant_gait() {
  case $1 in
    kept) echo "$dir/gaits/healthy.json" ;;
    thesis) echo "$dir/gaits/thesis-robust.json" ;;
    robust) echo "$dir/gaits/robust.json" ;;
    library) echo "$dir/library.json" ;;
  esac
}

# Each returns failure when a trial fails (they run where set -e does not apply).
healthy_group() { step "$dir/healthy-run.json" trial "$dir/library.json" --seconds "$((minutes * 60))" || return 1; }
own_group() { step "$dir/own-$k.json" trial "$dir/gaits/entry-$k.json" --seconds "$seconds" "${windows[@]}" || return 1; }
onset_group() {
  local variant
  for variant in kept thesis robust library; do
    step "$dir/$variant-$k-at-$t.json" trial "$(variant_gait $variant)" --seconds "$seconds" --window "$t:$((t + after))" \
      || return 1
  done
}
sequence_group() {
  local variant
  for variant in kept thesis robust library; do
    step "$dir/sequence-$n-$variant.json" trial "$(variant_gait $variant)" --seconds "$seconds" "${windows[@]}" || return 1
  done
}

# The library's gaits as gait files: healthy.json, robust.json, entry-K.json.
split_library() {
  python3 - "$1" "$2" <<'EOF'
import json, sys
library, into = sys.argv[1], sys.argv[2]
lib = json.load(open(library))
for k, e in enumerate(lib["entries"]):
    name = "healthy" if e["scenario"] == "" else "entry-%d" % k
    json.dump(e["gait"], open("%s/%s.json" % (into, name), "w"), indent=1)
json.dump(lib["robust"], open("%s/robust.json" % into, "w"), indent=1)
for k, e in enumerate(lib["entries"]):
    print(k, e["scenario"])
EOF
}

for robot in $robots; do
  dir="$out/$robot"
  mkdir -p "$dir/gaits"
  echo "== $robot"
  [[ -s $dir/library.json ]] || "$bin/loco" library "robots/$robot.grid" --failures single --modes "$modes" \
    --evaluations "$evaluations" "${robust[@]}" --seed 7 --out "$dir/library.json" --resume > "$dir/library.log"
  split_library "$dir/library.json" "$dir/gaits" > "$dir/gaits/index.txt"
  # The thesis's robust gait at one scenario gait's budget (the library's
  # own robust gait had as many candidates as all its entries together).
  [[ -s $dir/gaits/thesis-robust.json ]] || "$bin/loco" optimize "robots/$robot.grid" --failures all:1 --aggregate mean \
    --evaluations "$evaluations" --seed 7 --out "$dir/gaits/thesis-robust.json" > "$dir/thesis-robust.log"

  # Healthy minutes: the library on a healthy robot; a diagnosis or a switch is a false alarm.
  [[ -s $dir/healthy-run.json ]] || under_daemon "$dir/robotd-healthy.log" "$dir/healthy-run.json" healthy_group

  while read -r k scenario; do
    [[ -z $scenario ]] && continue
    # The scenario's own gait with the failure from the start, over the same windows.
    windows=()
    for t in $onsets; do windows+=(--window "$t:$((t + after))"); done
    [[ -s $dir/own-$k.json ]] || under_daemon "$dir/robotd.log" "$dir/own-$k.json" own_group "0:$scenario"
    for t in $onsets; do
      [[ -s $dir/library-$k-at-$t.json && -s $dir/thesis-$k-at-$t.json ]] && continue
      under_daemon "$dir/robotd.log" "$dir/kept-$k-at-$t.json $dir/thesis-$k-at-$t.json $dir/robust-$k-at-$t.json \
        $dir/library-$k-at-$t.json" onset_group "$t:$scenario"
    done
  done < "$dir/gaits/index.txt"

  # Failures one after the other (--sequence): each variant over the whole
  # run, measured from the first onset and between the onsets.
  for n in "${!sequences[@]}"; do
    IFS=+ read -r -a entries <<< "${sequences[$n]}"
    windows=()
    onset_times=()
    for e in "${entries[@]}"; do onset_times+=("${e%%:*}"); done
    for i in "${!onset_times[@]}"; do
      next=$seconds
      ((i + 1 < ${#onset_times[@]})) && next=${onset_times[$((i + 1))]}
      windows+=(--window "${onset_times[$i]}:$next")
    done
    windows+=(--window "${onset_times[0]}:$seconds")
    [[ -s $dir/sequence-$n-library.json ]] && continue
    echo "${sequences[$n]}" > "$dir/sequence-$n.txt"
    under_daemon "$dir/robotd.log" "$dir/sequence-$n-kept.json $dir/sequence-$n-thesis.json \
      $dir/sequence-$n-robust.json $dir/sequence-$n-library.json" sequence_group "${entries[@]}"
  done
done
echo "study.sh: results in $out; tables: experiments/adaptation/adaptation_table.py $out"
