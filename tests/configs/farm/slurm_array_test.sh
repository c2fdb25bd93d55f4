#!/bin/bash
# configs/farm/slurm-array.sh under a real Slurm: a single-node cluster (munged, slurmctld,
# slurmd) started in a scratch folder, a 4-task array submitted with the script, one task
# requeued while it renders, and the result compared with one `reel render` of the same job:
# pixel-exact frames, and a merged stats.csv with every frame once and the same rows apart
# from the timing columns.
#
#   bash slurm_array_test.sh REEL SOURCE_DIR SCRATCH_DIR
#
# CTest runs it (tests/configs/farm/CMakeLists.txt, label `slurm`). Exit 0: passed; 77: skipped
# because the daemons cannot start here (not root, packages missing, a daemon failed), with the
# reason on one line (under CI=true a skip is a failure: CI has root and the packages); any
# other code: failed, with one line naming what went wrong. Every daemon, job step and reel
# process runs in a PID namespace of its own when the kernel allows one, so none can outlive
# the test even if it is killed; the EXIT trap also stops them in order. Everything it writes
# stays in SCRATCH_DIR, which it keeps for a look afterwards (logs/, slurm/*.log, munge/).
set -euo pipefail

usage="usage: bash slurm_array_test.sh REEL SOURCE_DIR SCRATCH_DIR"
reel=${1:?$usage}
src=${2:?$usage}
scratch=${3:?$usage}

# The job: 16 frames of the demo clip, 4 per task. 480x270 at 16 spp takes about 0.5 s a frame
# on two cores, and twice that with two tasks sharing them: slow enough that the requeue,
# sent as soon as the task's first frame is on disk, lands while it still has frames to render,
# and quick enough for the whole test to take about 40 s.
frames=16
tasks=4
requeued_task=1          # shard 1 of 4 renders frames 1, 5, 9, 13 (round-robin)
first_frame_of_requeued=frame_0001.exr
node=reelnode
# Deadlines (seconds) so that nothing can hang CI; the CTest TIMEOUT is the outer guard.
daemon_deadline=20     # each daemon, to answer
reference_deadline=60  # from the start, for the one-process render
array_deadline=80      # from sbatch to the last task's end

fail() {
    echo "FAIL: $*" >&2
    exit 1
}

# skip REASON [LOG...]: CTest's SKIP_RETURN_CODE, with the reason on one line and then the last
# lines of each daemon log given, so that the cause is in ctest's --output-on-failure. CI runs
# as root with slurm-wlm and munge installed (.ci/install-deps), so there a skip would only
# hide a broken setup: under CI=true it is a failure.
skip() {
    local reason=$1 code=77 word=SKIP log
    shift
    if [[ ${CI:-} == true ]]; then
        code=1 word=FAIL reason="$reason (a skip is a failure under CI=true)"
    fi
    echo "$word: $reason"
    for log; do
        echo "--- last lines of $log:"
        tail -n 15 "$log" 2>/dev/null || echo "(no log)"
    done
    exit "$code"
}

# --- Can the daemons start here at all? ----------------------------------------------------
[[ $(id -u) -eq 0 ]] || skip "not root: slurmd must run as root to start jobs (run ctest as root)"
missing=()
for c in munged munge unmunge slurmctld slurmd sbatch squeue sinfo scontrol scancel; do
    command -v "$c" >/dev/null || missing+=("$c")
done
((${#missing[@]} == 0)) ||
    skip "missing ${missing[*]}: apt-get install --no-install-recommends slurm-wlm munge"
command -v idiff >/dev/null || fail "idiff not found: apt-get install openimageio-tools"
[[ -x $reel ]] || fail "$reel: no reel binary there (build the reel target first)"
[[ -f $src/configs/farm/slurm-array.sh ]] || fail "$src: not a reel source tree"

# --- A PID namespace of our own ------------------------------------------------------------
# slurmstepd and the jobs it starts detach from slurmd, so killing the daemons by pid is not
# enough to leave no process behind. In a new PID namespace this script is pid 1: when it
# exits, however it exits, the kernel kills everything started in there; --kill-child kills it
# (and so the namespace) if unshare itself is killed, as by CTest's timeout. --mount-proc gives
# the namespace its own /proc, which proctrack/linuxproc reads to find a job's processes.
if [[ -z ${REEL_SLURM_TEST_NAMESPACE:-} ]] &&
    unshare --pid --fork --mount-proc --kill-child true 2>/dev/null; then
    export REEL_SLURM_TEST_NAMESPACE=1
    exec unshare --pid --fork --mount-proc --kill-child bash "$0" "$@"
fi
[[ -n ${REEL_SLURM_TEST_NAMESPACE:-} ]] ||
    echo "note: no PID namespace (unshare failed); stopping the daemons by pid only"

# Nothing from a surrounding Slurm job or a user's defaults may leak into ours: SLURM_CONF
# names our cluster, SQUEUE_FORMAT and friends would change the output parsed below.
for v in $(compgen -e); do
    case $v in SLURM_* | SBATCH_* | SQUEUE_* | SINFO_* | SCONTROL_* | SCANCEL_*) unset "$v" ;; esac
done

# --- Scratch folder ------------------------------------------------------------------------
# Only this script's own entries are removed, so a mistyped SCRATCH_DIR loses nothing else.
mkdir -p "$scratch"
scratch=$(cd "$scratch" && pwd)
for entry in munge slurm logs single farm pocl-cache job.yaml; do rm -rf "${scratch:?}/$entry"; done
mkdir -p "$scratch"/{slurm/state,slurm/spool,logs}
# munged refuses a socket folder that others cannot traverse, and a key others can read.
mkdir -m 755 "$scratch/munge"
# PoCL's kernel cache goes here too, not to ~/.cache: the reference render fills it, so the
# array tasks do not compile the kernels four times at once.
export POCL_CACHE_DIR=$scratch/pocl-cache

munge_socket=$scratch/munge/munge.socket
# A Unix socket path has at most 107 bytes (sun_path).
((${#munge_socket} < 108)) ||
    skip "munged cannot bind $munge_socket: longer than a Unix socket path may be (107 bytes)"

# --- Cleanup on every exit path ------------------------------------------------------------
jobid=
overlap_pid=
declare -A daemon_pid=()
cleanup() {
    local rc=$?
    trap - EXIT INT TERM
    [[ -n $overlap_pid ]] && kill "$overlap_pid" 2>/dev/null || true
    # Jobs first, while slurmd is there to stop their steps; then the daemons.
    if [[ -n $jobid ]]; then
        scancel "$jobid" 2>/dev/null || true
        for _ in {1..50}; do
            [[ -z $(squeue -h -j "$jobid" 2>/dev/null) ]] && break
            sleep 0.2
        done
    fi
    local name
    for name in slurmd slurmctld munged; do
        if [[ -n ${daemon_pid[$name]:-} ]]; then kill "${daemon_pid[$name]}" 2>/dev/null || true; fi
    done
    for name in slurmd slurmctld munged; do
        local pid=${daemon_pid[$name]:-}
        [[ -n $pid ]] || continue
        for _ in {1..50}; do
            kill -0 "$pid" 2>/dev/null || break
            sleep 0.1
        done
        kill -KILL "$pid" 2>/dev/null || true
    done
    if [[ -n ${reference_pid:-} ]]; then kill "$reference_pid" 2>/dev/null || true; fi
    exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# start_daemon NAME LOG COMMAND...: runs COMMAND in the foreground mode of the daemon (-F/-D),
# as our child, so that its pid is known and its stderr is its log.
start_daemon() {
    local name=$1 log=$2
    shift 2
    "$@" >"$log" 2>&1 &
    daemon_pid[$name]=$!
}

# wait_until DEADLINE_S NAME COMMAND...: true once COMMAND succeeds; false if the daemon NAME
# died or the deadline passed.
wait_until() {
    local deadline=$((SECONDS + $1)) name=$2
    shift 2
    until "$@" >/dev/null 2>&1; do
        kill -0 "${daemon_pid[$name]}" 2>/dev/null || return 1
        ((SECONDS < deadline)) || return 1
        sleep 0.2
    done
}

# --- The reference: the same job in one process --------------------------------------------
# Rendered while the daemons start; the array must not start before it has filled the PoCL
# cache, and both must not compete for the two cores.
cat >"$scratch/job.yaml" <<EOF
# Written by tests/configs/farm/slurm_array_test.sh.
scene: builtin:demo:detail=0.25
frames: {start: 0, end: $((frames - 1))}
image: {width: 480, height: 270, spp: 16}
output: {dir: farm, preview: false}
EOF
"$reel" render "$scratch/job.yaml" --set output.dir="$scratch/single" \
    >"$scratch/logs/single.log" 2>&1 &
reference_pid=$!

# --- munged --------------------------------------------------------------------------------
# Its own key, socket, pid and seed files: a system munged (if any) is neither used nor
# disturbed. Any 1 KiB of random bytes is a valid key.
head -c 1024 /dev/urandom >"$scratch/munge/munge.key"
chmod 600 "$scratch/munge/munge.key"
start_daemon munged "$scratch/munge/munged.log" munged --foreground \
    --key-file="$scratch/munge/munge.key" --socket="$munge_socket" \
    --pid-file="$scratch/munge/munged.pid" --seed-file="$scratch/munge/munged.seed"
munge_works() { munge -n -S "$munge_socket" | unmunge -S "$munge_socket"; }
wait_until "$daemon_deadline" munged munge_works ||
    skip "munged did not start (socket $munge_socket)" "$scratch/munge/munged.log"

# --- slurm.conf ----------------------------------------------------------------------------
# Two TCP ports nobody listens on, below Linux's ephemeral range (32768 and up), where
# outgoing connections take theirs. The base is random so that two builds running this test at
# once rarely try the same ones; a port taken between this check and the bind shows up as a
# daemon that fails to start.
port_is_free() { ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }
ports=()
for ((p = 20000 + RANDOM % 12000; ${#ports[@]} < 2; p++)); do
    port_is_free "$p" && ports+=("$p")
done
cpus=$(nproc)
export SLURM_CONF=$scratch/slurm/slurm.conf
# No cgroups (proctrack/linuxproc, task/none, no accounting): nothing outside the scratch
# folder is touched, and nothing is enforced, so --mem below only has to fit RealMemory.
# RealMemory is kept small so that any machine has it (more than the node has makes it
# invalid). KillWait is the grace between SIGTERM and SIGKILL: reel finishes its frame.
cat >"$SLURM_CONF" <<EOF
ClusterName=reeltest
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=${ports[0]}
SlurmdPort=${ports[1]}
SlurmUser=root
AuthType=auth/munge
AuthInfo=socket=$munge_socket
StateSaveLocation=$scratch/slurm/state
SlurmdSpoolDir=$scratch/slurm/spool
SlurmctldPidFile=$scratch/slurm/slurmctld.pid
SlurmdPidFile=$scratch/slurm/slurmd.pid
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
MailProg=/bin/true
ReturnToService=2
KillWait=10
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=1000 State=UNKNOWN
PartitionName=reel Nodes=$node Default=YES MaxTime=10 State=UP
EOF

# --- slurmctld and slurmd ------------------------------------------------------------------
# -c: a clean start (no saved state); -N: the node name, so the host name does not matter.
start_daemon slurmctld "$scratch/slurm/slurmctld.log" slurmctld -D -c
wait_until "$daemon_deadline" slurmctld scontrol ping ||
    skip "slurmctld did not start on port ${ports[0]}" "$scratch/slurm/slurmctld.log"
start_daemon slurmd "$scratch/slurm/slurmd.log" slurmd -D -N "$node"
node_idle() { [[ $(sinfo -h -n "$node" -o %T) == idle ]]; }
wait_until "$daemon_deadline" slurmd node_idle ||
    skip "slurmd did not bring node $node to idle (sinfo: $(sinfo -h -n "$node" -o '%T %E' 2>&1))" \
        "$scratch/slurm/slurmd.log" "$scratch/slurm/slurmctld.log"
echo "cluster up: node $node with $cpus CPUs, slurmctld port ${ports[0]}, slurmd port ${ports[1]}"

while kill -0 "$reference_pid" 2>/dev/null; do
    ((SECONDS < reference_deadline)) ||
        fail "the one-process reference render took over $reference_deadline s (log: $scratch/logs/single.log)"
    sleep 0.2
done
wait "$reference_pid" ||
    fail "the one-process reference render failed: $(tail -n 1 "$scratch/logs/single.log")"
reference_pid=
echo "one-process reference rendered ($SECONDS s since the start)"

# --- The array ------------------------------------------------------------------------------
# The script's #SBATCH lines ask for 8 CPUs, 8 GB and 4 hours, which this node and partition do
# not have; command-line options override them. reel takes about 230 MB at this size.
# --open-mode=append: the requeued task's second run adds to its log instead of replacing it,
# so the log shows both runs. REEL (the binary) and POCL_CACHE_DIR reach the tasks through
# sbatch's default --export=ALL.
submitted=$(cd "$scratch" && REEL=$reel sbatch --parsable --array=0-$((tasks - 1)) \
    --cpus-per-task=1 --mem=300M --time=5 --open-mode=append \
    --output="$scratch/logs/reel-%A_%a.log" \
    "$src/configs/farm/slurm-array.sh" "$scratch/job.yaml" 2>"$scratch/logs/sbatch.err") ||
    fail "sbatch refused the array: $(tail -n 1 "$scratch/logs/sbatch.err")"
jobid=${submitted%%;*}
echo "submitted array job $jobid ($tasks tasks, $frames frames)"
array_start=$SECONDS

# task_state TASK: its state (PENDING, RUNNING, COMPLETED, ...) as scontrol reports it, or
# nothing; never fails, so that set -e cannot end the script silently on a bad answer.
task_state() {
    { scontrol show job -o "${jobid}_$1" 2>/dev/null || true; } | grep -o 'JobState=[A-Z_]*' |
        head -n 1 | cut -d= -f2 || true
}
past_deadline() { ((SECONDS - array_start > array_deadline)); }

# --- Requeue one task while it renders ------------------------------------------------------
# Its first frame on disk means it is rendering its second one (frames are written by a thread
# of their own while the loop goes on), with two more to come.
until [[ -e $scratch/farm/$first_frame_of_requeued ]]; do
    past_deadline && fail "task $requeued_task wrote no frame in ${array_deadline} s" \
        "(state $(task_state $requeued_task); log: $scratch/logs/reel-${jobid}_$requeued_task.log)"
    sleep 0.05
done
state=$(task_state $requeued_task)
[[ $state == RUNNING ]] ||
    fail "task $requeued_task is ${state:-unknown to scontrol}, not RUNNING, after its first frame"
scontrol requeue "${jobid}_$requeued_task" || fail "scontrol requeue ${jobid}_$requeued_task failed"
echo "requeued task $requeued_task after its first frame"
# Its old self goes on beside the requeued task, as on a node that Slurm lost but that still
# runs: the same shard with --resume into the same folder, started now, outside Slurm. Frame
# claims must keep the two from rendering a frame twice or losing one.
"$reel" render "$scratch/job.yaml" --shard "$requeued_task/$tasks" --resume \
    >"$scratch/logs/overlap.log" 2>&1 &
overlap_pid=$!
# A requeued job waits two minutes before it may start again (Slurm sets its BeginTime to now +
# 120 s); once it is pending, make it eligible at once.
until [[ $(task_state $requeued_task) == PENDING ]]; do
    past_deadline && fail "requeued task $requeued_task never went back to PENDING"
    sleep 0.1
done
scontrol update JobId="${jobid}_$requeued_task" StartTime=now ||
    fail "cannot reset the begin time of the requeued task ${jobid}_$requeued_task"

# --- Wait for every task --------------------------------------------------------------------
while [[ -n $(squeue -h -j "$jobid" -o %i) ]]; do
    if past_deadline; then
        squeue -j "$jobid" -o '%i %T %r %M' >&2 || true
        fail "the array did not finish within ${array_deadline} s"
    fi
    sleep 0.5
done
array_s=$((SECONDS - array_start))
echo "array done in $array_s s"

# Every task COMPLETED with exit code 0; only the requeued one restarted, once.
for ((t = 0; t < tasks; t++)); do
    info=$(scontrol show job -o "${jobid}_$t") || fail "scontrol knows no task ${jobid}_$t"
    log=$scratch/logs/reel-${jobid}_$t.log
    [[ $info == *" JobState=COMPLETED "* && $info == *" ExitCode=0:0 "* ]] ||
        fail "task $t: $(grep -o 'JobState=[^ ]* Reason=[^ ]*' <<<"$info") $(grep -o 'ExitCode=[^ ]*' <<<"$info"); log: $log"
    restarts=$(grep -o 'Restarts=[0-9]*' <<<"$info" | cut -d= -f2) ||
        fail "task $t: scontrol shows no Restarts= field"
    expected=$((t == requeued_task ? 1 : 0))
    ((restarts == expected)) || fail "task $t restarted $restarts times, expected $expected"
done

# The requeue landed mid-render: reel's first run stopped on SIGTERM with frames left, and the
# second run skipped exactly the frames the first one had rendered and rendered the rest.
log=$scratch/logs/reel-${jobid}_$requeued_task.log
per_task=$((frames / tasks))
interrupted=$(grep -o 'interrupted by SIGTERM: [0-9]* of [0-9]* frames rendered now, [0-9]* left' "$log") ||
    fail "task $requeued_task's first run was not interrupted by SIGTERM with frames left (log: $log)"
read -r first_done first_left < <(sed -E 's/.*: ([0-9]+) of [0-9]+ .*, ([0-9]+) left/\1 \2/' <<<"$interrupted")
second_done=$(grep -o "rendered [0-9]* of $per_task frames" "$log" | tail -n 1 | cut -d' ' -f2) ||
    fail "task $requeued_task's second run printed no summary (log: $log)"
wait "$overlap_pid" || fail "the render overlapping task $requeued_task failed (log: $scratch/logs/overlap.log)"
overlap_pid=
overlap_done=$(grep -o "rendered [0-9]* of $per_task frames" "$scratch/logs/overlap.log" | cut -d' ' -f2) ||
    fail "the render overlapping task $requeued_task printed no summary (log: $scratch/logs/overlap.log)"
# Together the three runs rendered each of the shard's frames exactly once.
rendered_by_all=$(cat "$log" "$scratch/logs/overlap.log" | grep -oE '^frame [0-9]+ \[' | cut -d' ' -f2 | sort -n | tr '\n' ' ')
shard_frames=$(seq "$requeued_task" "$tasks" $((frames - 1)) | tr '\n' ' ')
[[ $rendered_by_all == "$shard_frames" ]] ||
    fail "task $requeued_task's runs and its overlapping old self rendered frames '$rendered_by_all', not each of '$shard_frames' once"
((first_done + second_done + overlap_done == per_task)) ||
    fail "task $requeued_task: $first_done frames before the requeue ($first_left left), $second_done after, $overlap_done by its old self: not $per_task"
echo "task $requeued_task: $first_done frames before the requeue, $second_done after, $overlap_done by its overlapping old self"

# --- The result equals the one-process render -----------------------------------------------
"$reel" stats merge "$scratch/farm" --frames "0-$((frames - 1))" >"$scratch/logs/merge.log" 2>&1 ||
    fail "reel stats merge: $(tail -n 1 "$scratch/logs/merge.log")"

# The same frame files, no leftover temporary ones (.tmp-<pid>), and the same pixels (the EXR
# headers differ: they hold build and trace times).
list_frames() { find "$1" -maxdepth 1 -type f ! -name 'stats*' -printf '%f\n' | LC_ALL=C sort; }
expected_frames=$(for ((f = 0; f < frames; f++)); do printf 'frame_%04d.exr\n' "$f"; done)
[[ $(list_frames "$scratch/single") == "$expected_frames" ]] ||
    fail "the reference render did not write exactly frames 0-$((frames - 1)): $(list_frames "$scratch/single" | tr '\n' ' ')"
[[ $(list_frames "$scratch/farm") == "$expected_frames" ]] ||
    fail "the array did not write exactly frames 0-$((frames - 1)): $(list_frames "$scratch/farm" | tr '\n' ' ')"
for name in $expected_frames; do
    idiff -q -fail 0 -warn 0 "$scratch/single/$name" "$scratch/farm/$name" >/dev/null 2>&1 ||
        fail "$name: the array's pixels differ from the one-process render (idiff $scratch/single/$name $scratch/farm/$name)"
done

# stats.csv: every frame once, in order, and the same rows as the reference once the timing
# columns (*_ms, mrays_per_s) are blanked.
without_timings() {
    awk -F, -v OFS=, 'NR == 1 { for (i = 1; i <= NF; i++) t[i] = ($i ~ /_ms$/ || $i == "mrays_per_s") }
                      { for (i = 1; i <= NF; i++) if (t[i]) $i = "*"; print }' "$1"
}
merged=$scratch/farm/stats.csv
[[ $(tail -n +2 "$merged" | cut -d, -f1) == "$(seq 0 $((frames - 1)))" ]] ||
    fail "$merged does not list frames 0-$((frames - 1)) once each: $(tail -n +2 "$merged" | cut -d, -f1 | tr '\n' ' ')"
diff <(without_timings "$scratch/single/stats.csv") <(without_timings "$merged") >"$scratch/logs/stats.diff" ||
    fail "$merged differs from the one-process stats.csv beyond the timing columns (diff in $scratch/logs/stats.diff)"

echo "PASS: $frames frames from a $tasks-task Slurm array with task $requeued_task requeued equal one process (array $array_s s, whole test $SECONDS s)"
