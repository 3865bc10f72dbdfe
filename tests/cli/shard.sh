#!/usr/bin/env bash
# Job arrays without MPI: spax scan --shard I/N fits its tiles into OUT.spax.fit-tiles and writes
# no .spax; --assemble joins them into the same bytes as one serial scan, for any shard count and
# order, shards run at once on the shared folder included; missing tiles are named; bad shards
# are refused, never leaving a .spax.
. "$(dirname "$0")/lib.bash"

"$SPAX" simulate --material builtin:tile --material-resolution 64 --resolution 64 --turntable-steps 1 --white-leds 12 --filtered-leds 1 --filters 3 \
  --exposures 1 -o "$T/cap" --quiet || fail "simulate"
scan() { "$SPAX" scan "$T/cap" --pitch 2 --tile-texels 600 "$@"; }  # 60 × 60 texels: 6 tiles of 10 rows
scan -o "$T/serial.spax" --quiet || fail "serial scan"
for order in "2 0 1" "3 1 0 2" "0"; do
  n=$(wc -w <<<"$order")
  rm -rf "$T/m.spax" "$T/m.spax.fit-tiles"
  for i in $order; do
    scan -o "$T/m.spax" --shard "$i/$n" >"$T/log" 2>&1 || fail "shard $i/$n: $(cat "$T/log")"
    [ -e "$T/m.spax" ] && fail "shard $i/$n wrote the .spax"
  done
  [ "$n" = 3 ] && { grep -q "^shard 1/3: tiles 1, 4 of 6 in " "$T/log" || fail "shard summary: $(cat "$T/log")"; }
  scan -o "$T/m.spax" --assemble --quiet || fail "assemble $n shards"
  cmp -s "$T/serial.spax" "$T/m.spax" || fail "$n shards ($order) assemble to other bytes than the serial scan"
  [ -e "$T/m.spax.fit-tiles" ] && fail "the assembly left the tile folder"
done
# Four shards at once on the one folder (as an array's jobs on a shared filesystem).
rm -rf "$T/m.spax"
for i in 0 1 2 3; do scan -o "$T/m.spax" --shard "$i/4" --quiet & done
wait
scan -o "$T/m.spax" --assemble --quiet || fail "assemble shards run at once"
cmp -s "$T/serial.spax" "$T/m.spax" || fail "shards run at once assemble to other bytes"

# An assembly with a shard missing names its tiles; with other options, says the files are not its.
rm -rf "$T/m.spax"
for i in 0 2; do scan -o "$T/m.spax" --shard "$i/3" --quiet || fail "shard $i/3"; done
expect_error 2 "m.spax.fit-tiles: the assembly lacks tiles 1, 4 of 6: run the shards" -- scan -o "$T/m.spax" --assemble
[ -e "$T/m.spax" ] && fail "a refused assembly wrote the .spax"
expect_error 2 "lacks tiles 0-5 of 6 \\(4 tile files there are of another capture or other options, or damaged\\)" -- scan -o "$T/m.spax" --assemble --clusters 4
scan -o "$T/m.spax" --shard 1/3 --quiet && scan -o "$T/m.spax" --assemble --quiet || fail "the missing shard, then the assembly"
cmp -s "$T/serial.spax" "$T/m.spax" || fail "the late shard's assembly differs"

expect_error 2 "--shard 3/3: the index must be below the count \\(0 to 2\\)" -- scan -o "$T/x.spax" --shard 3/3
expect_error 2 "--shard '1': give I/N" -- scan -o "$T/x.spax" --shard 1
expect_error 2 "--shard 0/0: the shard count must be 1 to 1000000" -- scan -o "$T/x.spax" --shard 0/0
expect_error 2 "--shard and --assemble" -- scan -o "$T/x.spax" --shard 0/2 --assemble
expect_error 2 "--shard applies to the Ward models" -- scan -o "$T/x.spax" --shard 0/2 --model btf
expect_error 2 "--assemble applies to the Ward models" -- scan -o "$T/x.spax" --assemble --model blinn-phong
expect_error 2 "--report: a shard fits tiles only" -- scan -o "$T/x.spax" --shard 0/2 --report "$T/r.json"
[ -e "$T/x.spax" ] || [ -e "$T/x.spax.fit-tiles" ] && fail "a refused shard left files"
finish
