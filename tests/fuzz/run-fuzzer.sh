#!/bin/sh
# Builds the libFuzzer targets with clang-14 (ASan + UBSan unless FUZZ_SANITIZE=OFF) in their own
# build tree and runs each for SECONDS on its committed corpus (tests/fuzz/corpus/TARGET, read only),
# the units it found before (BUILD_DIR/corpus/TARGET, where new ones go) and fresh seeds, with the
# language's dictionary and any extra libFuzzer flags in FUZZ_FLAGS. A finding stops the run with
# libFuzzer's exit code; its input is saved in BUILD_DIR/artifacts/TARGET/. See tests/fuzz/README.md.
# Usage: run-fuzzer.sh SOURCE_DIR BUILD_DIR SECONDS [TARGET...]
#        (default targets: dsl_frontend_fuzzer dsl_differential_fuzzer)
set -eu
if [ $# -lt 3 ]; then
    echo "usage: $0 SOURCE_DIR BUILD_DIR SECONDS [TARGET...]" >&2
    exit 2
fi
src=$1
build=$2
seconds=$3
shift 3
targets=${*:-dsl_frontend_fuzzer dsl_differential_fuzzer}
sanitize=${FUZZ_SANITIZE:-ON}

cmake -S "$src" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
    -DAILS_FUZZ=ON -DAILS_SANITIZE="$sanitize" -DAILS_BUILD_TESTS=OFF > "$build.configure.log"
# shellcheck disable=SC2086 # one word per target
cmake --build "$build" --target dsl_fuzz_seeds $targets > "$build.build.log"

# Leaks are not findings: LLVM's JIT keeps process-lifetime allocations. A small quarantine
# keeps use-after-free detection for recent frees and about halves the time per input.
run() {
    binary=$build/bin/$1
    shift
    ASAN_OPTIONS=detect_leaks=0:quarantine_size_mb=16 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
        "$binary" "$@"
}

for target in $targets; do
    corpus="$build/corpus/$target"
    artifacts="$build/artifacts/$target"
    mkdir -p "$corpus" "$artifacts"
    # Every shipped and golden heuristic as it is now and 50 generated programs seed both
    # targets; the differential target's inputs start with a header of run settings
    # (DifferentialFuzzer.cpp): the source as text, states 1 and 0, omegas 32 and 66,
    # fuel 5,208, random seed 7, default parameters.
    seeds="$build/seeds/$target"
    rm -rf "$seeds" "$build/seeds/generated"
    mkdir -p "$seeds" "$build/seeds/generated"
    "$build/bin/dsl_fuzz_seeds" "$build/seeds/generated" 50
    for file in "$src"/heuristics/*.rh "$src"/tests/dsl/golden/*.rh "$build"/seeds/generated/*.rh; do
        name=$(basename "$file")
        if [ "$target" = dsl_differential_fuzzer ]; then
            { printf '\002\037\101\377\007\000'; cat "$file"; } > "$seeds/$name"
        else
            cp "$file" "$seeds/$name"
        fi
    done
    # Past findings first, each whole (fuzzing cuts corpus inputs to -max_len) and each
    # reported: the run stops after them if any still fails.
    failed=""
    for finding in "$src/tests/fuzz/corpus/$target"/finding-*; do
        [ -e "$finding" ] || continue
        echo "=== $target: past finding $(basename "$finding")"
        run "$target" "$finding" || failed="$failed $(basename "$finding")"
    done
    if [ -n "$failed" ]; then
        echo "=== $target: past findings that still fail:$failed" >&2
        exit 1
    fi
    echo "=== $target for $seconds s"
    # shellcheck disable=SC2086 # FUZZ_FLAGS is split into words on purpose
    run "$target" -max_total_time="$seconds" -max_len=4096 -timeout=20 -rss_limit_mb=4096 \
        -dict="$src/tests/fuzz/rh.dict" -artifact_prefix="$artifacts/" -print_final_stats=1 ${FUZZ_FLAGS:-} \
        "$corpus" "$src/tests/fuzz/corpus/$target" "$seeds"
done
