#!/bin/bash
# Joins the shards' tables of a study and draws its plot. Submit after the array, depending on it,
# from the checkout's root.
#SBATCH --job-name=offroad-merge
#SBATCH --cpus-per-task=1
#SBATCH --time=00:10:00
#SBATCH --output=logs/%x-%j.out
set -euo pipefail

: "${STUDY:?set STUDY to the study file}"
: "${OUT:?set OUT to the output folder}"
: "${SHARDS:?set SHARDS to the array size}"
if [[ ! ${SHARDS} =~ ^[1-9][0-9]{0,6}$ ]]; then
  printf 'study-merge.sbatch: SHARDS=%q must be a positive whole number (the array size)\n' "${SHARDS}" >&2
  exit 2
fi
files=()
for ((i = 1; i <= SHARDS; i++)); do files+=("${OUT}/results-shard-${i}-of-${SHARDS}.csv"); done
# A missing shard file is reported by merge itself, with the cases it lacks.
./build/bin/offroad merge "${STUDY}" "${files[@]}" --out "${OUT}"
