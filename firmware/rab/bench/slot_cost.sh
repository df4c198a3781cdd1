#!/bin/sh
# slot_cost.sh PROGRAM [SCENARIO...]: runs tsswarm_rab_slot_cost under callgrind
# for every scenario and prints, per kind of slot, the x86 instructions per
# call, the dsPIC33 estimate (1.6 x Ir + 60 cycles for the slot kinds, see
# docs/performance.md) and its share of the 4000-cycle slot.
set -eu
prog=${1:?usage: slot_cost.sh PROGRAM [SCENARIO...]}
shift
[ $# -gt 0 ] || set -- idle tx12 rx12 both typical mixed ambient idle-board both-board typical-board mixed-board ambient-board mixed-ambient mixed-ambient-board
command -v valgrind >/dev/null || { echo "slot_cost.sh: valgrind not found" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for sc in "$@"; do
  valgrind --tool=callgrind --callgrind-out-file="$tmp/$sc.out" "$prog" "$sc" >"$tmp/$sc.txt" 2>"$tmp/$sc.err" ||
    { cat "$tmp/$sc.err" >&2; exit 1; }
  callgrind_annotate --inclusive=yes --threshold=100 "$tmp/$sc.out" >"$tmp/$sc.ann"
  echo "== $sc: $(sed -n 2p "$tmp/$sc.txt")"
  tr ' ' '\n' <"$tmp/$sc.txt" | awk -v ann="$tmp/$sc.ann" '
    BEGIN { while ((getline l < ann) > 0) { n = split(l, f, " "); for (i = 1; i <= n; ++i) if (match(f[i], /(bench|board)_[a-z]+/)) { v = f[1]; gsub(/,/, "", v); ir[substr(f[i], RSTART, RLENGTH)] = v } } }
    /^(bench|board)_/ { name = $0; next }
    name != "" { c = $0 + 0; if (c > 0 && (name in ir)) { x = ir[name] / c; isr = name !~ /take|compute|store|send|queue|finish/;
                 est = isr ? 1.6 * x + 60 : 1.6 * x;
                 printf "  %-14s %8d calls %8.0f Ir/call  est %6.0f cycles%s\n", name, c, x, est, isr ? sprintf("  %5.1f %% of 4000", est / 40) : "" }
                 name = "" }'
done
