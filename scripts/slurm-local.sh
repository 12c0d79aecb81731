#!/usr/bin/env bash
# Opt-in (not in CI): starts a single-node Slurm on this machine (Debian's slurm-wlm and munge, for
# localhost, as root), runs doc/sweep.md's job-array example end to end (scripts/sweep-array.sbatch: 4
# shards of a sweep, then a merge job that depends on them), checks that the merged sweep equals an
# unsharded one, and stops the daemons it started.
#   sudo bash scripts/slurm-local.sh [WORKDIR]      (default: build/slurm-local)
# Needs build/release (scripts/build.sh release); installs it into WORKDIR/prefix and runs the installed
# command from PATH, as a cluster would, with an array that starts at 1.
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$PWD
clusterlab=$repo/build/release/harness/clusterlab
work=$(realpath -m "${1:-build/slurm-local}")
[ "$(id -u)" -eq 0 ] || { echo "slurm-local: run as root (it installs packages and starts daemons)" >&2; exit 1; }
[ -x "$clusterlab" ] || { echo "slurm-local: build first: bash scripts/build.sh release" >&2; exit 1; }
# (the built binary is only checked for; the jobs run the installed one)

for p in slurm-wlm munge jq; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ -n "${missing[*]:-}" ]; then
  echo "slurm-local: installing ${missing[*]}"
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" > /dev/null
fi

rm -rf "$work" && mkdir -p "$work"/{spool/ctld,spool/d,log,run,sweep}
host=$(hostname -s)
export SLURM_CONF=$work/slurm.conf
cat > "$SLURM_CONF" <<CONF
ClusterName=clusterlab-local
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
AuthType=auth/munge
StateSaveLocation=$work/spool/ctld
SlurmdSpoolDir=$work/spool/d
SlurmctldPidFile=$work/run/slurmctld.pid
SlurmdPidFile=$work/run/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=$(awk '/^MemTotal:/ {print int($2 / 1024)}' /proc/meminfo) State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF

# munge: a key of our own, a daemon of our own on its own socket.
mkdir -p "$work/munge" && chown munge: "$work/munge" && chmod 755 "$work/munge"  # the socket lives here
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chown munge: "$work/munge/munge.key" && chmod 400 "$work/munge/munge.key"
socket=$work/munge/munge.socket
runuser -u munge -- munged --key-file="$work/munge/munge.key" --socket="$socket" \
  --pid-file="$work/munge/munged.pid" --log-file="$work/munge/munged.log" --seed-file="$work/munge/seed"
# Slurm's munge plugin takes the socket from AuthInfo.
sed -i "s|^AuthType=auth/munge|AuthType=auth/munge\nAuthInfo=socket=$socket|" "$SLURM_CONF"

# Stops the daemons this script started, by their pid files, and waits until they are gone.
stop() {
  local pids=()
  for pidfile in "$work/run/slurmd.pid" "$work/run/slurmctld.pid" "$work/munge/munged.pid"; do
    [ -s "$pidfile" ] && pids+=("$(cat "$pidfile")")
  done
  [ ${#pids[@]} -eq 0 ] && return 0
  kill "${pids[@]}" 2> /dev/null || true
  for _ in $(seq 1 100); do
    local alive=0
    for pid in "${pids[@]}"; do kill -0 "$pid" 2> /dev/null && alive=1; done
    [ "$alive" -eq 0 ] && break
    sleep 0.1
  done
  echo "slurm-local: stopped munged, slurmctld and slurmd"
}
trap stop EXIT
slurmctld
slurmd
for _ in $(seq 1 60); do
  sinfo -h -o %T 2> /dev/null | grep -qE '^(idle|mixed|allocated)' && break
  sleep 1
done
echo "slurm-local: $(sinfo -h -o '%P %D node(s) %T, %c CPUs' )"

# doc/sweep.md's example: the job array, then the merge as a job that depends on it.
grid=(--scene terrain --triangles 20000 --width 64 --height 48 --ao-samples 2 --method clusterlib,morton
      --underfill 0,0.25,1 --overlap 0,1 --no-images)
cmake --install "$repo/build/release" --prefix "$work/prefix" > /dev/null
export PATH=$work/prefix/bin:$PATH
unset CLUSTERLAB
clusterlab=clusterlab  # from PATH, as the job script takes it
cd "$work/sweep"
jobid=$(sbatch --parsable --export=ALL --array=1-4 "$work/prefix/share/clusterlab/sweep-array.sbatch" "$work/sweep/out" \
          "${grid[@]}")
echo "slurm-local: submitted array job $jobid"
sbatch --parsable --wait --dependency=afterok:"$jobid" --output="$work/sweep/merge.out" \
  --wrap "$clusterlab merge $work/sweep/out/shard-* --out $work/sweep/out/all" > /dev/null
sacct > /dev/null 2>&1 || true
echo "slurm-local: the array's task logs:"
for f in "$work"/sweep/slurm-"$jobid"_*.out; do echo "--- $(basename "$f")"; cat "$f"; done
echo "--- merge.out"; cat "$work/sweep/merge.out"

# The merged sweep against an unsharded one, timing fields aside.
"$clusterlab" sweep "${grid[@]}" --out "$work/sweep/whole" > /dev/null
strip='del(.clustering_seconds, .primary_mrays_flat, .ao_mrays_flat, .primary_mrays_two_level,
           .ao_mrays_two_level, .primary_ratio, .ao_ratio, .build, .spread, .load)'
if diff <(jq -cS "$strip" "$work/sweep/whole/points.jsonl") <(jq -cS "$strip" "$work/sweep/out/all/points.jsonl") > /dev/null; then
  echo "slurm-local: OK: 4 array tasks merged equal the unsharded sweep ($(wc -l < "$work/sweep/out/all/points.jsonl") points)"
else
  echo "slurm-local: FAILED: the merged sweep differs from the unsharded one" >&2
  exit 1
fi
