#!/usr/bin/env bash
# The default mission as processes over LCM, commanded only through the acoustic link:
#   starfish launch (the vehicle and its simulator)  <- vehicle network ->  starfish modem
#   <- mothership network ->  starfish operator start 1 (then watch, or abort)
# Usage: tools/fly-over-modem.sh [--starfish BIN] [--warp W] [--vehicle-url URL] [--mothership-url URL]
#                                [--abort-after SECONDS] [--timeout SECONDS] [--logs DIR]
# Both networks are recorded with lcm-logger under one stem, DIR/YYYYMMDD-HHMMSS-vehicle.lcm and
# -mothership.lcm (read both with `starfish log check DIR/YYYYMMDD-HHMMSS`); DIR also gets each
# process's output. Exit 0 when the mission ends as asked (completed, or surfaced after the
# abort) and both logs were written, 1 otherwise, and 1 as soon as the script check does not
# confirm the vehicle runs missions/default.xml.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
starfish=$here/build/starfish
warp=20
vehicle_url="udpm://239.255.76.67:7667?ttl=0"
mothership_url="udpm://239.255.76.67:7675?ttl=0"
abort_after=""
timeout=600
logs=$here/logs
while [ $# -gt 0 ]; do
  case $1 in
    --starfish) starfish=$2 ;;
    --warp) warp=$2 ;;
    --vehicle-url) vehicle_url=$2 ;;
    --mothership-url) mothership_url=$2 ;;
    --abort-after) abort_after=$2 ;;
    --timeout) timeout=$2 ;;
    --logs) logs=$2 ;;
    *) echo "fly-over-modem: unknown option $1" >&2; exit 2 ;;
  esac
  shift 2
done
mkdir -p "$logs"
# The Signalling_Officer's command window for this run's vehicle, unless the caller keeps one.
export STARFISH_STATE_DIR=${STARFISH_STATE_DIR:-$logs/state}
config=$here/vehicle/config/starfish-sim.xml
stem=$logs/$(date -u +%Y%m%d-%H%M%S)
pids=()
stop() { for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done; wait 2>/dev/null || true; pids=(); }
trap stop EXIT
"$starfish" -v launch --config "$config" --warp "$warp" --lcm-url "$vehicle_url" --log "$stem" 2>"$logs/launch.txt" >/dev/null &
pids+=($!)
"$starfish" -v modem --config "$config" --vehicle-url "$vehicle_url" --mothership-url "$mothership_url" --log "$stem" \
  >"$logs/modem.txt" 2>&1 &
pids+=($!)
echo "vehicle on $vehicle_url, mothership on $mothership_url, warp $warp; recording $stem-vehicle.lcm and $stem-mothership.lcm"
# The vehicle's configuration names missions/default.xml: its script report must match ours.
started=$("$starfish" operator start 1 --lcm-url "$mothership_url" --mission "$here/missions/default.xml" 2>&1)
echo "$started"
if ! grep -q "^script check: " <<<"$started"; then
  echo "fly-over-modem: the script check did not confirm the vehicle runs missions/default.xml" >&2
  exit 1
fi
until_modes=(--until completed --until surfaced --until emergency --until fault)
if [ -n "$abort_after" ]; then
  sleep "$abort_after"
  "$starfish" operator abort to_start --lcm-url "$mothership_url"
  until_modes=(--until surfaced --until emergency --until fault)
fi
"$starfish" operator watch "${until_modes[@]}" --duration "$timeout" --lcm-url "$mothership_url" >"$logs/status.txt"
final=$(grep -o '"vehicle_mode":"[a-z_]*"' "$logs/status.txt" | tail -1 | cut -d'"' -f4)
echo "the vehicle reports: $final (every frame heard: $logs/status.txt)"
stop  # launch and modem stop their loggers once their own processes have gone
for network in vehicle mothership; do
  [ -s "$stem-$network.lcm" ] || { echo "fly-over-modem: no recording $stem-$network.lcm (see $logs/launch.txt, $logs/modem.txt)" >&2; exit 1; }
done
if [ -n "$abort_after" ]; then [ "$final" = surfaced ]; else [ "$final" = completed ]; fi
