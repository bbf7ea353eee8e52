#!/bin/bash
# The Slurm job array of docs/cluster.md on a real one-node cluster (Debian 12, as root). Installs
# slurm-wlm and munge if they are missing, starts munged, slurmctld and slurmd with every file of theirs
# in one temporary folder (its own munge key and socket, its own ports: a system munge or Slurm is never
# touched), submits scenarios/studies/stall_map.yaml in 3 shards with scripts/slurm/submit-study.sh,
# waits for the array and the merge job, and compares the merged results.csv byte for byte with
# `offroad sweep --jobs 2` on this machine. The daemons are stopped and the folder removed on every exit.
# When this machine cannot run the daemons it says which one and why and exits 1: it never passes
# without the cluster having run the study. Uses the checkout's own build (build/bin/offroad).
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
offroad=${root}/build/bin/offroad
study=scenarios/studies/stall_map.yaml
shards=3
timeout_s=900   # for the array and the merge job together; they take a minute or two

t_start=${SECONDS}
say() { printf 'slurm_one_node: %s\n' "$*"; }
fail() {
  printf 'slurm_one_node: FAILED: %s\n' "$1" >&2
  shift
  for f in "$@"; do
    printf '==== last lines of %s\n' "${f}" >&2
    if [[ -f ${f} ]]; then tail -n 30 "${f}" >&2; else printf '(no such file)\n' >&2; fi
  done
  exit 1
}

[[ $(id -u) == 0 ]] || fail "needs root: slurmd runs the jobs as root here and apt-get installs the daemons (uid $(id -u))"
[[ -x ${offroad} ]] || fail "no ${offroad}: build the checkout first (scripts/build.sh)"

# --- packages --------------------------------------------------------------------------------------
missing=()
for pkg in slurm-wlm munge; do
  dpkg-query -W -f='${Status}' "${pkg}" 2>/dev/null | grep -q 'install ok installed' || missing+=("${pkg}")
done
if ((${#missing[@]} > 0)); then
  say "installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get install -y --no-install-recommends "${missing[@]}" > /dev/null ||
    { apt-get update > /dev/null && apt-get install -y --no-install-recommends "${missing[@]}" > /dev/null; } ||
    fail "apt-get could not install ${missing[*]}"
fi
for cmd in munged munge unmunge slurmctld slurmd sbatch scontrol sinfo scancel; do
  command -v "${cmd}" > /dev/null || fail "${cmd} is not on PATH after installing slurm-wlm and munge"
done

# --- the temporary folder and the clean-up -------------------------------------------------------------
tmp=$(mktemp -d "${TMPDIR:-/tmp}/offroad-slurm.XXXXXX")
chmod 755 "${tmp}"   # munged wants its socket's folders searchable by all
ctld_pid='' slurmd_pid='' munged_pid='' array='' merge=''
[[ -d ${root}/logs ]] && made_logs=0 || made_logs=1   # submit-study.sh makes logs/ for the default --output

stop() {   # pid: TERM, up to 10 s, then KILL; only processes this script started
  local pid=$1 i
  [[ -n ${pid} ]] || return 0
  kill "${pid}" 2> /dev/null || return 0
  for ((i = 0; i < 20; i++)); do kill -0 "${pid}" 2> /dev/null || break; sleep 0.5; done
  kill -KILL "${pid}" 2> /dev/null || true
  wait "${pid}" 2> /dev/null || true
}
cleanup() {
  local status=$? i
  set +e
  if [[ -n ${array}${merge} ]]; then   # jobs still running (a failure): let slurmd end their steps first
    scancel ${array:+"${array}"} ${merge:+"${merge}"} 2> /dev/null
    for ((i = 0; i < 40; i++)); do
      [[ -z $(squeue -h -t RUNNING,COMPLETING -o %i 2> /dev/null) ]] && break
      sleep 0.5
    done
  fi
  stop "${slurmd_pid}"
  stop "${ctld_pid}"
  stop "${munged_pid}"
  rm -rf "${tmp}"
  ((made_logs)) && rmdir "${root}/logs" 2> /dev/null
  say "daemons stopped, ${tmp} removed; total $((SECONDS - t_start)) s"
  exit "${status}"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# slurm.conf takes no quoting: the folder's path must be plain.
[[ ${tmp} =~ ^[A-Za-z0-9/._-]+$ ]] || fail "the temporary folder ${tmp} has characters slurm.conf cannot take (set TMPDIR)"
mkdir -m 700 "${tmp}/munge-key"
mkdir -m 755 "${tmp}/munge" "${tmp}/slurm" "${tmp}/logs"
mkdir -p "${tmp}/slurm/state" "${tmp}/slurm/spool" "${tmp}/slurm/log" "${tmp}/slurm/run"

# --- munged --------------------------------------------------------------------------------------------
socket=${tmp}/munge/munge.socket
munge_log=${tmp}/munge/munged.log
dd if=/dev/urandom of="${tmp}/munge-key/munge.key" bs=1024 count=1 status=none
chmod 400 "${tmp}/munge-key/munge.key"
munged --foreground --key-file="${tmp}/munge-key/munge.key" --socket="${socket}" \
  --pid-file="${tmp}/munge/munged.pid" --log-file="${munge_log}" --seed-file="${tmp}/munge/munged.seed" \
  > "${tmp}/munge/munged.out" 2>&1 &
munged_pid=$!
for ((i = 0; i < 20; i++)); do [[ -S ${socket} ]] && break; kill -0 "${munged_pid}" 2> /dev/null || break; sleep 0.5; done
if ! munge -n -S "${socket}" 2> "${tmp}/munge/check.err" | unmunge -S "${socket}" > /dev/null 2>> "${tmp}/munge/check.err"; then
  fail "munged does not encode and decode a credential on ${socket}" "${munge_log}" "${tmp}/munge/munged.out" "${tmp}/munge/check.err"
fi
say "munged is up on ${socket}"

# --- slurm.conf ------------------------------------------------------------------------------------
node=$(hostname -s)
[[ ${node} =~ ^[A-Za-z0-9-]+$ ]] || fail "hostname -s gives '${node}', which slurm.conf cannot take as a node name"
getent hosts "${node}" > /dev/null || say "note: ${node} does not resolve (/etc/hosts); the daemons use 127.0.0.1"
port_free() { ! (exec 3<> "/dev/tcp/127.0.0.1/$1") 2> /dev/null; }
ctld_port=''
for p in 16817 16837 16857 16877 16897; do
  if port_free "${p}" && port_free "$((p + 1))"; then ctld_port=${p}; break; fi
done
[[ -n ${ctld_port} ]] || fail "no free pair of TCP ports on 127.0.0.1 for slurmctld and slurmd (tried 16817..16898)"

s=${tmp}/slurm
export SLURM_CONF=${s}/slurm.conf
: > "${s}/plugstack.conf"   # no SPANK plug-ins from /etc/slurm
cat > "${SLURM_CONF}" << EOF
# A one-node cluster on this machine for tests/cluster/slurm_one_node.sh; every file in ${tmp}.
ClusterName=offroadtest
SlurmctldHost=${node}(127.0.0.1)
SlurmctldPort=${ctld_port}
SlurmdPort=$((ctld_port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=${socket}
StateSaveLocation=${s}/state
SlurmdSpoolDir=${s}/spool
SlurmctldPidFile=${s}/run/slurmctld.pid
SlurmdPidFile=${s}/run/slurmd.pid
SlurmctldLogFile=${s}/log/slurmctld.log
SlurmdLogFile=${s}/log/slurmd.log
PlugStackConfig=${s}/plugstack.conf
# No cgroups: processes tracked by their parents, tasks not bound to cores.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
# The node comes back by itself after a restart; the conf's CPUs count, whatever slurmd -C finds.
ReturnToService=2
SlurmdParameters=config_overrides
MailProg=/bin/true
MaxArraySize=1001
# Finished jobs stay in slurmctld (scontrol show job) for an hour: no accounting database here.
MinJobAge=3600
NodeName=${node} NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=test Nodes=${node} Default=YES MaxTime=INFINITE State=UP
EOF

# --- slurmctld and slurmd ----------------------------------------------------------------------------
slurmctld -D -f "${SLURM_CONF}" > "${s}/log/slurmctld.out" 2>&1 &
ctld_pid=$!
for ((i = 0; ; i++)); do
  scontrol ping 2> /dev/null | grep -q 'is UP' && break
  kill -0 "${ctld_pid}" 2> /dev/null ||
    fail "slurmctld exited during its start" "${s}/log/slurmctld.log" "${s}/log/slurmctld.out"
  ((i < 60)) || fail "slurmctld does not answer scontrol ping on 127.0.0.1:${ctld_port} after 30 s" \
    "${s}/log/slurmctld.log" "${s}/log/slurmctld.out"
  sleep 0.5
done
slurmd -D -f "${SLURM_CONF}" -N "${node}" > "${s}/log/slurmd.out" 2>&1 &
slurmd_pid=$!
for ((i = 0; ; i++)); do
  state=$(sinfo -h -n "${node}" -o %T 2> /dev/null || true)
  [[ ${state} == idle ]] && break
  kill -0 "${slurmd_pid}" 2> /dev/null ||
    fail "slurmd exited during its start" "${s}/log/slurmd.log" "${s}/log/slurmd.out" "${s}/log/slurmctld.log"
  ((i < 120)) || fail "node ${node} is '${state}', not idle, 60 s after slurmd started (it did not register)" \
    "${s}/log/slurmd.log" "${s}/log/slurmd.out" "${s}/log/slurmctld.log"
  sleep 0.5
done
t_up=${SECONDS}
say "slurmctld and slurmd are up (node ${node} idle, ports ${ctld_port}-$((ctld_port + 1))) after $((t_up - t_start)) s"
grep -E '^(MaxArraySize|SelectType|ProctrackType|TaskPlugin) ' < <(scontrol show config) | sed 's/^/  /'

# docs/cluster.md's sizing rule: task ids run from 0 to MaxArraySize - 1, so 1-based shards number at
# most MaxArraySize - 1. sbatch --test-only asks slurmctld without making a job.
max=$(scontrol show config | awk '$1 == "MaxArraySize" { print $3 }')
[[ ${max} =~ ^[0-9]+$ ]] || fail "scontrol show config gives no MaxArraySize"
sbatch --test-only --array="1-$((max - 1))" --wrap=true > /dev/null 2>&1 ||
  fail "sbatch refuses an array 1-$((max - 1)) with MaxArraySize=${max}" "${s}/log/slurmctld.log"
if sbatch --test-only --array="1-${max}" --wrap=true > /dev/null 2>&1; then
  fail "sbatch accepts an array 1-${max} with MaxArraySize=${max}"
fi
say "MaxArraySize=${max}: sbatch takes --array=1-$((max - 1)) and refuses --array=1-${max}"

# --- the study, as docs/cluster.md submits it ------------------------------------------------------------
# One core per task, so that two tasks share the node at a time and write into one folder together;
# the logs go to the temporary folder instead of logs/.
cd "${root}"
export STUDY=${study} OUT=${tmp}/out SHARDS=${shards}
submitted=$(scripts/slurm/submit-study.sh --cpus-per-task=1 --output="${tmp}/logs/%x-%j.out") ||
  fail "scripts/slurm/submit-study.sh failed: ${submitted}" "${s}/log/slurmctld.log"
printf '%s\n' "${submitted}" | sed 's/^/  /'
re='^shards: job ([0-9]+) \(array 1-[0-9]+\); merge: job ([0-9]+)$'
[[ $(tail -n 1 <<< "${submitted}") =~ ${re} ]] || fail "cannot read the job ids from: ${submitted}"
array=${BASH_REMATCH[1]}
merge=${BASH_REMATCH[2]}

# One line per job record (an array task each): the fields named, from scontrol's one-line form.
fields() { scontrol -o show job "$1" 2> /dev/null | awk -v want="$2" '{ line = ""
  for (i = 1; i <= NF; i++) { split($i, kv, "="); if (index(" " want " ", " " kv[1] " ")) line = line " " $i }
  print substr(line, 2) }'; }
states() { fields "$1" JobState | cut -d= -f2 | sort | uniq -c | tr -s ' \n' ' '; }
show_jobs() { { fields "${array}" 'JobId ArrayTaskId JobState Reason ExitCode'; fields "${merge}" 'JobId JobState Reason ExitCode'; } >&2; }
logs() { printf '%s\n' "${tmp}"/logs/* "${s}/log/slurmd.log" "${s}/log/slurmctld.log"; }
bad='BOOT_FAIL|CANCELLED|DEADLINE|FAILED|NODE_FAIL|OUT_OF_MEMORY|PREEMPTED|TIMEOUT'
while :; do
  a=$(states "${array}")
  m=$(scontrol -o show job "${merge}" 2> /dev/null || true)
  if [[ ${a} =~ ${bad} ]]; then show_jobs; mapfile -t f < <(logs); fail "a task of the array did not finish well (${a})" "${f[@]}"; fi
  [[ ${m} == *JobState=COMPLETED* ]] && break
  if [[ ${m} =~ JobState=(${bad}) || ${m} == *DependencyNeverSatisfied* || -z ${m} ]]; then
    show_jobs; mapfile -t f < <(logs); fail "the merge job did not finish well" "${f[@]}"
  fi
  if ((SECONDS - t_up > timeout_s)); then
    show_jobs; mapfile -t f < <(logs); fail "array and merge not done after ${timeout_s} s (array: ${a})" "${f[@]}"
  fi
  sleep 2
done
t_done=${SECONDS}
a=$(states "${array}")
[[ ${a} == " ${shards} COMPLETED " ]] || { show_jobs; fail "the array's tasks are ${a}, not ${shards} COMPLETED"; }
codes=$({ fields "${array}" ExitCode; fields "${merge}" ExitCode; } | sort -u)
[[ ${codes} == ExitCode=0:0 ]] || { show_jobs; fail "a job exited with a non-zero code (${codes//$'\n'/ })"; }
show_jobs 2>&1 | sed 's/^/  /'
say "the array (${shards} tasks) and the merge job completed $((t_done - t_up)) s after submission"
[[ -f ${OUT}/stall_map.png ]] || fail "the merge job drew no ${OUT}/stall_map.png"

# --- the same study on this machine alone --------------------------------------------------------------
"${offroad}" sweep "${study}" --jobs 2 --out "${tmp}/ref" --quiet
t_ref=${SECONDS}
say "offroad sweep --jobs 2 took $((t_ref - t_done)) s"
if ! cmp "${OUT}/results.csv" "${tmp}/ref/results.csv"; then
  diff "${OUT}/results.csv" "${tmp}/ref/results.csv" | head -n 20 >&2
  fail "the cluster's merged results.csv differs from offroad sweep's"
fi
say "PASSED: the merged results.csv of ${shards} Slurm shards equals offroad sweep --jobs 2 byte for byte ($(wc -l < "${OUT}/results.csv") lines)"
