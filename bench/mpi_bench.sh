#!/usr/bin/env bash
# Data-parallel scaling of csi-train on this machine: env steps/s with 1 rank x 2 threads
# against 2 ranks x 1 thread (the same total threads and the same 256 environments, H1 on the
# demo dataset, 32 steps, the paper's batch settings), and the share of time in MPI collectives.
# Goal (issue 7): 2 ranks >= 90 % of 1 rank's steps/s.   bench/mpi_bench.sh [BUILD_DIR]
set -euo pipefail
build=${1:-build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader,tcp OMPI_MCA_btl_tcp_if_include=lo
"$build/bin/csi-label" data/skills/demo_h1.yaml -o "$tmp/demo.npz" --log_level quiet >/dev/null
iterations=12
common=(--dataset "$tmp/demo.npz" --iterations $iterations --num_envs 256 --horizon 32 --checkpoint_every 1000 --log_level quiet)
# Steps/s over the whole run (the log's last row) and the share of that time in collectives.
summary() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
    { a += $col["seconds_allreduce"]; steps = $col["env_steps"]; rate = $col["steps_per_s"] }
    END { printf "%.0f env steps/s, %.1f %% of the time in allreduce\n", rate, 100 * a * rate / steps }' "$1"
}
"$build/bin/csi-train" "${common[@]}" -o "$tmp/one" --threads 2 >/dev/null
one=$(summary "$tmp/one/log.csv")
mpirun --oversubscribe --bind-to none -np 2 "$build/bin/csi-train" "${common[@]}" -o "$tmp/two" --threads 1 >/dev/null
two=$(summary "$tmp/two/log.csv")
echo "1 rank x 2 threads:  $one"
echo "2 ranks x 1 thread:  $two"
s1=${one%% *}; s2=${two%% *}
awk -v a="$s1" -v b="$s2" 'BEGIN { printf "scaling efficiency at 2 ranks: %.0f %% (goal >= 90 %%)\n", 100 * b / a }'
