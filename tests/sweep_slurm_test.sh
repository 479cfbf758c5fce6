#!/bin/sh
# apex sweep on a real one-node Slurm cluster (Debian's slurmctld, slurmd and munge), started here in a temporary
# folder with its own slurm.conf, munge key and ports, and stopped by PID at the end, also on failure. Skipped
# (exit code 77) where no cluster can be started: packages missing, not root, the node never becomes idle.
# Contracts checked (docs/studies.md):
#   1. a plan run as Slurm job arrays (--backend slurm, waiting for them; two arrays, as the test's MaxArraySize
#      is 2) gathers to the table of a plain local `apex sweep` of the same cases, byte for byte, a case whose
#      maneuver does not finish included (the lock steering.max_steer_deg = 0.5, near its allowed edge of 0,
#      cannot hold the 40 m circle): it is listed and the exit code is 1;
#   2. a re-run on Slurm submits only the case without a result, and that case, past its per-case limit
#      (--case-timeout-s 0.1, enforced by the case command itself), is listed as timed out, its row nan;
#   3. Slurm's own time limit (--time 1 on a case that runs for hours, submitted with --no-wait at the start so
#      its minute overlaps the rest) is reported as timed out by --gather, from the case's slurm.out.
set -eu
apex="$1"
src="$2"
skip() { echo "SKIP: $*"; exit 77; }
fail() { echo "FAIL: $*"; exit 1; }
[ "$(id -u)" = 0 ] || skip "starting slurmd and munged needs root"
PATH="$PATH:/usr/sbin:/sbin"
for p in slurmctld slurmd munged sbatch squeue sinfo scancel; do
  command -v "$p" > /dev/null 2>&1 || skip "$p not installed (apt-get install slurmctld slurmd slurm-client munge)"
done
# In /tmp, not the build folder's TMPDIR: munge and slurm keep Unix sockets here (108-byte path limit).
t=$(mktemp -d /tmp/apex_slurm.XXXXXX)
chmod 711 "$t"
pids=""
stop_cluster() {
  rc=$?
  if [ -n "${SLURM_CONF:-}" ]; then
    scancel --quiet --full --user root 2> /dev/null || true
    i=0; while [ $i -lt 20 ] && [ -n "$(squeue -h 2> /dev/null)" ]; do sleep 0.5; i=$((i + 1)); done
  fi
  # The watchdog and its sleep (its only child).
  [ -n "${watchdog:-}" ] && { pkill -P "$watchdog" 2> /dev/null || true; kill "$watchdog" 2> /dev/null || true; }
  for p in $pids; do kill "$p" 2> /dev/null || true; done
  for p in $pids; do
    i=0; while [ $i -lt 20 ] && kill -0 "$p" 2> /dev/null; do sleep 0.25; i=$((i + 1)); done
    kill -9 "$p" 2> /dev/null || true
  done
  if [ -f "$t/munged.pid" ]; then  # munged writes its seed file as it stops: wait for it before removing $t
    m=$(cat "$t/munged.pid")
    kill "$m" 2> /dev/null || true
    i=0  # gone, or a zombie (daemonized, its parent may not reap it)
    while [ $i -lt 20 ] && kill -0 "$m" 2> /dev/null && [ "$(cut -d' ' -f3 "/proc/$m/stat" 2> /dev/null)" != Z ]; do
      sleep 0.25; i=$((i + 1))
    done
  fi
  if [ "$rc" != 0 ] && [ "$rc" != 77 ]; then
    for f in "$t"/slurmctld.log "$t"/slurmd.log; do [ -f "$f" ] && { echo "== $f"; tail -n 20 "$f"; }; done
  fi
  rm -rf "$t" 2> /dev/null || { sleep 1; rm -rf "$t" || true; }
  exit "$rc"
}
trap stop_cluster EXIT
trap 'exit 1' INT TERM

# munge with its own key and socket, so the test neither needs nor disturbs a munge of the machine.
dd if=/dev/urandom of="$t/munge.key" bs=1024 count=1 2> /dev/null
chmod 400 "$t/munge.key"
munged --force --socket="$t/munge.sock" --key-file="$t/munge.key" --pid-file="$t/munged.pid" \
  --log-file="$t/munged.log" --seed-file="$t/munged.seed" || skip "munged does not start"

host=$(hostname -s)
cpus=$(nproc)
# Ports from the process id, away from Slurm's 6817/6818, so a real cluster on this machine is not in the way.
port=$((20000 + ($$ % 20000)))
mkdir -p "$t/state" "$t/spool"
cat > "$t/slurm.conf" << EOF
ClusterName=apextest
SlurmctldHost=$host
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
AuthType=auth/munge
AuthInfo=socket=$t/munge.sock
StateSaveLocation=$t/state
SlurmdSpoolDir=$t/spool
SlurmctldPidFile=$t/slurmctld.pid
SlurmdPidFile=$t/slurmd.pid
SlurmctldLogFile=$t/slurmctld.log
SlurmdLogFile=$t/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
ReturnToService=2
MpiDefault=none
MailProg=/bin/true
KillWait=5
MaxArraySize=2
OverTimeLimit=0
NodeName=$host CPUs=$cpus RealMemory=1000 State=UNKNOWN
PartitionName=apextest Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$t/slurm.conf"
slurmctld -D > "$t/slurmctld.stdout" 2>&1 &
pids="$pids $!"
slurmd -D > "$t/slurmd.stdout" 2>&1 &
pids="$pids $!"
# Should this script itself be killed (SIGKILL, where no trap runs), the daemons go 5 minutes after the start.
( sleep 300; kill $pids "$(cat "$t/munged.pid")" ) > /dev/null 2>&1 < /dev/null &
watchdog=$!
i=0
until [ "$(sinfo -h -o %T 2> /dev/null)" = idle ]; do
  i=$((i + 1))
  [ $i -le 60 ] || { tail -n 5 "$t/slurmctld.log" "$t/slurmd.log" 2> /dev/null; skip "the node did not become idle in 30 s"; }
  sleep 0.5
done

# 3, started first: a parked car for 100000 s at 1 kHz, under a one-minute limit.
printf '[[keyframe]]\ntime_s = 0\nthrottle = 0\ngear = "N"\n' > "$t/parked.toml"
printf 'name = "parked"\nground = "flat"\n[sim]\nrate_hz = 1000\n[maneuver]\ntype = "inputs"\ninputs = "parked.toml"\nduration_s = 100000\n' \
  > "$t/long.toml"
"$apex" sweep "$t/long.toml" --set chassis.cg_height_m=0.45 --plan "$t/long" > /dev/null
"$apex" sweep --run "$t/long" --backend slurm --time 1 --no-wait > "$t/long_run.txt" || fail "--no-wait: exit code $?"
long_job=$(sed -n 's/^job \([0-9]*\) submitted.*/\1/p' "$t/long_run.txt")
[ -n "$long_job" ] || fail "--no-wait printed no job id: $(cat "$t/long_run.txt")"

# 1. the reference, here; then the plan on Slurm.
scenario="$src/scenarios/steady_state_circle.toml"
set1="--set steering.max_steer_deg=30,20,0.5"
rc=0; "$apex" sweep "$scenario" $set1 --jobs 1 --out "$t/local.csv" > "$t/local.txt" 2> /dev/null || rc=$?
[ "$rc" = 1 ] || fail "local sweep with a case that cannot finish: exit code $rc, expected 1"
"$apex" sweep "$scenario" $set1 --plan "$t/plan" > /dev/null
rc=0; "$apex" sweep --run "$t/plan" --backend slurm --max-running 1 --time 10 > "$t/run1.txt" || rc=$?
[ "$rc" = 1 ] || fail "--run on Slurm with a case that cannot finish: exit code $rc, expected 1"
# MaxArraySize=2 (task ids 0 and 1): the 3 cases go as two arrays, the second after the first.
grep -q '3 case(s) as 2 Slurm job array(s)' "$t/run1.txt" || fail "not split at MaxArraySize: $(cat "$t/run1.txt")"
grep -q '^job [0-9]*, [0-9]* ended' "$t/run1.txt" || fail "--run did not wait for the arrays: $(cat "$t/run1.txt")"
[ -f "$t/plan/case_0002/slurm.out" ] || fail "no slurm.out in the case folder"
rc=0; "$apex" sweep --gather "$t/plan" --out "$t/gather.csv" > "$t/gather.txt" 2> /dev/null || rc=$?
[ "$rc" = 1 ] || fail "--gather with a case that did not finish: exit code $rc, expected 1"
cmp "$t/local.csv" "$t/gather.csv" || fail "the Slurm table differs from the local sweep's"
tail -n +2 "$t/local.txt" | sed '$d' | grep -v '^  case' > "$t/local.table"
tail -n +2 "$t/gather.txt" | sed '$d' | grep -v '^  case' > "$t/gather.table"
cmp "$t/local.table" "$t/gather.table" || { diff "$t/local.table" "$t/gather.table"; fail "printed tables differ"; }
grep -q 'case_0002 (steering.max_steer_deg=0.5): did not finish: ' "$t/gather.txt" ||
  fail "the unfinished case is not listed: $(cat "$t/gather.txt")"

# 2. case_0001's result lost; the re-run submits it alone, under a 0.1 s limit it cannot meet (it takes about 1 s).
rm "$t/plan/case_0001/result.tsv"
keep=$(stat -c %i "$t/plan/case_0000/result.tsv")
rc=0; "$apex" sweep --run "$t/plan" --backend slurm --case-timeout-s 0.1 > "$t/run2.txt" || rc=$?
[ "$rc" = 1 ] || fail "re-run with a timed-out case: exit code $rc"
grep -q '3 cases: 2 with a result, 1 to run' "$t/run2.txt" || fail "re-run picked: $(head -n 1 "$t/run2.txt")"
[ "$(stat -c %i "$t/plan/case_0000/result.tsv")" = "$keep" ] || fail "the re-run redid a case that had its result"
rc=0; "$apex" sweep --gather "$t/plan" --out "$t/gather2.csv" > "$t/gather2.txt" 2> /dev/null || rc=$?
[ "$rc" = 1 ] || fail "--gather with a timed-out case: exit code $rc"
grep -q 'case_0001 (steering.max_steer_deg=20): timed out: after 0.1 s' "$t/gather2.txt" ||
  fail "the timed-out case is not listed: $(cat "$t/gather2.txt")"
# Expected: the local table with case 1's results (CSV line 3, every column after the parameter) nan.
awk -F, -v OFS=, 'NR == 3 { for (i = 2; i <= NF; i++) $i = "nan" } { print }' "$t/local.csv" > "$t/expected.csv"
cmp "$t/expected.csv" "$t/gather2.csv" || fail "table with a timed-out case: $(diff "$t/expected.csv" "$t/gather2.csv")"

# 3. Slurm's time limit: the job ends within KillWait after slurmctld's check (every 30 s) past the minute.
i=0
while [ -n "$(squeue -h -j "$long_job" 2> /dev/null)" ]; do
  i=$((i + 1))
  [ $i -le 150 ] || fail "job $long_job still running after its time limit"
  sleep 1
done
rc=0; "$apex" sweep --gather "$t/long" --out "$t/long.csv" > "$t/long.txt" 2> /dev/null || rc=$?
[ "$rc" = 1 ] || fail "--gather of a case past Slurm's time limit: exit code $rc"
grep -q 'case_0000 (chassis.cg_height_m=0.45): timed out: Slurm time limit' "$t/long.txt" ||
  fail "Slurm's time limit not reported: $(cat "$t/long.txt"; cat "$t/long/case_0000/slurm.out")"
echo "Slurm job arrays: the local sweep's table; the unfinished, the timed-out and the time-limited case listed"
