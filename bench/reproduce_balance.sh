#!/bin/bash
# reproduce's three condition segments on 1, 2 and 3 threads (docs/scale-out.md, "reproduce: the three
# conditions on the cores"), interleaved, REPS times; the tables are built once beforehand and reused.
#   bench/reproduce_balance.sh build/bullgear [REPS] [OUTDIR]
# Per-segment times: OUTDIR/t<threads>.<rep>/summary.json, run_time_s.conditions.
set -u
B=${1:?path to bullgear}
reps=${2:-2}
outdir=${3:-/tmp/bullgear_reproduce_balance}
root=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$outdir"
"$B" tables --case "$root/cases/igc_paper.json" --out "$outdir/tables" --quiet > /dev/null
A="reproduce --case $root/cases/igc_paper.json --tables $outdir/tables --step 100 --transient-periods 150 --record-periods 32 --no-plots --quiet --fresh"
for rep in $(seq 1 "$reps"); do
  for t in 1 2 3; do
    out=$outdir/t$t.$rep
    rm -rf "$out"
    l0=$(cut -d' ' -f1 /proc/loadavg)
    /usr/bin/time -f "t$t rep$rep wall=%e user=%U cpu=%P load=$l0" $B $A --threads $t --out "$out"
    echo "  sweeps_wall=$(jq .run_time_s.sweeps_wall "$out/summary.json") conditions=$(jq -c .run_time_s.conditions "$out/summary.json")"
  done
done
