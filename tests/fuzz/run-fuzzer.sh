#!/bin/sh
# Builds the libFuzzer target with clang-14 and ASan/UBSan in its own build
# tree and runs it for a bounded time on a corpus seeded with every shipped
# and golden heuristic. Usage: run-fuzzer.sh SOURCE_DIR BUILD_DIR SECONDS
set -eu
src=$1
build=$2
seconds=$3
cmake -S "$src" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
    -DAILS_FUZZ=ON -DAILS_SANITIZE=ON -DAILS_BUILD_TESTS=OFF > "$build.configure.log"
cmake --build "$build" --target dsl_fuzzer > "$build.build.log"
corpus="$build/corpus"
mkdir -p "$corpus"
cp "$src"/heuristics/*.rh "$src"/tests/dsl/golden/*.rh "$corpus"/
# Leaks are findings only in the pipeline, not in LLVM's process-lifetime JIT.
ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    "$build/bin/dsl_fuzzer" -max_total_time="$seconds" -max_len=4096 -timeout=20 -rss_limit_mb=4096 \
    -print_final_stats=1 "$corpus"
