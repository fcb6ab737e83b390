#!/usr/bin/env bash
# Soak runs (docs/reliability.md): a long job while the resident memory (VmRSS) of every process
# involved is sampled every SAMPLE seconds into OUT/rss.csv; prints RSS at start (first sample
# after WARMUP seconds) and at the end, and the growth.
#
# usage: scripts/soak.sh robot     MINUTES OUT [BUILD_DIR]
#          `arbib emulate` (paced at 38400 baud) and `arbib run --robot serial:` on it with the
#          Figure 2 network for MINUTES; the run's trace is kept in OUT/trace.csv.
#        scripts/soak.sh workbench MINUTES OUT [BUILD_DIR]
#          the workbench (offscreen) running an evolution (`--evolve`) of the paper's size with
#          one worker thread and GENERATIONS (1000) generations per run, stopped after MINUTES;
#          checkpoints land in OUT/evolution.
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:?robot or workbench}
minutes=${2:?minutes}
out=${3:?output directory}
build=${4:-build/release}
sample=${SAMPLE:-30}
warmup=${WARMUP:-60}
arbib=$build/app/arbib
workbench=$build/app/workbench/arbib-workbench
mkdir -p "$out"
seconds=$((minutes * 60))
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; }
trap cleanup EXIT

rss_kb() { awk '/^VmRSS:/ {print $2}' "/proc/$1/status" 2>/dev/null || echo 0; }

case $mode in
  robot)
    link=$(mktemp -u /tmp/arbib-soak-XXXXXX)
    "$arbib" emulate --world arena --link "$link" --baud-delay 38400 > "$out/emulate.log" 2>&1 &
    pids+=($!)
    for _ in $(seq 50); do [ -e "$link" ] && break; sleep 0.1; done
    "$arbib" run --robot "serial:$link" --network examples/networks/figure2.json \
      --seconds "$seconds" --trace "$out/trace.csv" > "$out/run.log" 2>&1 &
    pids+=($!)
    names=(emulate run)
    ;;
  workbench)
    # A job longer than the soak (GENERATIONS per run, default 1000), so it runs all along.
    "$arbib" evolve --print-config --generations "${GENERATIONS:-1000}" > "$out/config.json"
    QT_QPA_PLATFORM=offscreen "$workbench" --evolve "$out/config.json" \
      --out "$out/evolution" --threads 1 > "$out/workbench.log" 2>&1 &
    pids+=($!)
    names=(workbench)
    ;;
  *) echo "soak.sh: unknown mode '$mode' (robot or workbench)" >&2; exit 2 ;;
esac

echo "t_s,${names[*]// /,}" | tr ' ' ',' > "$out/rss.csv"
start=$(date +%s)
while :; do
  now=$(($(date +%s) - start))
  row="$now"
  alive=0
  for p in "${pids[@]}"; do
    kb=$(rss_kb "$p"); row="$row,$kb"
    [ "$kb" != 0 ] && alive=$((alive + 1))
  done
  echo "$row" >> "$out/rss.csv"
  [ "$alive" -eq "${#pids[@]}" ] || { echo "soak.sh: a process ended early (see $out/*.log)"; break; }
  # The last sample is taken before the run's own end (robot mode stops by itself at MINUTES).
  [ $((now + sample)) -ge "$seconds" ] && break
  sleep "$sample"
done
if [ "$mode" = robot ]; then
  wait "${pids[1]}" || echo "soak.sh: arbib run exited with $?"
  tail -n 2 "$out/run.log"
fi
awk -F, -v warm="$warmup" -v names="${names[*]}" '
  NR == 1 { next }
  { last = $0 }
  !first && $1 >= warm { first = $0 }
  END {
    n = split(names, nm, " "); split(first, a, ","); split(last, b, ",")
    printf "samples from t=%d s to t=%d s\n", a[1], b[1]
    for (i = 1; i <= n; ++i)
      printf "%-10s RSS start %.1f MB, end %.1f MB, growth %+.1f MB\n", nm[i], a[i+1] / 1024, b[i+1] / 1024, (b[i+1] - a[i+1]) / 1024
  }' "$out/rss.csv" | tee "$out/summary.txt"
