#!/usr/bin/env bash
# MagBench's one script: installs what is missing, builds, and runs the tests, the demo or the
# benchmarks.   ./run.sh test | demo | bench | build
set -euo pipefail
cd "$(dirname "$0")"

BUILD_DIR=${MAGBENCH_BUILD_DIR:-build}
PACKAGES=(
    cmake ninja-build g++ pkg-config
    qt6-base-dev qt6-serialport-dev qt6-charts-dev libqt6opengl6-dev libgl-dev libceres-dev libeigen3-dev libgeographiclib-dev
    libbenchmark-dev
    fonts-dejavu-core
    libqt6sql6-sqlite libqt6sql6-psql postgresql
    poppler-utils
)

say() { printf '==> %s\n' "$*" >&2; }

ensure_packages() {
    local missing=() p
    for p in "${PACKAGES[@]}"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
    done
    [ ${#missing[@]} -eq 0 ] && return 0
    say "installing ${missing[*]}"
    local sudo=()
    if [ "$(id -u)" -ne 0 ]; then
        if command -v sudo >/dev/null 2>&1; then
            sudo=(sudo)
        else
            say "missing packages (${missing[*]}) and neither root nor sudo: install them and run again"
            exit 1
        fi
    fi
    local log
    log=$(mktemp -t magbench-apt.XXXXXX)
    if ! { "${sudo[@]}" apt-get update -qq &&
        DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends \
            "${missing[@]}"; } >"$log" 2>&1; then
        tail -20 "$log" >&2
        say "installing packages failed (full log: $log)"
        exit 1
    fi
    say "installed (log: $log)"
}

build() {
    ensure_packages
    cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release -DMAGBENCH_BUILD_TESTS=ON >/dev/null
    cmake --build "$BUILD_DIR" --parallel
}

case "${1:-}" in
test)
    build
    ctest --test-dir "$BUILD_DIR" --output-on-failure --no-tests=error --parallel 2
    ;;
demo)
    build
    # The main job on the simulated magnetometer: with a display, the window; without one the
    # same job headless (guided collection over a pty, fit, gates, profile, summary), then the
    # paper's figures.
    if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && [ -z "${CI:-}" ]; then
        exec "$BUILD_DIR/bin/magbench" --simulate
    fi
    "$BUILD_DIR/bin/magbench-cli" demo --out "$BUILD_DIR/demo-profile.json"
    exec "$BUILD_DIR/bin/magbench-cli" paper
    ;;
bench)
    build
    for b in "$BUILD_DIR"/bin/bench_*; do
        case "$b" in
        */bench_link) "$b" --rate 1000 --seconds 60 ;;
        */bench_gui_latency) QT_QPA_PLATFORM=offscreen "$b" --rate 1000 --seconds 30 ;;
        */bench_cli_speed) "$b" --runs 5 ;;
        *) "$b" --benchmark_min_time=1 ;;
        esac
    done
    "$BUILD_DIR/bin/validate_uncertainty" --pairs 20 # the table of docs/uncertainty.md
    ;;
build)
    build
    ;;
*)
    echo "usage: ./run.sh test|demo|bench|build" >&2
    exit 2
    ;;
esac
