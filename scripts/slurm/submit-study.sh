#!/bin/bash
# Submits a study to Slurm: the array of SHARDS shards (study-shards.sbatch) and the merge job
# (study-merge.sbatch) that runs when every task has finished well. Run it from the checkout's root
# with STUDY, OUT and SHARDS set, and THROTTLE=K to run at most K tasks at a time; its arguments are
# further sbatch options for both jobs (e.g. --partition=P; they override the scripts' #SBATCH lines).
set -euo pipefail

: "${STUDY:?set STUDY to the study file}"
: "${OUT:?set OUT to the output folder}"
: "${SHARDS:?set SHARDS to the number of shards}"
for name in SHARDS THROTTLE; do
  value=${!name-1}
  if [[ ! ${value} =~ ^[1-9][0-9]{0,6}$ ]]; then
    printf 'submit-study.sh: %s=%q must be a positive whole number\n' "${name}" "${value}" >&2
    exit 2
  fi
done
export STUDY OUT SHARDS
here=$(dirname "${BASH_SOURCE[0]}")

./build/bin/offroad check "${STUDY}"   # every case's values, before the cluster spends anything
mkdir -p logs                          # the scripts' default --output folder
array=$(sbatch --parsable --array="1-${SHARDS}${THROTTLE:+%${THROTTLE}}" --export=ALL "$@" "${here}/study-shards.sbatch")
array=${array%%;*}                     # --parsable prints ID or ID;CLUSTER
merge=$(sbatch --parsable --dependency="afterok:${array}" --export=ALL "$@" "${here}/study-merge.sbatch")
merge=${merge%%;*}
printf 'shards: job %s (array 1-%s); merge: job %s\n' "${array}" "${SHARDS}" "${merge}"
