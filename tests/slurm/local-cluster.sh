#!/usr/bin/env bash
# A single-node Slurm cluster on 127.0.0.1, entirely inside one scratch folder: its own munge
# key and socket, slurm.conf, state and spool folders, logs and pid files. The farm test
# (tests/slurm/CMakeLists.txt) starts it as a CTest fixture and stops it afterwards.
#
#   local-cluster.sh start DIR   # prints nothing on success; DIR/env sets SLURM_CONF for clients
#   local-cluster.sh stop DIR    # cancels every job, stops the daemons, waits until they are gone
#
# Built for a container where the tests run as root without systemd: no cgroups (proctrack/pgid,
# task/none), no accounting database, daemons started directly from Debian's slurm-wlm and munge
# packages (scripts/setup.sh installs them). When a daemon does not come up, `start` exits 1
# with the daemon's log, so the test fails with the reason rather than skipping.
set -euo pipefail

usage() {
    echo "usage: local-cluster.sh start|stop DIR" >&2
    exit 2
}
[ $# -eq 2 ] || usage
action=$1
dir=$(realpath -m "$2")

fail() {
    echo "local-cluster: $*" >&2
    exit 1
}

# The last lines of each daemon's log, for an error message.
show_logs() {
    for log in "$dir"/log/*.log; do
        [ -f "$log" ] || continue
        echo "---- $log (last 15 lines)" >&2
        tail -n 15 "$log" >&2
    done
}

# A start that failed half-way: the logs, then whatever did start is stopped again.
given_up() {
    show_logs
    stop
    fail "$@"
}

pid_alive() { [ -f "$1" ] && kill -0 "$(cat "$1")" 2>/dev/null; }

# Stops the daemons whose pid files are given, together (each takes about 2 s to exit), and
# waits up to 10 s for them; SIGKILL after that.
stop_daemons() {
    local pidfile pids=()
    for pidfile in "$@"; do
        if pid_alive "$pidfile"; then
            pids+=("$(cat "$pidfile")")
            kill -TERM "${pids[-1]}" 2>/dev/null || true
        fi
    done
    for pid in "${pids[@]}"; do
        for _ in $(seq 100); do
            kill -0 "$pid" 2>/dev/null || break
            sleep 0.1
        done
        kill -0 "$pid" 2>/dev/null && kill -KILL "$pid" 2>/dev/null
    done
    rm -f "$@"
}

# A TCP port on 127.0.0.1 that nothing listens on, starting the search at $1.
free_port() {
    local port=$1
    while (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null; do
        port=$((port + 1))
    done
    echo "$port"
}

start() {
    for program in munged slurmctld slurmd sbatch scontrol; do
        command -v "$program" >/dev/null ||
            fail "$program is not installed (scripts/setup.sh installs munge, slurmctld, slurmd" \
                "and slurm-client)"
    done
    if [ -e "$dir" ]; then
        [ -f "$dir/slurmctld.pid" ] && pid_alive "$dir/slurmctld.pid" &&
            fail "a cluster is already running in $dir (stop it first)"
        rm -rf "$dir"
    fi
    mkdir -p "$dir"/{munge,state,spool,log}
    # A Unix socket's path has at most 107 bytes: a deep build folder gets a short one in /tmp.
    local socket_dir=$dir/munge
    if [ ${#socket_dir} -gt 90 ]; then
        socket_dir=$(mktemp -d /tmp/penumbra-munge.XXXXXX)
        echo "$socket_dir" >"$dir/socket-dir"
    fi
    local socket=$socket_dir/socket
    # munged refuses a key or socket folder that others can write to.
    chmod 700 "$dir" "$dir/munge"
    dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
    chmod 400 "$dir/munge/munge.key"
    munged --force --socket="$socket" --key-file="$dir/munge/munge.key" \
        --pid-file="$dir/munge.pid" --seed-file="$dir/munge/seed" \
        --log-file="$dir/log/munged.log" ||
        given_up "munged did not start"

    # Ports from one derived from the folder, so two build trees rarely collide.
    local base=$((20000 + $(cksum <<<"$dir" | cut -d' ' -f1) % 20000))
    local ctld_port slurmd_port
    ctld_port=$(free_port "$base")
    slurmd_port=$(free_port $((ctld_port + 1)))
    local cpus
    cpus=$(nproc)
    cat >"$dir/slurm.conf" <<EOF
# Written by tests/slurm/local-cluster.sh: a one-node cluster for tests, nothing outside $dir.
ClusterName=penumbra-test
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket,cred_expire=5
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool/%n
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/pgid
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SwitchType=switch/none
MpiDefault=none
LaunchParameters=use_interactive_step
SchedulerType=sched/builtin
SchedulerParameters=sched_interval=1,sched_min_interval=100000
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
JobRequeue=1
MinJobAge=600
KillWait=5
InactiveLimit=0
MailProg=/bin/true
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP OverSubscribe=NO
EOF
    echo "export SLURM_CONF=$dir/slurm.conf" >"$dir/env"
    export SLURM_CONF="$dir/slurm.conf"

    slurmctld -i -f "$SLURM_CONF" || given_up "slurmctld did not start"
    slurmd -N localhost -f "$SLURM_CONF" || given_up "slurmd did not start"
    # Up when the node reports idle (slurmd registered with slurmctld); 30 s at most.
    for _ in $(seq 150); do
        if state=$(sinfo -h -N -o '%t' 2>/dev/null) && [ "$state" = idle ]; then
            return 0
        fi
        sleep 0.2
    done
    given_up "the node did not become idle within 30 s (sinfo says '${state:-nothing}')"
}

stop() {
    [ -d "$dir" ] || return 0
    export SLURM_CONF="$dir/slurm.conf"
    if pid_alive "$dir/slurmctld.pid"; then
        scancel --full --quiet --user="$(id -un)" 2>/dev/null || true
        # The jobs' processes end before slurmd does (KillWait=5 s, then SIGKILL).
        for _ in $(seq 100); do
            [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break
            sleep 0.1
        done
    fi
    stop_daemons "$dir/slurmd.pid" "$dir/slurmctld.pid"
    stop_daemons "$dir/munge.pid" # last: slurmd and slurmctld talk through it until they end
    if [ -f "$dir/socket-dir" ]; then
        rm -rf "$(cat "$dir/socket-dir")"
        rm -f "$dir/socket-dir"
    fi
}

case "$action" in
start) start ;;
stop) stop ;;
*) usage ;;
esac
