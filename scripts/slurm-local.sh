#!/usr/bin/env bash
# A one-node Slurm cluster on loopback, for tests and for trying `sweep slurm` locally.
#
#   scripts/slurm-local.sh install      apt-get install munge + slurm (idempotent, as root)
#   scripts/slurm-local.sh start DIR    write config into DIR, start munged, slurmctld, slurmd,
#                                       wait until the node is idle; prints the env line
#   scripts/slurm-local.sh env DIR      print `export SLURM_CONF=...` for a started DIR
#   scripts/slurm-local.sh stop DIR     cancel jobs, stop the three daemons by their pid files
#   scripts/slurm-local.sh logs DIR     print the daemons' logs
#
# There is no systemd here: the daemons are started by hand, in the foreground of nothing,
# with every path (state, spool, pid files, logs, munge socket) inside DIR, so several
# clusters can coexist and nothing under /etc or /run is touched by `start`.
#
# Environment:
#   SLURM_LOCAL_PORT     slurmctld port (slurmd uses PORT+1); default: a free one in 20000-29999
#   SLURM_LOCAL_TIMEOUT  seconds to wait for the node to become idle (default 60)
set -euo pipefail

# The daemons live in /usr/sbin, which a non-login root shell may lack on its PATH.
export PATH="$PATH:/usr/sbin:/sbin"

readonly PACKAGES=(munge slurmctld slurmd slurm-client)
readonly BINARIES=(munged slurmctld slurmd sbatch squeue sinfo scontrol scancel)

die() {
    echo "slurm-local: $*" >&2
    exit 1
}

log() { echo "slurm-local: $*" >&2; }

# --- install -----------------------------------------------------------------------------

missing_binaries() {
    local b
    for b in "${BINARIES[@]}"; do
        command -v "$b" >/dev/null 2>&1 || echo "$b"
    done
}

cmd_install() {
    [[ $(id -u) -eq 0 ]] || die "install must run as root (apt-get)"
    if [[ -z "$(missing_binaries)" ]]; then
        log "munge and slurm already installed"
        return 0
    fi
    local t0=$SECONDS policy=/usr/sbin/policy-rc.d backup=""
    # Package post-install scripts would try to start the daemons; policy-rc.d exit 101
    # forbids it. Restore whatever policy was there before, even on failure.
    if [[ -e $policy ]]; then
        backup=$(mktemp)
        cp -p "$policy" "$backup"
    fi
    # shellcheck disable=SC2064  # expand now: the trap must restore these exact paths
    trap "restore_policy '$policy' '$backup'" EXIT
    printf '#!/bin/sh\nexit 101\n' >"$policy"
    chmod 755 "$policy"
    export DEBIAN_FRONTEND=noninteractive
    if ! apt-get install -y -q --no-install-recommends "${PACKAGES[@]}"; then
        # A fresh machine may have no package lists yet.
        apt-get update -q
        apt-get install -y -q --no-install-recommends "${PACKAGES[@]}"
    fi
    local still
    still=$(missing_binaries)
    [[ -z $still ]] || die "still missing after install: $still"
    log "installed ${PACKAGES[*]} in $((SECONDS - t0)) s"
}

restore_policy() {
    local policy=$1 backup=$2
    if [[ -n $backup ]]; then
        mv -f "$backup" "$policy"
    else
        rm -f "$policy"
    fi
}

# --- start -------------------------------------------------------------------------------

port_in_use() {
    (echo >"/dev/tcp/127.0.0.1/$1") >/dev/null 2>&1
}

pick_port() {
    if [[ -n ${SLURM_LOCAL_PORT:-} ]]; then
        echo "$SLURM_LOCAL_PORT"
        return
    fi
    local p i
    for i in $(seq 1 50); do
        p=$((20000 + (RANDOM % 5000) * 2))
        if ! port_in_use "$p" && ! port_in_use $((p + 1)); then
            echo "$p"
            return
        fi
    done
    die "no free port pair found in 20000-29999 after $i tries"
}

write_config() {
    local dir=$1 port=$2 cpus
    cpus=$(nproc)
    mkdir -p "$dir"/{etc,state,spool,log,run,munge}
    chmod 700 "$dir/munge"
    cat >"$dir/etc/slurm.conf" <<EOF
# Written by scripts/slurm-local.sh: a one-node cluster on loopback.
ClusterName=sweeplocal
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
# No cgroups in a container without systemd: plain /proc process tracking, no task binding.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
MailProg=/bin/true
ReturnToService=2
# Fast turnaround for tests: schedule often, forget finished jobs after a while.
SchedulerParameters=sched_interval=2
MinJobAge=600
KillWait=5
NodeName=sweepnode NodeAddr=127.0.0.1 NodeHostname=localhost CPUs=$cpus State=UNKNOWN
PartitionName=debug Nodes=sweepnode Default=YES MaxTime=INFINITE State=UP
EOF
}

start_munged() {
    local dir=$1
    [[ -s $dir/munge/munge.key ]] ||
        dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
    chmod 600 "$dir/munge/munge.key"
    # --force: the temporary directory may sit under a sticky, world-writable /tmp,
    # which munged would otherwise refuse.
    munged --force \
        --key-file="$dir/munge/munge.key" \
        --socket="$dir/munge/munge.socket" \
        --pid-file="$dir/run/munged.pid" \
        --log-file="$dir/log/munged.log" \
        --seed-file="$dir/munge/munge.seed"
    wait_for "munged socket" 10 test -S "$dir/munge/munge.socket"
}

# wait_for WHAT SECONDS CMD...: retry CMD every 0.2 s until it succeeds or time runs out.
wait_for() {
    local what=$1 limit=$2
    shift 2
    local deadline=$((SECONDS + limit))
    until "$@" >/dev/null 2>&1; do
        if ((SECONDS >= deadline)); then
            log "timed out after ${limit} s waiting for $what"
            return 1
        fi
        sleep 0.2
    done
}

node_idle() {
    local state
    state=$(sinfo -h -N -n sweepnode -o %t 2>/dev/null) || return 1
    [[ $state == idle ]]
}

cmd_start() {
    local dir=${1:?usage: start DIR}
    [[ $(id -u) -eq 0 ]] || die "start must run as root (the rig runs daemons and jobs as root)"
    [[ -z "$(missing_binaries)" ]] ||
        die "missing $(missing_binaries | tr '\n' ' '); run: scripts/slurm-local.sh install"
    mkdir -p "$dir"
    dir=$(cd "$dir" && pwd)
    # Unix socket paths hold at most 107 bytes; slurmd puts step sockets such as
    # spool/sweepnode_123456.4294967291 and munged its socket under DIR.
    ((${#dir} <= 70)) || die "DIR is ${#dir} characters long; use one of at most 70 (socket paths)"
    if [[ -s $dir/run/slurmctld.pid ]] && kill -0 "$(cat "$dir/run/slurmctld.pid")" 2>/dev/null; then
        die "a cluster is already running in $dir (stop it first)"
    fi
    local t0=$SECONDS port timeout=${SLURM_LOCAL_TIMEOUT:-60}
    port=$(pick_port)
    write_config "$dir" "$port"
    export SLURM_CONF=$dir/etc/slurm.conf
    start_munged "$dir" || fail_start "$dir" "munged did not start"
    # -i: ignore saved state, this is a fresh cluster every time.
    slurmctld -i -f "$SLURM_CONF" || fail_start "$dir" "slurmctld did not start"
    wait_for "slurmctld" 20 scontrol ping || fail_start "$dir" "slurmctld does not answer"
    slurmd -N sweepnode -f "$SLURM_CONF" || fail_start "$dir" "slurmd did not start"
    wait_for "node idle" "$timeout" node_idle || fail_start "$dir" "node never became idle"
    log "cluster up in $dir (ports $port/$((port + 1))) after $((SECONDS - t0)) s"
    echo "export SLURM_CONF=$SLURM_CONF"
}

# Report why start failed, with the daemons' logs, stop what did start, then exit 1.
fail_start() {
    local dir=$1 why=$2
    log "start failed: $why"
    sinfo -N -l 2>&1 | sed 's/^/  sinfo: /' >&2 || true
    cmd_logs "$dir" >&2
    stop_daemons "$dir"
    exit 1
}

# --- stop, env, logs ---------------------------------------------------------------------

# stop_pids NAME... : SIGTERM to each daemon whose pid file is in $dir/run, wait up to
# 10 s for all of them together (each takes 1-2 s to shut down), then SIGKILL the rest.
stop_pids() {
    local dir=$1 name pid i
    shift
    local -A pids=()
    for name in "$@"; do
        [[ -s $dir/run/$name.pid ]] || continue
        pid=$(cat "$dir/run/$name.pid")
        kill "$pid" 2>/dev/null && pids[$name]=$pid
    done
    for i in $(seq 1 50); do
        for name in "${!pids[@]}"; do
            kill -0 "${pids[$name]}" 2>/dev/null || unset "pids[$name]"
        done
        ((${#pids[@]} == 0)) && break
        sleep 0.2
    done
    for name in "${!pids[@]}"; do
        log "$name (${pids[$name]}) ignored SIGTERM; killing"
        kill -9 "${pids[$name]}" 2>/dev/null || true
    done
    for name in "$@"; do rm -f "$dir/run/$name.pid"; done
}

stop_daemons() {
    local dir=$1
    # The Slurm daemons first: munged must outlive their last authenticated message.
    stop_pids "$dir" slurmd slurmctld
    stop_pids "$dir" munged
}

# Cancel every job and wait for their steps to end, so no job process outlives slurmd.
cancel_jobs() {
    local dir=$1
    export SLURM_CONF=$dir/etc/slurm.conf
    scontrol ping >/dev/null 2>&1 || return 0
    scancel --full --quiet --partition=debug 2>/dev/null || true
    wait_for "jobs to end" 30 no_jobs_running || log "jobs still running at stop"
}

no_jobs_running() {
    [[ -z "$(squeue -h -t RUNNING,COMPLETING,PENDING -o %i 2>/dev/null)" ]]
}

cmd_stop() {
    local dir=${1:?usage: stop DIR}
    [[ -d $dir ]] || die "no such directory: $dir"
    dir=$(cd "$dir" && pwd)
    cancel_jobs "$dir"
    stop_daemons "$dir"
    log "stopped cluster in $dir"
}

cmd_env() {
    local dir=${1:?usage: env DIR}
    dir=$(cd "$dir" && pwd)
    [[ -f $dir/etc/slurm.conf ]] || die "no cluster configured in $dir"
    echo "export SLURM_CONF=$dir/etc/slurm.conf"
}

cmd_logs() {
    local dir=${1:?usage: logs DIR} f
    for f in "$dir"/log/*.log; do
        [[ -f $f ]] || continue
        echo "----- $f (last 40 lines)"
        tail -n 40 "$f"
    done
}

main() {
    local cmd=${1:-}
    shift || true
    case $cmd in
    install) cmd_install "$@" ;;
    start) cmd_start "$@" ;;
    stop) cmd_stop "$@" ;;
    env) cmd_env "$@" ;;
    logs) cmd_logs "$@" ;;
    *) die "usage: $0 install | start DIR | stop DIR | env DIR | logs DIR" ;;
    esac
}

main "$@"
