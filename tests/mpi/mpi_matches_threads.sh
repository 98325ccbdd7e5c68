#!/usr/bin/env bash
# ltt-mpi must fill the store exactly as `ltt run` does (up to trial times), whatever the
# number of ranks, and resume like it. Runs the tiny scale of advice-distribution with
# 1 thread, then with 3 and 2 MPI ranks, and compares the stores; then the same for
# acting-selection, whose selection jobs read every instance of their [[acting]].
# usage: mpi_matches_threads.sh MPIEXEC LTT LTT_MPI COMPARE SOURCE_DIR WORK_DIR
set -euo pipefail
mpiexec=$1 ltt=$2 ltt_mpi=$3 compare=$4 source_dir=$5 work=$6

# Root in CI; shared memory only, so no network interface is needed and no other host is
# ever contacted; no binding, since the ranks share a few cores with other work.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mpirun=("$mpiexec" --allow-run-as-root --oversubscribe --bind-to none --mca btl self,vader)
experiment=(experiments/advice-distribution.toml --scale tiny)

rm -rf "$work" && mkdir -p "$work"
cd "$source_dir"
"$ltt" run "${experiment[@]}" --store "$work/threads.db" -j 1
for n in 3 2; do
  "${mpirun[@]}" -n "$n" "$ltt_mpi" run "${experiment[@]}" --store "$work/mpi$n.db"
  "$compare" "$work/threads.db" "$work/mpi$n.db"
done
# a second run finds everything stored and runs nothing
"${mpirun[@]}" -n 2 "$ltt_mpi" run "${experiment[@]}" --store "$work/mpi2.db" | tee "$work/resume.txt"
grep -q " 0 run (0 failed)" "$work/resume.txt"
selection=(experiments/acting-selection.toml --scale tiny)
"$ltt" run "${selection[@]}" --store "$work/selection-threads.db" -j 1
"${mpirun[@]}" -n 3 "$ltt_mpi" run "${selection[@]}" --store "$work/selection-mpi3.db"
"$compare" "$work/selection-threads.db" "$work/selection-mpi3.db"
echo "mpi_matches_threads: ok"
