#!/usr/bin/env bash
# One census cell as a Slurm job array of MOD parts, then `catcheck enumerate merge` in a job that
# depends on the array (GUIDE.md, "Splitting a census into parts").
#
#   ARROWS=9 OBJECTS=2 MOD=256 OUT=$PWD/census-9-2 scripts/census_slurm.sh
#
# run on the login node, submits the array (task RES runs `catcheck enumerate --part RES/MOD
# --threads 1 --json > $OUT/part-RES.json`) and the merge (`$OUT/merged.json`). OBJECTS is a
# number or `all`; the binary is $CATCHECK (default: `catcheck` on PATH). Extra sbatch options
# (partition, account, time limit) go in $SBATCH_OPTS. A part runs on one core and needs a few
# hundred MiB at most (the layout group and the search state of one shape).
#SBATCH --job-name=catcheck-census
#SBATCH --cpus-per-task=1
#SBATCH --mem=1G
set -euo pipefail
: "${ARROWS:?set ARROWS}" "${OBJECTS:?set OBJECTS (a number or all)}" "${MOD:?set MOD}" "${OUT:?set OUT}"
catcheck=${CATCHECK:-catcheck}
SBATCH_OPTS=${SBATCH_OPTS:-}
obj=()
[ "$OBJECTS" = all ] || obj=(--objects "$OBJECTS")
case "${1:-submit}" in
  submit)
    mkdir -p "$OUT"
    # shellcheck disable=SC2086
    array=$(sbatch --parsable $SBATCH_OPTS --array=0-$((MOD - 1)) --output="$OUT/slurm-%a.log" \
      --export=ALL "$0" part)
    # shellcheck disable=SC2086
    sbatch --parsable $SBATCH_OPTS --dependency=afterok:"$array" --output="$OUT/merge.log" \
      --export=ALL "$0" merge
    ;;
  part)
    res=${SLURM_ARRAY_TASK_ID:?not in a job array}
    "$catcheck" enumerate --arrows "$ARROWS" "${obj[@]}" --part "$res/$MOD" --threads 1 --json \
      > "$OUT/part-$res.json.tmp"
    mv "$OUT/part-$res.json.tmp" "$OUT/part-$res.json"
    ;;
  merge)
    "$catcheck" enumerate merge "$OUT"/part-*.json --json | tee "$OUT/merged.txt"
    tail -n 1 "$OUT/merged.txt" > "$OUT/merged.json"
    ;;
  *)
    echo "usage: $0 [submit|part|merge]" >&2
    exit 2
    ;;
esac
