#!/usr/bin/env bash
# mpirun -n N spax scan (Open MPI, this machine only, over loopback): ranks share the fit's tiles
# and rank 0 writes the same bytes as a serial scan for 1, 2 and 3 ranks (oversubscribed); a rank
# that dies mid-fit ends the job, leaves the finished tiles, and a rerun with another rank count
# fits only the missing ones to the same bytes; the BTF backend likewise; ranks reading different
# captures, other commands, --shard and the dichromatic backend under mpirun are refused, with no
# .spax left.
. "$(dirname "$0")/lib.bash"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 OMPI_MCA_btl=self,vader OMPI_MCA_oob_tcp_if_include=lo
run() { timeout 120 mpirun "$@"; }  # a hang fails the test rather than the CI run

"$SPAX" simulate --material builtin:tile --material-resolution 64 --resolution 64 --turntable-steps 1 --white-leds 12 --filtered-leds 1 --filters 3 \
  --exposures 1 -o "$T/cap" --quiet || fail "simulate"
args=(scan "$T/cap" --pitch 2 --tile-texels 600)  # 60 × 60 texels: 6 tiles
"$SPAX" "${args[@]}" -o "$T/serial.spax" --quiet || fail "serial scan"
for n in 1 2 3; do
  run -n "$n" "$SPAX" "${args[@]}" -o "$T/m$n.spax" >"$T/log" 2>&1 || fail "mpirun -n $n: $(tail -5 "$T/log")"
  cmp -s "$T/serial.spax" "$T/m$n.spax" || fail "mpirun -n $n wrote other bytes than the serial scan"
  [ -e "$T/m$n.spax.fit-tiles" ] && fail "mpirun -n $n left its tile folder"
done
grep -q "mpirun: 3 ranks fitted 6 of the fit's 6 tiles" "$T/log" || fail "summary under mpirun: $(cat "$T/log")"

# Rank 0 dies after its second tile, rank 1 after its first (as killed processes): the job ends,
# no .spax, the tiles finished by then stay (which ones depends on timing: the ranks take tiles
# in turn); three ranks then fit only the missing ones, to the same bytes.
SPAX_TEST_EXIT_AFTER_TILES=0:2,1:1 run -n 2 "$SPAX" "${args[@]}" -o "$T/k.spax" --quiet >"$T/log" 2>&1 && fail "a dead rank did not end the job"
[ -e "$T/k.spax" ] && fail "a job with a dead rank wrote the .spax"
kept=$(ls "$T/k.spax.fit-tiles" | grep -c '^tile[0-5]\.bin$')
[ "$kept" -ge 1 ] && [ "$kept" -le 3 ] || fail "$kept tiles stayed after the fault: $(ls "$T/k.spax.fit-tiles")"
run -n 3 "$SPAX" "${args[@]}" -o "$T/k.spax" >"$T/log" 2>&1 || fail "the rerun: $(tail -5 "$T/log")"
cmp -s "$T/serial.spax" "$T/k.spax" || fail "the rerun after a dead rank wrote other bytes"
grep -q "mpirun: 3 ranks fitted $((6 - kept)) of the fit's 6 tiles" "$T/log" || fail "the rerun fitted other than the $((6 - kept)) missing tiles: $(cat "$T/log")"

# The BTF backend: the ranks share its SVD's passes by groups of texel columns (150 × 150 texels:
# 3 groups of 8192), the same bytes as one process for 2 and 3 ranks.
btf=(scan "$T/cap" --pitch 0.8 --model btf --btf-sampling "0:1,30:6,60:8" --btf-components 8 --quiet)
"$SPAX" "${btf[@]}" -o "$T/btf1.spax" || fail "serial BTF scan"
for n in 2 3; do
  run -n "$n" "$SPAX" "${btf[@]}" -o "$T/btf$n.spax" >"$T/log" 2>&1 || fail "mpirun -n $n --model btf: $(tail -5 "$T/log")"
  cmp -s "$T/btf1.spax" "$T/btf$n.spax" || fail "mpirun -n $n --model btf wrote other bytes than the serial BTF scan"
done

# Refused: ranks with different options (MPMD), a command other than scan, --shard, the BTF backend.
run -n 1 "$SPAX" "${args[@]}" -o "$T/x.spax" --quiet : -n 1 "$SPAX" "${args[@]}" -o "$T/x.spax" --clusters 4 --quiet >"$T/log" 2>&1 && fail "ranks with other options ran"
grep -q "spax: error: rank 1 of 2 sees another capture or other options than rank 0" "$T/log" || fail "mismatch message: $(cat "$T/log")"
run -n 2 "$SPAX" info "$T/serial.spax" >"$T/log" 2>&1 && fail "spax info ran under mpirun -n 2"
grep -q "spax: error: spax info: only spax scan shares its work over MPI ranks" "$T/log" || fail "other command: $(cat "$T/log")"
run -n 2 "$SPAX" "${args[@]}" -o "$T/x.spax" --shard 0/2 >"$T/log" 2>&1 && fail "--shard ran under mpirun"
grep -q "under mpirun the ranks share the tiles out themselves" "$T/log" || fail "--shard message: $(cat "$T/log")"
run -n 2 "$SPAX" scan "$T/cap" --pitch 2 --model blinn-phong -o "$T/x.spax" >"$T/log" 2>&1 && fail "--model blinn-phong ran under mpirun"
grep -q "under mpirun only the Ward models and the BTF backend share their work out" "$T/log" || fail "--model blinn-phong message: $(cat "$T/log")"
[ -e "$T/x.spax" ] && fail "a refused mpirun left x.spax"
finish
