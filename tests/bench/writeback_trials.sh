#!/usr/bin/env bash
# Write-back against each simulated firmware, as a technician would run it: per model, TRIALS
# writes of a fresh device (each its own serve-sim, the echo cycle started at a phase spread over
# the cycle), with the default options and with --attempts 1 --listen-ms 0 (the phase then
# decides). Prints confirmations / trials, packets stored / writes and the time to the echo.
#
#   tests/bench/writeback_trials.sh [TRIALS] [LOOP_MS]      (default 10 trials, a 20 ms pass)
#
# Needs build/bin/magbench-cli (./run.sh build). Takes about TRIALS × 12 s.
set -euo pipefail
cd "$(dirname "$0")/../.."
cli=build/bin/magbench-cli
trials=${1:-10}
loop=${2:-20}
work=$(mktemp -d -t magbench-writeback.XXXXXX)
trap 'pkill -P $$ 2>/dev/null || true; rm -rf "$work"' EXIT

"$cli" simulate --trajectory tumble --samples 3000 --noise 20 --params random --seed 5 \
    --out "$work/s.csv" > /dev/null 2>&1
"$cli" calibrate "$work/s.csv" --sensor-id TRIAL --out "$work/p.json" --no-history > /dev/null

echo "| firmware | options | confirmed / trials | packets stored / writes | echo after send (s) |"
echo "|---|---|---:|---:|---|"
for model in nxp adafruit; do
    for options in "" "--attempts 1 --listen-ms 0"; do
        confirmed=0 stored=0 writes=0 times=()
        for ((i = 0; i < trials; ++i)); do
            phase=$(( (i * 37) % 101 ))
            "$cli" serve-sim --echo "$model" --loop-ms "$loop" --echo-phase "$phase" --rate 50 \
                --seconds 60 > "$work/port" 2> "$work/sim.err" &
            sim=$!
            for _ in $(seq 100); do [[ -s "$work/port" ]] && break; sleep 0.1; done
            sleep 0.2 # its signal handler in place before it can be stopped
            # shellcheck disable=SC2086
            if "$cli" write "$work/p.json" --port "$(head -1 "$work/port")" $options \
                > "$work/out" 2>&1; then
                confirmed=$((confirmed + 1))
                times+=("$(sed -n 's/.*calibration \([0-9.]*\) s after.*/\1/p' "$work/out")")
            else
                echo "$model $options, phase $phase: $(tail -1 "$work/out")" >&2
            fi
            writes=$((writes + $(grep -c "Writing the calibration" "$work/out" || true)))
            kill "$sim"; wait "$sim" 2> /dev/null || true
            n=$(sed -n 's/.*calibration packets stored: \([0-9]*\).*/\1/p' "$work/sim.err")
            stored=$((stored + ${n:-0}))
        done
        range=$(printf '%s\n' "${times[@]}" | sort -n | sed -n '1p;$p' | paste -sd ' ' |
            sed 's/ / – /')
        echo "| $model, ${loop} ms pass | ${options:-defaults} | $confirmed / $trials |" \
            "$stored / $writes | $range |"
    done
done
