#!/bin/sh
# Times two compare_runner builds in alternation on the same files, to compare runs that
# take well under a second (a single run varies by ±20 % there):
#
#   bench/alternate.sh NEW OLD REPS DATA N DIM INIT ROWS COLS MODE EPOCHS SIGMA0 LR0 [CUTOFF]
#
# NEW and OLD are compare_runner binaries (for OLD, bench/baseline.sh leaves 52ce4b8's in
# $TMPDIR/somkit-bench-52ce4b8/target/release/examples/). Prints the least and the median
# training seconds of each, their ratios, and whether the two trained codebooks are equal.
set -eu
NEW=$1 OLD=$2 REPS=$3
shift 3
DATA=$1 N=$2 DIM=$3 INIT=$4 ROWS=$5 COLS=$6 MODE=$7 EPOCHS=$8 SIGMA0=$9
shift 9
LR0=$1
shift
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
i=0
while [ "$i" -lt "$REPS" ]; do
    for which in new old; do
        if [ "$which" = new ]; then runner=$NEW; else runner=$OLD; fi
        line=$("$runner" "$DATA" "$N" "$DIM" "$INIT" "$ROWS" "$COLS" "$MODE" "$EPOCHS" \
            "$SIGMA0" "$LR0" "$OUT/$which.f32" "$@")
        echo "$which $line"
    done
    i=$((i + 1))
done | python3 -c '
import json, statistics, sys
runs = {"new": [], "old": []}
for line in sys.stdin:
    which, record = line.split(" ", 1)
    runs[which].append(json.loads(record)["seconds"])
for which, times in runs.items():
    print(f"{which}: least {min(times):.4f} s, median {statistics.median(times):.4f} s over {len(times)} runs")
new, old = runs["new"], runs["old"]
least = min(old) / min(new)
median = statistics.median(old) / statistics.median(new)
print(f"old / new: {least:.3f} by the least, {median:.3f} by the median")
'
if cmp -s "$OUT/new.f32" "$OUT/old.f32"; then
    echo "trained codebooks: identical"
else
    echo "trained codebooks: different"
fi
