#!/usr/bin/env bash
# One census cell in MOD parts with GNU parallel, then `catcheck enumerate merge` (GUIDE.md,
# "Splitting a census into parts").
#
#   scripts/census_parallel.sh ARROWS OBJECTS MOD OUTDIR [PARALLEL-OPTIONS...]
#
# OBJECTS is a number or `all`. Each part runs `catcheck enumerate --part RES/MOD --threads 1
# --json` and writes OUTDIR/part-RES.json; the merged counts go to OUTDIR/merged.json (and the
# table to stdout). The script stops with catcheck's status if a part or the merge fails.
# PARALLEL-OPTIONS go to GNU parallel: `-j 2` locally (default: one job per core), or for several
# machines (catcheck on each one's PATH; the part files come back with --return):
#
#   scripts/census_parallel.sh 9 2 256 out --sshlogin 8/node1,8/node2,: --return part-{}.json --cleanup
#
# The binary is $CATCHECK (default: `catcheck` on PATH).
set -euo pipefail
if [ $# -lt 4 ]; then
  echo "usage: $0 ARROWS OBJECTS MOD OUTDIR [PARALLEL-OPTIONS...]" >&2
  exit 2
fi
arrows=$1 objects=$2 mod=$3 out=$4
shift 4
catcheck=${CATCHECK:-catcheck}
command -v parallel >/dev/null 2>&1 || { echo "$0: GNU parallel is not on PATH" >&2; exit 2; }
obj=()
[ "$objects" = all ] || obj=(--objects "$objects")
mkdir -p "$out"
cd "$out"
rm -f part-*.json merged.json
# --halt now,fail=1: one failed part stops the run (and the script, with its status).
seq 0 $((mod - 1)) | parallel --halt now,fail=1 "$@" \
  "$catcheck" enumerate --arrows "$arrows" "${obj[@]}" --part "{}/$mod" --threads 1 --json \
  ">" "part-{}.json"
"$catcheck" enumerate merge part-*.json --json | tee merged.txt
tail -n 1 merged.txt > merged.json
