#!/bin/sh
# Fuzzes every reader of outside input for a bounded time (cargo-fuzz, libFuzzer).
#
#   tools/fuzz/run.sh [SECONDS] [TARGET...]
#
# SECONDS is the time for each target (default 30); TARGETs are pack, textmap, tiled and png
# (default all). The seed corpus is made from the repository's real inputs: the default pack
# and a one-level pack (`cargo tools pack --out ...`), the levels, the bench map and the test
# fixtures, and every PNG of the default art. What the fuzzer learns is kept in
# tools/fuzz/corpus/ (not committed); any input that crashes, hangs (over 10 s) or runs out
# of memory is written to tools/fuzz/regressions/TARGET/, which is committed and replayed by
# `cargo test` (tools/tests/fuzz_inputs.rs) once the reader is fixed.
#
# Needs cargo-fuzz (`cargo install cargo-fuzz`) and the nightly toolchain rust-toolchain.toml
# selects. Exits non-zero if any target found a crash.
set -eu

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
seconds=${1:-30}
[ $# -gt 0 ] && shift
targets=${*:-pack textmap tiled png}

seeds="$here/target/seeds"
rm -rf "$seeds"
mkdir -p "$seeds/pack" "$seeds/textmap" "$seeds/tiled" "$seeds/png"
assets="$root/tools/assets"
fixtures="$root/tools/tests/fixtures"
(cd "$root" && cargo tools pack --out "$seeds/pack/default.pak" >/dev/null)
(cd "$root" && cargo tools pack --out "$seeds/pack/level1.pak" "$assets/levels/level1.map" >/dev/null)
cp "$assets"/levels/*.map "$assets"/bench/bench.map "$fixtures"/*.map "$seeds/textmap/"
cp "$assets"/levels/*.tmj "$assets"/levels/*.tsj "$fixtures"/*.tmj "$seeds/tiled/"
for png in "$assets"/textures/*.png "$assets"/sprites/*.png "$fixtures"/*.png; do
    cp "$png" "$seeds/png/$(basename "$(dirname "$png")")-$(basename "$png")"
done

cd "$here"
cargo fuzz build -O
failed=""
for target in $targets; do
    mkdir -p "corpus/$target" "regressions/$target"
    echo "== fuzzing $target for $seconds s"
    if ! cargo fuzz run -O "$target" "corpus/$target" "$seeds/$target" -- \
        -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
        -artifact_prefix="regressions/$target/" -print_final_stats=1; then
        failed="$failed $target"
    fi
done
if [ -n "$failed" ]; then
    echo "crashes found in:$failed (inputs in tools/fuzz/regressions/)" >&2
    exit 1
fi
echo "no crashes in: $targets"
