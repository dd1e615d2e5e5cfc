#!/usr/bin/env bash
# A long fuzz run of the readers: the proptest harnesses of tests/readers_fuzz.rs with
# PROPTEST_CASES (default 200000) cases each and a fresh random seed (FUZZ_SEED=N repeats
# a run). Inputs that fail are copied to tests/fuzz_corpus/, where tests/readers_fuzz.rs
# and tests/bad_input.rs replay them.
#
# With --libfuzzer SECONDS it then runs the coverage-guided cargo-fuzz targets of fuzz/
# for SECONDS each; that needs `cargo install cargo-fuzz` and a nightly toolchain.
set -euo pipefail
cd "$(dirname "$0")/.."

libfuzzer=0
if [ "${1:-}" = "--libfuzzer" ]; then
    libfuzzer=${2:?--libfuzzer takes a number of seconds}
fi

work=target/tmp/readers_fuzz
rm -rf "$work/failures" "$work"/*.hang
status=0
start=$(date +%s)
PROPTEST_CASES=${PROPTEST_CASES:-200000} FUZZ_SEED=${FUZZ_SEED:-random} \
    cargo test --release --test readers_fuzz -- --nocapture 2>&1 | tee "$work.log" || status=$?
echo "proptest harnesses: $(( $(date +%s) - start )) s, exit status $status"

keep() {
    mkdir -p tests/fuzz_corpus
    cp -v "$@" tests/fuzz_corpus/
}
if [ -d "$work/failures" ]; then
    keep "$work"/failures/*
fi
for h in "$work"/*.hang; do
    [ -e "$h" ] || continue
    r=$(basename "$h" .hang)
    ext=$r; [ "$r" = nbh ] && ext=txt
    cp -v "$h" "tests/fuzz_corpus/${r}_hang_$(date +%s).$ext"
done

if [ "$libfuzzer" != 0 ]; then
    for t in $(cd fuzz && cargo +nightly fuzz list); do
        mkdir -p "fuzz/corpus/$t"
        # Seeds: the bad-input corpus and the kept inputs of the same reader.
        ext=$t; [ "$t" = nbh ] && ext=txt
        cp tests/bad_input/*."$ext" "fuzz/corpus/$t/" 2>/dev/null || true
        cp tests/fuzz_corpus/"$t"_* "fuzz/corpus/$t/" 2>/dev/null || true
        (cd fuzz && cargo +nightly fuzz run -O "$t" "corpus/$t" -- \
            -max_total_time="$libfuzzer" -rss_limit_mb=2048 -timeout=10) || status=1
        if [ -d "fuzz/artifacts/$t" ]; then
            for a in fuzz/artifacts/"$t"/*; do
                [ -e "$a" ] || continue
                cp -v "$a" "tests/fuzz_corpus/${t}_libfuzzer_$(basename "$a").$ext"
            done
        fi
    done
fi
exit "$status"
