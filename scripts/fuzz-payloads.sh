#!/usr/bin/env bash
# Fuzzes the compressed payloads inside valid files (tests/fuzz/PayloadFuzzer.cpp) with
# libFuzzer (clang, ASan + UBSan; the `fuzz` preset, needs Debian's clang), one run of SECONDS
# (default 120) per payload kind, one process each; inputs up to 4 KiB (the seeds are ~350 bytes).
#
#   bash scripts/fuzz-payloads.sh [SECONDS] [KIND...]     # KIND: draco meshopt webp avif ktx2
#
# Each kind starts from its containers' own payloads and the saved corpus
# tests/fuzz/payload-corpus; new coverage is merged back there, crashes land in
# build-fuzz/payload-crashes/ (fix them, copy each into tests/fuzz/payload-corpus so CTest
# replays it). A kind with no container slot (no WebP or AVIF container yet) is skipped with
# a message. Any single allocation over 512 MiB is reported as a crash (-malloc_limit_mb; the
# harness's limits allow 16 MiB of decoded data and 4 Mpixel images), so a decoder that sizes
# a buffer from a hostile header is caught even where the machine could give it the memory.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-120}"
shift || true
kinds=("$@")
((${#kinds[@]})) || kinds=(draco meshopt webp avif ktx2)

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz --target penumbra-fuzz-payload -j "$(nproc)"
fuzzer=./build-fuzz/bin/penumbra-fuzz-payload
mkdir -p build-fuzz/payload-crashes tests/fuzz/payload-corpus

for kind in "${kinds[@]}"; do
    work="build-fuzz/payload-work/$kind"
    rm -rf "$work"
    mkdir -p "$work/seeds" "$work/new"
    if ! PENUMBRA_PAYLOAD_KIND="$kind" PENUMBRA_PAYLOAD_SEEDS="$work/seeds" \
        "$fuzzer" -runs=0 "$work/seeds" >"$work/seeds.log" 2>&1; then
        echo "fuzz-payloads: no $kind container slot, skipped ($(tail -1 "$work/seeds.log"))"
        continue
    fi
    echo "== $kind: $(ls "$work/seeds" | wc -l) seed slots, $seconds s"
    PENUMBRA_PAYLOAD_KIND="$kind" "$fuzzer" "$work/new" "$work/seeds" tests/fuzz/payload-corpus \
        -max_total_time="$seconds" -max_len=4096 -timeout=60 \
        -rss_limit_mb=2048 -malloc_limit_mb=512 -artifact_prefix=build-fuzz/payload-crashes/"$kind"- \
        -print_final_stats=1 2>&1 | tee "$work/run.log" | grep -E "^#[0-9]+ +(DONE|INITED)|stat::|ERROR|SUMMARY" || true
    # An input's first byte numbers its slot among all slots, as in the CTest replay.
    "$fuzzer" -merge=1 tests/fuzz/payload-corpus "$work/new" "$work/seeds" \
        -max_len=4096 2>&1 | tail -1
done
echo "payload corpus: $(ls tests/fuzz/payload-corpus | wc -l) files, $(du -sh tests/fuzz/payload-corpus | cut -f1)"
