#!/usr/bin/env bash
# slurm-one-node.sh -- a throw-away one-node Slurm cluster on this machine.
#
# This host (`hostname -s`) is both the controller and the only compute node.
# Every file the cluster writes (slurm.conf, state, spool, logs, pid files,
# the munge socket) lives under a state directory DIR chosen by the caller;
# no system-wide slurm.conf is read or written.
#
# Usage, as a command:
#   scripts/slurm-one-node.sh start DIR      # install if needed, configure, start, wait for idle
#   eval "$(scripts/slurm-one-node.sh env DIR)"   # export SLURM_CONF in your shell
#   scripts/slurm-one-node.sh wait_job JOBID [TIMEOUT_S]
#   scripts/slurm-one-node.sh status DIR
#   scripts/slurm-one-node.sh stop DIR
#
# Usage, sourced (functions only; the caller's shell options are not changed):
#   source scripts/slurm-one-node.sh
#   slurm_one_node start "$DIR"          # also exports SLURM_CONF=$DIR/slurm.conf
#   jid=$(sbatch --parsable --array=0-3 --wrap '...')
#   slurm_one_node wait_job "$jid" 120
#   slurm_one_node stop "$DIR"
#
# Subcommands
#   start DIR   Needs root (or passwordless sudo, used for apt-get only; the
#               daemons themselves need root, so in practice run as root).
#               - apt-get installs slurm-wlm and munge if slurmctld, slurmd or
#                 munged is missing (services are kept from auto-starting by a
#                 temporary /usr/sbin/policy-rc.d if none exists).
#               - creates /etc/munge/munge.key (munge:munge, 0400) only if it
#                 is absent; an existing key is used as is.
#               - writes DIR/slurm.conf (CPUs/sockets/cores/threads and
#                 RealMemory from `slurmd -C`), starts munged as the munge
#                 user on its own socket DIR/munge/munge.socket.2 (slurm.conf
#                 points AuthInfo at it, so a system munged is neither needed
#                 nor disturbed), then slurmctld and slurmd with -f DIR/slurm.conf.
#               - records "NAME PID" lines in DIR/pids and writes DIR/env.
#               - waits up to SLURM_ONE_NODE_TIMEOUT (60) s for `sinfo` to show
#                 the node idle; on any failure prints the log tails, stops
#                 whatever it started and returns non-zero.
#               Refuses to start if DIR/pids exists (already started, or not
#               stopped) or if the slurmctld/slurmd port is already in use.
#               Adds a+x to DIR (munged requires execute permission for all on
#               every directory above its socket; start fails clearly if an
#               ancestor of DIR lacks it).
#   stop DIR    Cancels any jobs still in this cluster's queue, then sends
#               TERM to the pids in DIR/pids (slurmd, slurmctld, munged, in
#               that order), waits up to 15 s each, then KILL. A pid is only
#               signalled if it is still that daemon and its command line
#               names DIR (guards against pid reuse). Removes DIR/pids.
#               Nothing else is touched; DIR itself is left for inspection.
#   wait_job JOBID [TIMEOUT_S]
#               Uses SLURM_CONF (export it first). Polls `squeue -j JOBID
#               -t all -r` every second until every task of the job (one line
#               per array task) is in a final state, or TIMEOUT_S (default
#               300) passes. There is no accounting (no sacct): the final
#               states are still visible because slurm.conf sets
#               MinJobAge=3600. Returns 0 if all tasks are COMPLETED, 1 if any
#               ended otherwise (the states are printed), 2 on timeout or if
#               the job is unknown. The dependent-job case: with
#               DependencyParameters=kill_invalid_depend a job whose afterok
#               dependency failed is cancelled instead of pending forever.
#   status DIR  Prints the recorded pids (alive or not) and `sinfo`.
#   env DIR     Prints `export SLURM_CONF=DIR/slurm.conf` (for eval).
#
# Environment
#   exported by start (when sourced) / printed by env:  SLURM_CONF
#   read: SLURM_ONE_NODE_TIMEOUT (default 60)  seconds to wait for idle
#         SLURM_ONE_NODE_CTLD_PORT (6817), SLURM_ONE_NODE_SLURMD_PORT (6818)
#
# Configuration notes: SlurmUser=root, ProctrackType=proctrack/linuxproc and
# TaskPlugin=task/none (no cgroup plugins: this machine's cgroups are not
# usable by Slurm), SelectType=select/cons_tres with CR_Core, no accounting,
# MpiDefault=none, ReturnToService=2, MaxArraySize=10001. The controller and
# node addresses are 127.0.0.1, so the host name does not have to resolve.

# ----------------------------------------------------------------------------

_s1n_say() { echo "== $*"; }
_s1n_err() { echo "slurm-one-node: error: $*" >&2; }

# Run a command as root: directly if we are root, else through sudo -n.
_s1n_root() {
    if [[ $(id -u) -eq 0 ]]; then
        "$@"
    elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
        sudo -n "$@"
    else
        _s1n_err "need root (or passwordless sudo) to run: $*"
        return 1
    fi
}

_s1n_install() {
    if command -v slurmctld >/dev/null 2>&1 && command -v slurmd >/dev/null 2>&1 \
        && command -v munged >/dev/null 2>&1 && command -v sinfo >/dev/null 2>&1; then
        return 0
    fi
    if [[ $(id -u) -ne 0 ]] && ! { command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; }; then
        _s1n_err "slurm-wlm/munge are not installed and we are neither root nor have passwordless sudo; install them with: apt-get install slurm-wlm munge"
        return 1
    fi
    _s1n_say "installing slurm-wlm and munge with apt-get"
    local made_policy=0 rc=0
    if [[ ! -e /usr/sbin/policy-rc.d ]]; then
        # Keep the packages' postinst from starting system daemons.
        _s1n_root sh -c 'printf "#!/bin/sh\nexit 101\n" > /usr/sbin/policy-rc.d && chmod 755 /usr/sbin/policy-rc.d' || return 1
        made_policy=1
    fi
    local apt=(env DEBIAN_FRONTEND=noninteractive apt-get -y -q install --no-install-recommends slurm-wlm munge)
    if ! _s1n_root "${apt[@]}" >/tmp/slurm-one-node-apt.$$.log 2>&1; then
        _s1n_say "apt-get install failed; running apt-get update and retrying"
        _s1n_root env DEBIAN_FRONTEND=noninteractive apt-get -q update >>/tmp/slurm-one-node-apt.$$.log 2>&1 || true
        _s1n_root "${apt[@]}" >>/tmp/slurm-one-node-apt.$$.log 2>&1 || rc=1
    fi
    if [[ $made_policy -eq 1 ]]; then
        _s1n_root rm -f /usr/sbin/policy-rc.d || true
    fi
    if [[ $rc -ne 0 ]]; then
        tail -n 20 /tmp/slurm-one-node-apt.$$.log >&2 || true
        _s1n_err "apt-get install slurm-wlm munge failed (log: /tmp/slurm-one-node-apt.$$.log)"
        return 1
    fi
    rm -f /tmp/slurm-one-node-apt.$$.log
    if ! command -v slurmctld >/dev/null 2>&1 || ! command -v munged >/dev/null 2>&1; then
        _s1n_err "slurmctld/munged still not found after apt-get install"
        return 1
    fi
}

_s1n_munge_key() {
    local key=/etc/munge/munge.key
    if ! getent passwd munge >/dev/null; then
        _s1n_err "no 'munge' user (is the munge package installed?)"
        return 1
    fi
    if [[ -e $key ]]; then
        return 0
    fi
    _s1n_say "creating $key"
    mkdir -p /etc/munge || return 1
    chown munge:munge /etc/munge && chmod 0700 /etc/munge || return 1
    ( umask 077; dd if=/dev/urandom of="$key" bs=1 count=1024 status=none ) || return 1
    chown munge:munge "$key" && chmod 0400 "$key" || return 1
}

# True if something accepts TCP connections on 127.0.0.1:$1.
_s1n_port_busy() {
    (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null
}

# Prints the pid in file $1 once it exists and names a live process; waits up to $2 s.
_s1n_wait_pidfile() {
    local f=$1 t=$2 i pid
    for ((i = 0; i < t * 10; i++)); do
        if [[ -s $f ]]; then
            pid=$(tr -dc '0-9' <"$f")
            if [[ -n $pid ]] && kill -0 "$pid" 2>/dev/null; then
                echo "$pid"
                return 0
            fi
        fi
        sleep 0.1
    done
    return 1
}

# True if pid $1 is alive (not a zombie), its comm is $2 and its command line
# mentions $3.
_s1n_is_ours() {
    local pid=$1 name=$2 dir=$3 comm cmd
    [[ -r /proc/$pid/comm ]] || return 1
    comm=$(cat "/proc/$pid/comm" 2>/dev/null) || return 1
    [[ $comm == "$name" ]] || return 1
    # A zombie (exited, not yet reaped by init) counts as gone.
    local stat
    stat=$(cat "/proc/$pid/stat" 2>/dev/null) || return 1
    stat=${stat##*) }
    [[ ${stat%% *} != Z ]] || return 1
    cmd=$(tr '\0' ' ' <"/proc/$pid/cmdline" 2>/dev/null) || return 1
    [[ $cmd == *"$dir"* ]]
}

_s1n_logtail() {
    local dir=$1 f
    for f in "$dir/log/munged.log" "$dir/log/slurmctld.log" "$dir/log/slurmd.log"; do
        if [[ -s $f ]]; then
            echo "---- tail $f" >&2
            tail -n 25 "$f" >&2 || true
        fi
    done
}

_s1n_start() {
    local dir=${1:-}
    if [[ -z $dir ]]; then
        _s1n_err "usage: start DIR"
        return 1
    fi
    if [[ $dir =~ [[:space:]] ]]; then
        _s1n_err "DIR must not contain whitespace (it goes into slurm.conf): '$dir'"
        return 1
    fi
    mkdir -p "$dir" || return 1
    dir=$(cd "$dir" && pwd -P) || return 1
    if [[ $dir =~ [[:space:]] ]]; then
        _s1n_err "DIR must not contain whitespace (it goes into slurm.conf): '$dir'"
        return 1
    fi
    if [[ -e $dir/pids ]]; then
        _s1n_err "$dir/pids exists: a cluster was already started in $dir (run 'stop $dir' first)"
        return 1
    fi
    local ctld_port=${SLURM_ONE_NODE_CTLD_PORT:-6817}
    local slurmd_port=${SLURM_ONE_NODE_SLURMD_PORT:-6818}
    local timeout=${SLURM_ONE_NODE_TIMEOUT:-60}
    local p
    for p in "$ctld_port" "$slurmd_port"; do
        if _s1n_port_busy "$p"; then
            _s1n_err "port $p on 127.0.0.1 is already in use (another slurm running?); set SLURM_ONE_NODE_CTLD_PORT/SLURM_ONE_NODE_SLURMD_PORT"
            return 1
        fi
    done

    _s1n_install || return 1
    if [[ $(id -u) -ne 0 ]]; then
        _s1n_err "the daemons (munged via runuser, slurmctld, slurmd with SlurmUser=root) must be started as root"
        return 1
    fi
    _s1n_munge_key || return 1

    local host
    host=$(hostname -s) || return 1
    _s1n_say "state directory $dir, host $host"
    mkdir -p "$dir/state" "$dir/spool" "$dir/log" "$dir/run" "$dir/munge" || return 1
    # munged insists on execute permission for everyone on every directory
    # above its socket: grant it on DIR, and check the ancestors.
    chmod a+x "$dir" || return 1
    local up=$dir
    while [[ $up != / ]]; do
        up=$(dirname "$up")
        if [[ $(( 0$(stat -c %a "$up") & 0111 )) -ne $(( 0111 )) ]]; then
            _s1n_err "munged needs a+x on every directory above its socket, and $up lacks it; choose DIR elsewhere (e.g. mktemp -d)"
            return 1
        fi
    done
    chown munge:munge "$dir/munge" && chmod 0755 "$dir/munge" || return 1
    : >"$dir/pids" || return 1

    # Hardware as slurmd sees it (so the node is not drained for a mismatch).
    local hw cpus sockets cores threads mem
    hw=$(slurmd -C 2>/dev/null | head -n 1) || hw=""
    cpus=$(sed -n 's/.*CPUs=\([0-9]*\).*/\1/p' <<<"$hw")
    sockets=$(sed -n 's/.*SocketsPerBoard=\([0-9]*\).*/\1/p' <<<"$hw")
    cores=$(sed -n 's/.*CoresPerSocket=\([0-9]*\).*/\1/p' <<<"$hw")
    threads=$(sed -n 's/.*ThreadsPerCore=\([0-9]*\).*/\1/p' <<<"$hw")
    mem=$(sed -n 's/.*RealMemory=\([0-9]*\).*/\1/p' <<<"$hw")
    local nodehw
    if [[ -n $cpus && -n $sockets && -n $cores && -n $threads && -n $mem ]]; then
        nodehw="CPUs=$cpus Sockets=$sockets CoresPerSocket=$cores ThreadsPerCore=$threads RealMemory=$mem"
    else
        cpus=$(nproc)
        mem=$(awk '/^MemTotal:/ {print int($2/1024)}' /proc/meminfo)
        nodehw="CPUs=$cpus RealMemory=$mem"
    fi
    _s1n_say "node $host: $nodehw"

    cat >"$dir/slurm.conf" <<EOF || return 1
# Written by scripts/slurm-one-node.sh for a one-node cluster in $dir
ClusterName=onenode
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket.2
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
ReturnToService=2
MaxArraySize=10001
MaxJobCount=100000
MinJobAge=3600
DependencyParameters=kill_invalid_depend
SlurmctldTimeout=30
SlurmdTimeout=60
InactiveLimit=0
KillWait=10
MailProg=/bin/true
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
NodeName=$host NodeAddr=127.0.0.1 $nodehw State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
    echo "export SLURM_CONF=$dir/slurm.conf" >"$dir/env" || return 1

    # From here on, undo everything on failure.
    local pid sock=$dir/munge/munge.socket.2
    _s1n_say "starting munged (user munge, socket $sock)"
    if ! runuser -u munge -- munged \
        --socket="$sock" \
        --key-file=/etc/munge/munge.key \
        --pid-file="$dir/munge/munged.pid" \
        --seed-file="$dir/munge/munged.seed" \
        --log-file="$dir/munge/munged.log"; then
        ln -sf "$dir/munge/munged.log" "$dir/log/munged.log" 2>/dev/null || true
        _s1n_err "munged failed to start"
        _s1n_fail "$dir"
        return 1
    fi
    ln -sf "$dir/munge/munged.log" "$dir/log/munged.log" || true
    if ! pid=$(_s1n_wait_pidfile "$dir/munge/munged.pid" 10); then
        _s1n_err "munged wrote no pid file"
        _s1n_fail "$dir"
        return 1
    fi
    echo "munged $pid" >>"$dir/pids"
    if ! munge -n -S "$sock" | unmunge -S "$sock" >/dev/null; then
        _s1n_err "munge -n | unmunge failed on $sock"
        _s1n_fail "$dir"
        return 1
    fi

    _s1n_say "starting slurmctld"
    if ! slurmctld -c -f "$dir/slurm.conf" || ! pid=$(_s1n_wait_pidfile "$dir/run/slurmctld.pid" 15); then
        _s1n_err "slurmctld failed to start"
        _s1n_fail "$dir"
        return 1
    fi
    echo "slurmctld $pid" >>"$dir/pids"

    _s1n_say "starting slurmd"
    if ! slurmd -c -f "$dir/slurm.conf" || ! pid=$(_s1n_wait_pidfile "$dir/run/slurmd.pid" 15); then
        _s1n_err "slurmd failed to start"
        _s1n_fail "$dir"
        return 1
    fi
    echo "slurmd $pid" >>"$dir/pids"

    _s1n_say "waiting up to ${timeout}s for $host to be idle"
    local state="" i
    for ((i = 0; i < timeout * 2; i++)); do
        state=$(SLURM_CONF=$dir/slurm.conf sinfo -h -N -n "$host" -o %T 2>/dev/null | head -n 1) || state=""
        [[ $state == idle ]] && break
        sleep 0.5
    done
    if [[ $state != idle ]]; then
        _s1n_err "node $host not idle after ${timeout}s (state: '${state:-none}')"
        _s1n_fail "$dir"
        return 1
    fi
    export SLURM_CONF=$dir/slurm.conf
    _s1n_say "cluster up: export SLURM_CONF=$dir/slurm.conf (pids in $dir/pids)"
}

# On a failed start: show the logs, catch a daemon that forked before
# writing its pid file, and stop everything recorded.
_s1n_fail() {
    local dir=$1 name pid
    _s1n_logtail "$dir"
    for name in slurmctld slurmd; do
        if ! grep -q "^$name " "$dir/pids" 2>/dev/null; then
            for pid in $(pgrep -x "$name" 2>/dev/null || true); do
                if _s1n_is_ours "$pid" "$name" "$dir"; then
                    echo "$name $pid" >>"$dir/pids"
                fi
            done
        fi
    done
    _s1n_stop "$dir" || true
}

_s1n_stop() {
    local dir=${1:-}
    if [[ -z $dir ]]; then
        _s1n_err "usage: stop DIR"
        return 1
    fi
    dir=$(cd "$dir" 2>/dev/null && pwd -P) || { _s1n_err "no such directory: $1"; return 1; }
    if [[ ! -f $dir/pids ]]; then
        _s1n_say "nothing to stop in $dir (no pids file)"
        return 0
    fi
    local name pid i rc=0 jobs
    # Jobs still queued or running would leave slurmstepd processes behind.
    if grep -q '^slurmctld ' "$dir/pids" && [[ -f $dir/slurm.conf ]]; then
        jobs=$(SLURM_CONF=$dir/slurm.conf timeout 10 squeue -h -o %A 2>/dev/null || true)
        if [[ -n $jobs ]]; then
            _s1n_say "cancelling jobs still queued: $(echo $jobs)"
            SLURM_CONF=$dir/slurm.conf timeout 10 scancel $jobs 2>/dev/null || true
            for ((i = 0; i < 30; i++)); do
                jobs=$(SLURM_CONF=$dir/slurm.conf timeout 10 squeue -h -o %A 2>/dev/null || true)
                [[ -z $jobs ]] && break
                sleep 0.5
            done
        fi
    fi
    for name in slurmd slurmctld munged; do
        while read -r n pid; do
            [[ $n == "$name" && -n $pid ]] || continue
            if ! _s1n_is_ours "$pid" "$name" "$dir"; then
                _s1n_say "$name (pid $pid) is not running"
                continue
            fi
            _s1n_say "stopping $name (pid $pid)"
            kill -TERM "$pid" 2>/dev/null || true
            for ((i = 0; i < 150; i++)); do
                _s1n_is_ours "$pid" "$name" "$dir" || break
                sleep 0.1
            done
            if _s1n_is_ours "$pid" "$name" "$dir"; then
                _s1n_say "$name (pid $pid) ignored TERM; sending KILL"
                kill -KILL "$pid" 2>/dev/null || true
                sleep 0.5
                if _s1n_is_ours "$pid" "$name" "$dir"; then
                    _s1n_err "$name (pid $pid) still alive after KILL"
                    rc=1
                fi
            fi
        done <"$dir/pids"
    done
    if [[ $rc -eq 0 ]]; then
        rm -f "$dir/pids"
        _s1n_say "stopped"
    fi
    return $rc
}

_s1n_status() {
    local dir=${1:-}
    [[ -n $dir && -f $dir/pids ]] || { _s1n_say "no cluster recorded in ${dir:-?}"; return 1; }
    dir=$(cd "$dir" && pwd -P) || return 1
    local n pid
    while read -r n pid; do
        if _s1n_is_ours "$pid" "$n" "$dir"; then echo "$n $pid running"; else echo "$n $pid gone"; fi
    done <"$dir/pids"
    SLURM_CONF=$dir/slurm.conf sinfo || true
}

_s1n_wait_job() {
    local job=${1:-} timeout=${2:-300}
    if [[ -z $job ]]; then
        _s1n_err "usage: wait_job JOBID [TIMEOUT_S]"
        return 2
    fi
    if [[ -z ${SLURM_CONF:-} ]]; then
        _s1n_err "SLURM_CONF is not set (eval \"\$(slurm-one-node.sh env DIR)\")"
        return 2
    fi
    job=${job%%;*}   # accept `sbatch --parsable` output "ID;cluster"
    local out states pending i
    local final='^(COMPLETED|FAILED|CANCELLED|TIMEOUT|NODE_FAIL|PREEMPTED|OUT_OF_MEMORY|BOOT_FAIL|DEADLINE)'
    for ((i = 0; ; i++)); do
        if ! out=$(squeue -h -r -t all -j "$job" -o '%i %T %r' 2>&1); then
            _s1n_err "squeue -j $job: $out"
            return 2
        fi
        if [[ -z $out ]]; then
            _s1n_err "job $job is not known to the controller"
            return 2
        fi
        pending=$(awk -v re="$final" '$2 !~ re' <<<"$out")
        [[ -z $pending ]] && break
        if ((i >= timeout)); then
            _s1n_err "job $job not finished after ${timeout}s:"
            echo "$pending" >&2
            return 2
        fi
        sleep 1
    done
    states=$(awk '$2 != "COMPLETED"' <<<"$out")
    if [[ -n $states ]]; then
        _s1n_say "job $job finished with failures:"
        echo "$states"
        return 1
    fi
    _s1n_say "job $job completed ($(wc -l <<<"$out") task(s))"
}

# Single entry point for sourced use: slurm_one_node SUBCOMMAND ARGS...
slurm_one_node() {
    local cmd=${1:-}
    shift || true
    case $cmd in
        start) _s1n_start "$@" ;;
        stop) _s1n_stop "$@" ;;
        wait_job) _s1n_wait_job "$@" ;;
        status) _s1n_status "$@" ;;
        env)
            local d
            d=$(cd "${1:?usage: env DIR}" && pwd -P) || return 1
            echo "export SLURM_CONF=$d/slurm.conf"
            ;;
        *)
            echo "usage: slurm-one-node.sh {start DIR|stop DIR|wait_job JOBID [TIMEOUT_S]|status DIR|env DIR}" >&2
            return 2
            ;;
    esac
}

if [[ ${BASH_SOURCE[0]} == "$0" ]]; then
    set -euo pipefail
    slurm_one_node "$@"
fi
