#!/usr/bin/env bash
# A one-node SLURM cluster on this machine, for tests: `tests/slurm/cluster.sh up|down|env`.
#   up    installs what is missing (Debian: slurmctld slurmd slurm-client munge; needs root),
#         writes a slurm.conf for this host (its real core count and memory, from nproc / free),
#         starts munged, slurmctld and slurmd and waits until `sinfo` shows the node idle.
#   down  stops each daemon that `up` started, by the PID it recorded, and checks that no
#         slurm or munge process is left (exit 1 otherwise).
#   env   prints the `export` lines that point SLURM's commands at this cluster.
# Everything (configs, munge key and socket, state, spool, logs, PID files) lives in
# $SLURM_TEST_DIR (default: results/slurm-cluster/, which git ignores), with one exception:
# /etc/slurm/slurm.conf, SLURM's standard place, becomes a symlink to our slurm.conf while the
# cluster is up (removed by `down`). It is needed because snakemake-executor-plugin-slurm-jobstep
# strips every SLURM_* variable, SLURM_CONF included, from the environment of the `srun` it runs
# inside each job, so srun finds the config only at the standard place. A leftover symlink (to
# a config this script wrote, or to nothing: a killed run's) is replaced. `up` refuses to run if
# /etc/slurm/slurm.conf is anything else (a real cluster's), unless SLURM_TEST_DISPLACE_CONF=1
# (a throw-away machine, as in CI): then it is moved to slurm.conf.transom-test-backup and put
# back by `down`. Client commands outside jobs work with SLURM_CONF too (`env` prints it).
# No accounting (slurmdbd) is set up: the executor plugin is asked to poll squeue instead of
# sacct (README, "Tested on a real SLURM here").
set -euo pipefail
export PATH="$PATH:/usr/sbin:/sbin"   # the daemons

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
DIR="${SLURM_TEST_DIR:-$ROOT/results/slurm-cluster}"
SYSCONF=/etc/slurm/slurm.conf
BACKUP="$SYSCONF.transom-test-backup"
PACKAGES="slurmctld slurmd slurm-client munge"
WAIT_S="${SLURM_TEST_WAIT_S:-60}"

die() { echo "cluster.sh: $*" >&2; exit 1; }

usage() { echo "usage: tests/slurm/cluster.sh up|down|env" >&2; exit 2; }

print_env() {
    echo "export SLURM_CONF=$DIR/etc/slurm.conf"
}

install_packages() {
    local missing=()
    for cmd in slurmctld slurmd sbatch munged; do
        command -v "$cmd" >/dev/null 2>&1 || missing+=("$cmd")
    done
    [ ${#missing[@]} -eq 0 ] && return 0
    [ "$(id -u)" -eq 0 ] || die "missing ${missing[*]}: install the Debian packages $PACKAGES (needs root)"
    command -v apt-get >/dev/null 2>&1 || die "missing ${missing[*]} and no apt-get: install SLURM and munge"
    echo "cluster.sh: installing $PACKAGES" >&2
    local start=$SECONDS
    # another apt may hold the lock on a shared machine: wait for it
    if ! DEBIAN_FRONTEND=noninteractive apt-get install -y -q -o DPkg::Lock::Timeout=600 \
            --no-install-recommends $PACKAGES >"$DIR/log/apt.log" 2>&1; then
        DEBIAN_FRONTEND=noninteractive apt-get update -q -o DPkg::Lock::Timeout=600 >>"$DIR/log/apt.log" 2>&1 || true
        DEBIAN_FRONTEND=noninteractive apt-get install -y -q -o DPkg::Lock::Timeout=600 \
            --no-install-recommends $PACKAGES >>"$DIR/log/apt.log" 2>&1 \
            || die "apt-get install $PACKAGES failed (see $DIR/log/apt.log)"
    fi
    echo "cluster.sh: installed in $((SECONDS - start)) s" >&2
}

write_config() {
    local host cpus mem_mb
    host="$(hostname -s)"
    cpus="$(nproc)"
    # RealMemory may not exceed what slurmd finds (MemTotal), or the node is drained
    mem_mb="$(free -m | awk '/^Mem:/ {print $2}')"
    [ -n "$mem_mb" ] && [ "$mem_mb" -gt 0 ] || die "cannot read this machine's memory from free -m"
    cat >"$DIR/etc/slurm.conf" <<EOF
# Written by tests/slurm/cluster.sh for the test cluster on $host: do not edit.
ClusterName=transomtest
# every daemon on the loopback address: no traffic leaves this machine
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$DIR/run/munge.socket
SlurmctldPort=${SLURM_TEST_CTLD_PORT:-16817}
SlurmdPort=${SLURM_TEST_SLURMD_PORT:-16818}
StateSaveLocation=$DIR/state/ctld
SlurmdSpoolDir=$DIR/state/slurmd
SlurmctldPidFile=$DIR/run/slurmctld.pid
SlurmdPidFile=$DIR/run/slurmd.pid
SlurmctldLogFile=$DIR/log/slurmctld.log
SlurmdLogFile=$DIR/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
# a container: no cgroups
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
MpiDefault=none
ReturnToService=2
# finished jobs stay visible to squeue for 10 min: the executor plugin's status queries
# (squeue; no accounting database here) need MinJobAge >= 120 s
MinJobAge=600
# a cancelled job: SIGTERM, then SIGKILL after KillWait
KillWait=30
InactiveLimit=0
SlurmctldTimeout=60
SlurmdTimeout=60
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=${SLURM_TEST_PARTITION:-debug} Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
}

start_munge() {
    local key="$DIR/etc/munge.key"
    if [ ! -s "$key" ]; then
        # a fresh key for this cluster only (1024 random bytes, as mungekey makes)
        (umask 077; dd if=/dev/urandom of="$key" bs=1024 count=1 status=none)
    fi
    chmod 0600 "$key"
    # --force: the socket and state folders are ours, not /run/munge (munged's own checks
    # want system folders)
    munged --force --key-file="$key" --socket="$DIR/run/munge.socket" \
        --pid-file="$DIR/run/munged.pid" --log-file="$DIR/log/munged.log" \
        --seed-file="$DIR/state/munged.seed" \
        || die "munged did not start (see $DIR/log/munged.log)"
    wait_pidfile "$DIR/run/munged.pid" munged
}

wait_pidfile() {  # FILE NAME: wait until FILE names a live process
    local file="$1" name="$2" i
    for i in $(seq 1 "$WAIT_S"); do
        if [ -s "$file" ] && kill -0 "$(cat "$file")" 2>/dev/null; then
            echo "cluster.sh: $name running (pid $(cat "$file"))" >&2
            return 0
        fi
        sleep 1
    done
    die "$name did not start within $WAIT_S s (see $DIR/log/)"
}

is_test_conf() {  # FILE: was FILE written by this script (its first line)?
    [ -f "$1" ] && head -1 "$1" 2>/dev/null | grep -q '^# Written by tests/slurm/cluster.sh'
}

claim_sysconf() {  # make $SYSCONF free for our symlink (no slurm daemon runs: checked before)
    [ -e "$SYSCONF" ] || [ -L "$SYSCONF" ] || return 0
    local target
    if [ -L "$SYSCONF" ]; then
        target="$(readlink "$SYSCONF")"
        [ "$target" = "$DIR/etc/slurm.conf" ] && return 0
        # a test cluster of another checkout, whose run was killed before its teardown
        # (or whose checkout is gone): a symlink to a file this script wrote, or to nothing
        if [ ! -e "$target" ] || is_test_conf "$target"; then
            echo "cluster.sh: $SYSCONF is a leftover symlink to $target (no slurm daemon runs): replacing it" >&2
            rm -f "$SYSCONF"
            return 0
        fi
    fi
    if [ "${SLURM_TEST_DISPLACE_CONF:-0}" = 1 ] && [ ! -e "$BACKUP" ]; then
        echo "cluster.sh: SLURM_TEST_DISPLACE_CONF=1: moving $SYSCONF to $BACKUP until 'down'" >&2
        mv "$SYSCONF" "$BACKUP"
        return 0
    fi
    die "$SYSCONF exists and is not this test cluster's: not touching a real SLURM set-up (on a throw-away machine, SLURM_TEST_DISPLACE_CONF=1 moves it aside until 'down')"
}

restore_sysconf() {  # put back what claim_sysconf moved aside
    if [ -L "$SYSCONF" ] && [ "$(readlink "$SYSCONF")" = "$DIR/etc/slurm.conf" ]; then
        rm -f "$SYSCONF"
    fi
    if [ -e "$BACKUP" ] && [ ! -e "$SYSCONF" ] && [ ! -L "$SYSCONF" ]; then
        mv "$BACKUP" "$SYSCONF"
        echo "cluster.sh: restored $SYSCONF" >&2
    fi
}

up() {
    [ "$(id -u)" -eq 0 ] || die "must run as root (SlurmUser=root, a test cluster)"
    if [ -s "$DIR/run/slurmctld.pid" ] && kill -0 "$(cat "$DIR/run/slurmctld.pid")" 2>/dev/null; then
        die "a test cluster is already up in $DIR: run 'tests/slurm/cluster.sh down' first"
    fi
    if pgrep -x slurmctld >/dev/null || pgrep -x slurmd >/dev/null; then
        die "another slurmctld/slurmd runs on this machine ($(pgrep -a -d ', ' 'slurm')): stop it first"
    fi
    claim_sysconf
    rm -rf "$DIR/state" "$DIR/run" "$DIR/log"
    mkdir -p "$DIR/etc" "$DIR/state/ctld" "$DIR/state/slurmd" "$DIR/run" "$DIR/log"
    chmod 0755 "$DIR" "$DIR/etc" "$DIR/state" "$DIR/run" "$DIR/log"
    install_packages
    write_config
    export SLURM_CONF="$DIR/etc/slurm.conf"
    mkdir -p "$(dirname "$SYSCONF")"
    ln -sfn "$SLURM_CONF" "$SYSCONF"
    # a failure from here on stops what was started
    trap 'rc=$?; if [ $rc -ne 0 ]; then down || true; fi; exit $rc' EXIT
    start_munge
    slurmctld -f "$SLURM_CONF" || die "slurmctld did not start (see $DIR/log/slurmctld.log)"
    wait_pidfile "$DIR/run/slurmctld.pid" slurmctld
    slurmd -f "$SLURM_CONF" || die "slurmd did not start (see $DIR/log/slurmd.log)"
    wait_pidfile "$DIR/run/slurmd.pid" slurmd
    local i state=""
    for i in $(seq 1 "$WAIT_S"); do
        state="$(sinfo -h -N -o '%T' 2>/dev/null | head -1)"
        if [ "$state" = "idle" ]; then
            echo "cluster.sh: up: $(sinfo -h -N -o '%N %c CPUs %m MB %T')" >&2
            trap - EXIT
            return 0
        fi
        sleep 1
    done
    die "node not idle after $WAIT_S s (state '${state:-none}'; see $DIR/log/)"
}

stop_pid() {  # FILE NAME: SIGTERM the process FILE names, SIGKILL after 20 s
    local file="$1" name="$2" pid i
    [ -s "$file" ] || return 0
    pid="$(cat "$file")"
    if kill -0 "$pid" 2>/dev/null; then
        kill -TERM "$pid" 2>/dev/null || true
        for i in $(seq 1 40); do
            kill -0 "$pid" 2>/dev/null || break
            sleep 0.5
        done
        if kill -0 "$pid" 2>/dev/null; then
            echo "cluster.sh: $name (pid $pid) ignored SIGTERM: SIGKILL" >&2
            kill -KILL "$pid" 2>/dev/null || true
            sleep 1
        fi
        echo "cluster.sh: stopped $name (pid $pid)" >&2
    fi
    rm -f "$file"
}

down() {
    if [ -f "$DIR/etc/slurm.conf" ] && [ -s "$DIR/run/slurmctld.pid" ]; then
        # jobs first, so that slurmd has no job steps left
        SLURM_CONF="$DIR/etc/slurm.conf" timeout 20 scancel --full --quiet --user="$(id -un)" \
            2>/dev/null || true
        sleep 1
    fi
    # slurmstepd processes of jobs still ending belong to slurmd's jobs: wait for them briefly
    local i
    for i in $(seq 1 30); do
        pgrep -x slurmstepd >/dev/null || break
        sleep 1
    done
    stop_pid "$DIR/run/slurmd.pid" slurmd
    stop_pid "$DIR/run/slurmctld.pid" slurmctld
    stop_pid "$DIR/run/munged.pid" munged
    restore_sysconf
    local left
    left="$( (pgrep -a slurm; pgrep -a munge) || true)"
    if [ -n "$left" ]; then
        echo "cluster.sh: processes left after teardown:" >&2
        echo "$left" >&2
        return 1
    fi
    echo "cluster.sh: down; no slurm or munge process left" >&2
}

case "${1:-}" in
    up) up ;;
    down) down ;;
    env) print_env ;;
    *) usage ;;
esac
