#!/usr/bin/env bash
# csi-train under mpirun on loopback: 2 ranks x N/2 rows give 1 rank x N rows' update (the
# equivalence program), a 2-rank smoke training, resuming it with 1 rank, a dead rank ending
# the job, and an uneven split refused. Skips (exit 0) when built without OpenMPI.
set -u
build=$1
src=$2
source "$(dirname "$0")/common.sh" csi-train
cd "$src" || exit 1
eq="$build/tests/mpi_equivalence"
[ -x "$eq" ] || eq="$build/mpi_equivalence"
[ -x "$eq" ] || eq=$(find "$build" -name mpi_equivalence -type f | head -1)
if ! command -v mpirun >/dev/null || ! "$eq" --has_mpi; then
  echo "SKIP: built without OpenMPI (install libopenmpi-dev openmpi-bin and reconfigure)"
  exit 0
fi
# Root in containers, loopback only, more ranks than cores allowed.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader,tcp OMPI_MCA_btl_tcp_if_include=lo
mpi=(mpirun --oversubscribe --bind-to none)
# Under make test-sanitize: Open MPI's components stay loaded at exit and LeakSanitizer unwinds
# through uninstrumented code, so that its leaks name their library (tests/sanitize/lsan.supp).
export OMPI_MCA_mca_base_component_disable_dlclose=1 PMIX_MCA_mca_base_component_disable_dlclose=1
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}fast_unwind_on_malloc=0"

"${mpi[@]}" -np 1 "$eq" "$tmp/one.txt" || fail "1-rank update"
"${mpi[@]}" -np 2 "$eq" "$tmp/two.txt" || fail "2-rank update"
"$eq" --compare "$tmp/one.txt" "$tmp/two.txt" 1e-4 || fail "2 ranks x N/2 rows differ from 1 rank x N rows"
"$eq" "$tmp/plain.txt" || fail "without mpirun"
"$eq" --compare "$tmp/one.txt" "$tmp/plain.txt" 0 || fail "a plain run differs from a 1-rank mpirun"

"$build/bin/csi-label" data/skills/demo_bruce.yaml -o "$tmp/demo.npz" --log_level quiet >/dev/null || fail "csi-label"
small=(--num_envs 8 --horizon 8 --minibatch_size 32 --discriminator_batch 64 --discriminator_updates 2 --checkpoint_every 1
       --threads 1 --log_level warning)
run 0 "2-rank training" - -- "${mpi[@]}" -np 2 "$build/bin/csi-train" --dataset "$tmp/demo.npz" -o "$tmp/run" --iterations 2 "${small[@]}"
[ -s "$tmp/run/checkpoint_2.pt" ] || fail "2 ranks: no checkpoint"
[ "$(wc -l < "$tmp/run/log.csv")" -eq 3 ] || fail "2 ranks: log.csv is not one header and 2 rows (rank 0 alone writes)"
[ "$(sed -n 3p "$tmp/run/log.csv" | cut -d, -f2)" -eq 128 ] || fail "2 ranks: env_steps after 2 x 8 envs x 8 steps is not 128"
run 0 "resume the 2-rank run with 1 rank" - -- "$build/bin/csi-train" --dataset "$tmp/demo.npz" -o "$tmp/run" --iterations 3 --resume "${small[@]}"
[ -s "$tmp/run/checkpoint_3.pt" ] || fail "resume with 1 rank: no checkpoint_3.pt"
run 2 "environments that do not split over the ranks" - -- "${mpi[@]}" -np 2 "$build/bin/csi-train" --dataset "$tmp/demo.npz" \
  -o "$tmp/run_odd" --iterations 2 --num_envs 7 --horizon 8 --minibatch_size 32 --discriminator_batch 64 --log_level warning
grep -q "does not split evenly" "$tmp/stderr" || fail "uneven split: no clear message"

# A rank killed mid-run ends the whole job (non-zero), it does not hang.
"${mpi[@]}" -np 2 "$build/bin/csi-train" --dataset "$tmp/demo.npz" -o "$tmp/run_kill" --iterations 100000 "${small[@]}" \
  > "$tmp/kill.log" 2>&1 &
job=$!
victim=""
for _ in $(seq 100); do
  for pid in $(pgrep -f "csi-train --dataset $tmp/demo.npz -o $tmp/run_kill" || true); do
    tr '\0' '\n' < /proc/$pid/environ 2>/dev/null | grep -q '^OMPI_COMM_WORLD_RANK=1$' && victim=$pid
  done
  [ -n "$victim" ] && [ -s "$tmp/run_kill/log.csv" ] && break
  sleep 0.2
done
[ -n "$victim" ] || fail "could not find rank 1"
kill -9 "$victim" 2>/dev/null
for _ in $(seq 150); do kill -0 $job 2>/dev/null || break; sleep 0.2; done
if kill -0 $job 2>/dev/null; then
  fail "the job still runs 30 s after rank 1 died"
  pkill -9 -f "$tmp/run_kill"
else
  wait $job
  code=$?
  [ "$code" -ne 0 ] || fail "the job exited 0 after rank 1 died"
  echo "ok: killing rank 1 ended the job (exit $code)"
fi
finish
