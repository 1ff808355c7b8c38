#!/usr/bin/env bash
# `make test-slurm`: a one-node SLURM cluster on this machine (tests/slurm/cluster.sh), a test
# against it, and the cluster torn down again, also when the test fails.
#   tests/slurm/run.sh [TEST.py [ARGS]]   TEST: smoke_slurm.py (default: the smoke study through
#                                         the SLURM profile with preemptions, against a local
#                                         run) or time_limit.py (SLURM's time-limit signal)
# Needs root (it installs the Debian packages if missing and runs the daemons as root).
# Exit status: the test's; 1 also when a slurm or munge process is left after teardown.
set -uo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
PYTHON="${PYTHON:-$ROOT/.venv/bin/python}"
cd "$ROOT"
[ -x "$PYTHON" ] || { echo "tests/slurm/run.sh: $PYTHON not found: make .venv/bin/sphcore" >&2; exit 2; }

teardown() {
    local rc=$?
    if ! tests/slurm/cluster.sh down; then
        echo "tests/slurm/run.sh: FAIL: teardown left processes behind" >&2
        rc=1
    fi
    exit "$rc"
}
trap teardown EXIT
trap 'exit 130' INT TERM

TEST=smoke_slurm.py
case "${1:-}" in
    *.py) TEST="$1"; shift ;;
esac
[ -f "tests/slurm/$TEST" ] || { echo "tests/slurm/run.sh: no test tests/slurm/$TEST" >&2; exit 2; }

start=$SECONDS
tests/slurm/cluster.sh up || exit 1
eval "$(tests/slurm/cluster.sh env)"
echo "tests/slurm/run.sh: cluster up in $((SECONDS - start)) s"
"$PYTHON" "tests/slurm/$TEST" "$@"
rc=$?
echo "tests/slurm/run.sh: test exit $rc after $((SECONDS - start)) s"
exit "$rc"
