#!/usr/bin/env bash
# MagBench's one script: installs what is missing, builds, and runs the tests, the demo or the
# benchmarks, or makes the Debian package.
#   ./run.sh test | demo | bench | build | package | sanitize | fuzz [SECONDS]
#   test      the suite, then the same suite built with AddressSanitizer and UBSan, then each
#             fuzzer for 20 s (MAGBENCH_FUZZ_SECONDS) on its seed corpus: what CI runs
#   package   build/magbench_VERSION_ARCH.deb, checked by lintian, desktop-file-validate and
#             appstreamcli (packaging/README.md)
#   sanitize  only the sanitized suite;  fuzz [SECONDS]  only the fuzzers, each for SECONDS
set -euo pipefail
cd "$(dirname "$0")"

BUILD_DIR=${MAGBENCH_BUILD_DIR:-build}
SAN_DIR=${MAGBENCH_SANITIZE_DIR:-build-sanitize}
FUZZERS=(fuzz_decoders fuzz_receivers fuzz_csv fuzz_profile fuzz_sessions fuzz_writeback)
PACKAGES=(
    cmake ninja-build g++ pkg-config
    qt6-base-dev qt6-serialport-dev qt6-charts-dev libqt6opengl6-dev libgl-dev libceres-dev libeigen3-dev libgeographiclib-dev
    libbenchmark-dev
    fonts-dejavu-core
    libqt6sql6-sqlite libqt6sql6-psql postgresql
    poppler-utils
    clang libclang-rt-14-dev libfuzzer-14-dev
    qt6-tools-dev qt6-l10n-tools qt6-translations-l10n fonts-noto-cjk
    dpkg-dev fakeroot lintian desktop-file-utils appstream librsvg2-bin
    nodejs
)
# The MAVLink peer of the tests (tests/mavlink-peer) runs on Node; Debian's npm installs it, unless
# an npm is there already (NodeSource's nodejs carries its own and conflicts with Debian's npm).
command -v npm >/dev/null 2>&1 || PACKAGES+=(npm)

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

# node-mavlink for tst_mavlink_peer, as tests/mavlink-peer/package-lock.json pins it.
ensure_mavlink_peer() {
    local dir=tests/mavlink-peer log
    [ -d "$dir/node_modules" ] && [ ! "$dir/node_modules" -ot "$dir/package-lock.json" ] && return 0
    if ! command -v npm >/dev/null 2>&1; then
        say "npm is missing: install Debian's nodejs and npm packages (the MAVLink peer in $dir needs them) and run again"
        exit 1
    fi
    say "installing the MAVLink peer ($dir)"
    log=$(mktemp -t magbench-npm.XXXXXX)
    if ! npm ci --prefix "$dir" --no-audit --no-fund >"$log" 2>&1; then
        tail -20 "$log" >&2
        say "npm ci in $dir failed (full log: $log): the MAVLink peer is not installed"
        exit 1
    fi
}

build() {
    ensure_packages
    ensure_mavlink_peer
    cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release -DMAGBENCH_BUILD_TESTS=ON >/dev/null
    cmake --build "$BUILD_DIR" --parallel
}

# The Debian package from the Release build: only the two programs and the packaging files are
# built for it; then the three checkers, whose complaints fail the run (lintian's errors; its
# warnings are printed, and the accepted ones are listed in packaging/README.md).
package() {
    ensure_packages
    cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release -DMAGBENCH_BUILD_TESTS=ON >/dev/null
    cmake --build "$BUILD_DIR" --parallel --target magbench magbench-cli magbench_packaging_files
    rm -f "$BUILD_DIR"/magbench_*.deb
    cpack --config "$BUILD_DIR/CPackConfig.cmake" -B "$BUILD_DIR" >/dev/null
    local deb root
    deb=$(ls "$BUILD_DIR"/magbench_*.deb)
    say "$deb"
    say "lintian"
    lintian --fail-on error "$deb"
    root=$(mktemp -d -t magbench-pkg.XXXXXX)
    dpkg-deb -x "$deb" "$root"
    say "desktop-file-validate"
    desktop-file-validate "$root"/usr/share/applications/*.desktop
    say "appstreamcli validate --no-net"
    appstreamcli validate --no-net "$root"/usr/share/metainfo/*.metainfo.xml
    rm -rf "$root"
    say "install it: sudo apt install ./$deb"
}

# The whole suite with AddressSanitizer and UndefinedBehaviorSanitizer (clang, so that
# float-cast-overflow is checked too), every report fatal, in its own build folder; the fuzz
# harnesses are built there as well (the library's coverage instrumentation costs the tests
# little). Leak checking is off: Qt's and fontconfig's caches live until exit by design.
sanitized_build() {
    ensure_packages
    cmake -S . -B "$SAN_DIR" -G Ninja -DCMAKE_BUILD_TYPE= -DCMAKE_CXX_COMPILER=clang++ \
        -DCMAKE_C_COMPILER=clang \
        -DCMAKE_CXX_FLAGS="-O1 -g1 -fno-omit-frame-pointer -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all" \
        -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined,float-cast-overflow" \
        -DMAGBENCH_BUILD_TESTS=ON -DMAGBENCH_BUILD_BENCHMARKS=OFF -DMAGBENCH_FUZZ=ON \
        -DMAGBENCH_PACKAGE_TEST=OFF \
        -DMAGBENCH_TIMEOUT_SCALE=4 >/dev/null
    cmake --build "$SAN_DIR" --parallel
}

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0:abort_on_error=1:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

sanitized_suite() {
    sanitized_build
    say "the suite under AddressSanitizer and UBSan ($SAN_DIR)"
    ctest --test-dir "$SAN_DIR" --output-on-failure --no-tests=error --parallel 2
    # A report that a test survived (a child process's, say) still fails the run.
    if grep -nE "runtime error:|ERROR: AddressSanitizer|SUMMARY: (Address|UndefinedBehavior)Sanitizer" \
        "$SAN_DIR/Testing/Temporary/LastTest.log"; then
        say "sanitizer reports above"
        exit 1
    fi
}

# Each harness for $1 seconds, on a copy of its seed corpus (tests/fuzz/corpus/NAME): new inputs
# go to $SAN_DIR/fuzz-corpus/NAME, findings to $SAN_DIR/fuzz-findings/.
run_fuzzers() {
    local seconds=$1 f
    mkdir -p "$SAN_DIR/fuzz-findings"
    for f in "${FUZZERS[@]}"; do
        mkdir -p "$SAN_DIR/fuzz-corpus/$f"
        say "$f for $seconds s"
        "$SAN_DIR/bin/$f" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=4096 \
            -print_final_stats=1 -artifact_prefix="$SAN_DIR/fuzz-findings/$f-" \
            "$SAN_DIR/fuzz-corpus/$f" "tests/fuzz/corpus/${f#fuzz_}" 2>"$SAN_DIR/fuzz-$f.log" || {
            tail -40 "$SAN_DIR/fuzz-$f.log" >&2
            say "$f found a problem (log: $SAN_DIR/fuzz-$f.log)"
            exit 1
        }
        grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$SAN_DIR/fuzz-$f.log" >&2 || true
    done
}

case "${1:-}" in
test)
    build
    ctest --test-dir "$BUILD_DIR" --output-on-failure --no-tests=error --parallel 2
    sanitized_suite
    run_fuzzers "${MAGBENCH_FUZZ_SECONDS:-20}"
    ;;
sanitize)
    sanitized_suite
    ;;
fuzz)
    sanitized_build
    run_fuzzers "${2:-600}"
    ;;
demo)
    build
    # The main job on the simulated magnetometer: with a display, the window; without one the
    # same job headless (guided collection over a pty, fit, gates, profile, summary), then the
    # paper's figures.
    if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && [ -z "${CI:-}" ]; then
        exec "$BUILD_DIR/bin/magbench" --simulate
    fi
    # In the build folder, under the next free name: an earlier demo's profile is never replaced.
    (cd "$BUILD_DIR" && bin/magbench-cli demo)
    exec "$BUILD_DIR/bin/magbench-cli" paper
    ;;
bench)
    build
    for b in "$BUILD_DIR"/bin/bench_*; do
        case "$b" in
        */bench_link) "$b" --rate 1000 --seconds 60 ;;
        */bench_gui_latency) QT_QPA_PLATFORM=offscreen "$b" --rate 1000 --seconds 30 ;;
        */bench_soak) QT_QPA_PLATFORM=offscreen "$b" --hours 24 --rate 100000 ;; # ~20 min
        */bench_cli_speed) "$b" --runs 5 ;;
        *) "$b" --benchmark_min_time=1 ;;
        esac
    done
    "$BUILD_DIR/bin/validate_uncertainty" --pairs 20 # the table of docs/uncertainty.md
    ;;
build)
    build
    ;;
package)
    package
    ;;
*)
    echo "usage: ./run.sh test|demo|bench|build|package|sanitize|fuzz [SECONDS]" >&2
    exit 2
    ;;
esac
