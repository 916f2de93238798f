#!/bin/bash
# 1 rank x 2 threads vs 2 ranks x 1 thread on a shared machine (docs/scale-out.md): the CPU share the
# scheduler grants each configuration, for bullgear itself (tables of the IGC case, 51 load rows) and
# for a spinning program that does no bullgear work (bench_sched_share), interleaved, REPS times.
#   bench/scale_out_sched.sh build [REPS] [OUTDIR]
set -u
build=${1:?build directory}
reps=${2:-2}
outdir=${3:-/tmp/bullgear_scale_out_sched}
root=$(cd "$(dirname "$0")/.." && pwd)
B=$build/bullgear
S=$build/bench/bench_sched_share
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mkdir -p "$outdir"
for rep in $(seq 1 "$reps"); do
  echo "rep $rep, load $(cut -d' ' -f1 /proc/loadavg)"
  for cfg in r1t1 r1t2 r2t1; do
    out=$outdir/tables_$cfg.$rep
    rm -rf "$out"
    case $cfg in
      r1t1) cmd="$B tables --case $root/cases/igc_paper.json --threads 1 --quiet --out $out" ;;
      r1t2) cmd="$B tables --case $root/cases/igc_paper.json --threads 2 --quiet --out $out" ;;
      r2t1) cmd="mpirun -n 2 --oversubscribe $B tables --case $root/cases/igc_paper.json --threads 1 --quiet --out $out" ;;
    esac
    /usr/bin/time -f "  tables $cfg: wall=%e s user=%U s sys=%S s cpu=%P" $cmd > /dev/null
  done
  $S 1 5 "  spin 1 thread:"
  $S 2 5 "  spin 2 threads:"
  $S 2 5 poll "  spin 2 threads + 1 ms poller:"
  mpirun -n 2 --oversubscribe $S 1 5 "  spin mpirun rank (bound):"
  mpirun -n 2 --oversubscribe $S 1 5 poll "  spin mpirun rank (bound) + poller:"
  mpirun -n 2 --oversubscribe --bind-to none $S 1 5 poll "  spin mpirun rank (unbound) + poller:"
  (taskset -c 0 $S 1 5 poll "  spin taskset cpu0 + poller:" & taskset -c 1 $S 1 5 poll "  spin taskset cpu1 + poller:"; wait)
  (taskset -c 0 $S 1 5 "  spin taskset cpu0:" & taskset -c 1 $S 1 5 "  spin taskset cpu1:"; wait)
done
