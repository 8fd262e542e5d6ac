#!/usr/bin/env bash
# The routing bench: every method on the public mTSP benchmarks against their best-known
# values (see bench/README.md, "Routing on the mTSP benchmarks").
#
#   bash bench/route.sh [OUT_DIR] [SECONDS]     # default /tmp/somkit-route, 10 s
#
# Reads the data from $SOMKIT_MTSP_DATA or ../shared/data/mtsp beside the repository.
# Writes OUT_DIR/{set1,necula,set2}.md (tables) and .log (one line per run), and the load
# before and after. One core; about 40 minutes in all on an idle machine. The baseline's
# budget is CPU time of the process (--cpu), so that other work on the machine takes
# less from it; CLOCK=wall gives it wall-clock seconds instead.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-/tmp/somkit-route}
secs=${2:-10}
mkdir -p "$out"
cargo build --release -q -p somkit-assign --example mtsp_bench
bin=target/release/examples/mtsp_bench
clock=()
if [ "${CLOCK:-cpu}" = cpu ]; then clock=(--cpu); fi
uptime | tee "$out/uptime-start.txt"
# Set I (41 rows), every method, min-max.
"$bin" --suite set1 --time "$secs" "${clock[@]}" --out "$out/set1.md" 2> "$out/set1.log"
# Necula's min-sum variant with route-size bounds (16 rows), every method.
"$bin" --suite necula --time "$secs" "${clock[@]}" --out "$out/necula.md" 2> "$out/necula.log"
# Set II up to 1,655 nodes (12 rows): the K·M-neuron SOM is left out, its epochs cost
# O(m·n²) and take minutes there.
"$bin" --suite set2 --max-nodes 1655 --time "$secs" "${clock[@]}" \
    --methods baseline,descent,som-ring,som-ring+ls,som-tour,som-tour+ls --out "$out/set2.md" 2> "$out/set2.log"
uptime | tee "$out/uptime-end.txt"
cat "$out/set1.md" "$out/necula.md" "$out/set2.md"
