#!/bin/bash
# docs/cluster.md shows the Slurm scripts of scripts/slurm/ in full. Every fenced block whose info
# string names a file (```bash scripts/slurm/NAME) must equal that file byte for byte, and every file
# in scripts/slurm/ must be shown exactly once. Exit 0 when they agree, 1 with the differences.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
doc=${root}/docs/cluster.md
tmp=$(mktemp -d)
trap 'rm -rf "${tmp}"' EXIT

# Block K goes to ${tmp}/K; ${tmp}/index lists "K<TAB>path" (file names never reach a shell).
awk -v dir="${tmp}" '
  inblock && /^```[[:space:]]*$/ { close(out); inblock = 0; next }
  inblock { print > out; next }
  /^```[A-Za-z0-9_-]+[[:space:]]+[^[:space:]]+[[:space:]]*$/ {
    k++; out = dir "/" k; printf "" > out
    name = $2; printf "%d\t%s\n", k, name > (dir "/index"); inblock = 1; next
  }
  END { if (inblock) { print "docs/cluster.md: the block of " name " has no closing fence" > "/dev/stderr"; exit 1 } }
' "${doc}"
touch "${tmp}/index"

status=0
while IFS=$'\t' read -r k path; do
  if [[ ${path} != scripts/slurm/* || ! -f ${root}/${path} ]]; then
    printf 'docs/cluster.md shows %s, which is not a file in scripts/slurm/\n' "${path}"
    status=1
  elif ! cmp -s "${tmp}/${k}" "${root}/${path}"; then
    printf 'docs/cluster.md and %s differ (doc first):\n' "${path}"
    diff -u "${tmp}/${k}" "${root}/${path}" || true
    status=1
  fi
done < "${tmp}/index"

for file in "${root}"/scripts/slurm/*; do
  path=${file#"${root}/"}
  count=$(awk -F'\t' -v p="${path}" '$2 == p { n++ } END { print n + 0 }' "${tmp}/index")
  if [[ ${count} != 1 ]]; then
    printf 'docs/cluster.md shows %s %s times; it should show it once, in full\n' "${path}" "${count}"
    status=1
  fi
done
exit "${status}"
