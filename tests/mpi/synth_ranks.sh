#!/usr/bin/env bash
# One synthesis over the ranks of an MPI job against the same run in one process
# (docs/scale-out.md): the same pop.l, optimal.l, logged populations and optimal sets, designs.l
# and evaluations.csv, byte for byte, with 3 ranks x 1 thread, 2 ranks x 2 threads and a
# rank 0 that only runs the pm. A rank that stops answering or dies ends the run with its
# checkpoint and the --resume command, and the run resumed with another rank count ends with
# the same files. A rank that reads other inputs than rank 0 stops the run naming the rank.
# usage: synth_ranks.sh D2K SOURCE_DIR MPIEXEC
set -uo pipefail
d2k=$1 src=$2 mpiexec=$3
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cd "$scratch" || exit 1
# mpirun refuses root without these (CI runs as root); containers often refuse the
# single-copy (ptrace) transfers between ranks on one machine
if [[ $(id -u) -eq 0 ]]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
export OMPI_MCA_btl_vader_single_copy_mechanism=none
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
mpi() { local n=$1; shift; "$mpiexec" --oversubscribe --bind-to none -n "$n" "$@"; }

# the test's task: tests/data/synth_run with populations and optimal sets logged every 64
data=$src/tests/data/synth_run
cp "$data/eval.p" "$data/path.txt" .
{
  printf 'int logInterval = 64;\nint logAllOptimalSets = 1;\nint optimalLogInterval = 64;\n'
  sed -e "s|\"\\.\\./\\.\\./\\.\\./|\"$src/|" "$data/pm.p"
} > pm.p
run=(synth pm.p --budget 160 --seed 11 --quiet)

"$d2k" --version | grep -q "MPI: Open MPI" || fail "d2k --version does not name Open MPI"
"$d2k" "${run[@]}" --threads 1 --out ref > /dev/null || { echo "FAIL: the one-process run"; exit 1; }
ls ref/pop0064.l ref/optimal0064.l > /dev/null || fail "the reference run logged no populations"

# the files of run folder $1 equal the reference's
same() {
  local f
  for f in $(cd ref && ls pop*.l optimal*.l init.l designs.l evaluations.csv); do
    cmp -s "ref/$f" "$1/$f" || fail "$1/$f differs from the one-process run's"
  done
}

mpi 3 "$d2k" "${run[@]}" --threads 1 --out r3 > /dev/null || fail "3 ranks x 1 thread: exit $?"
same r3
mpi 2 "$d2k" "${run[@]}" --threads 2 --out r2 > /dev/null || fail "2 ranks x 2 threads: exit $?"
same r2
mpi 3 "$d2k" "${run[@]}" --threads 1 --pm-only --out pm_only > /dev/null || fail "--pm-only: exit $?"
same pm_only

# a rank that stops answering: exit 4 after --rank-timeout, the checkpoint, the command
D2K_TEST_RANK_FAULT=hang:2:16 mpi 3 "$d2k" "${run[@]}" --threads 1 --rank-timeout 2 --out hang > hang.log 2>&1
status=$?
[[ $status -eq 4 ]] || fail "a hung rank: mpirun exit $status, expected 4"
grep -q "rank 2 (on .*) sent no results .* within 2 s (--rank-timeout)" hang.log || fail "a hung rank: no message naming it"
grep -q "resume with: mpirun -n 3 d2k synth --resume --out hang" hang.log || fail "a hung rank: no --resume command"
mpi 2 "$d2k" synth --resume --out hang --threads 1 --quiet > /dev/null || fail "resuming the hung run on 2 ranks: exit $?"
same hang

# a rank that dies: mpirun stops every rank (SIGTERM), often before rank 0's last lines are out,
# so the command comes at the start; the checkpoint of the last whole batch is on disk
D2K_TEST_RANK_FAULT=exit:1:16 mpi 3 "$d2k" "${run[@]}" --threads 1 --pm-only --out dead > dead.log 2>&1 \
  && fail "a dead rank: mpirun exit 0"
grep -q "should one die, .* goes on with: mpirun -n 3 d2k synth --resume --out dead --threads 1 --pm-only --quiet" dead.log ||
  fail "a dead rank: no --resume command"
grep -q "rank 1: D2K_TEST_RANK_FAULT: exiting after 16 designs" dead.log || fail "a dead rank: the hook did not fire"
"$d2k" synth --resume --out dead --threads 2 --quiet > /dev/null || fail "resuming the dead rank's run in one process: exit $?"
same dead

# a rank whose inputs differ (its own copies of eval.p, mounted over the shared ones): exit 2
# naming it, nothing written; needs a mount namespace (root), else skipped
if unshare -m --propagation private true 2> /dev/null; then
  other() { # rank 2 sees $1 in place of eval.p
    mpi 2 "$d2k" "${run[@]}" --threads 1 --out "$2" : -n 1 unshare -m --propagation private \
      bash -c "mount --bind $1 eval.p && exec $d2k ${run[*]} --threads 1 --out $2"
  }
  { cat eval.p; echo "// another copy"; } > eval_copy.p
  other eval_copy.p differs > differs.log 2>&1
  status=$?
  [[ $status -eq 2 ]] || fail "a rank with another eval.p: exit $status, expected 2"
  grep -q "eval.p: expected the same file on every rank of the MPI job, found rank 2 (on .*) read one that differs" differs.log ||
    fail "a rank with another eval.p: no message naming it"
  [[ -e differs/evaluations.csv ]] && fail "a rank with another eval.p: the run wrote files"
  sed 's/"sriController"/"sriControler"/' eval.p > eval_bad.p
  other eval_bad.p unreadable > unreadable.log 2>&1
  status=$?
  [[ $status -eq 2 ]] || fail "a rank that cannot read eval.p: exit $status, expected 2"
  grep -q "found rank 2 (on .*) could not: .*eval.p:[0-9]*:[0-9]*: .*sriControler" unreadable.log ||
    fail "a rank that cannot read eval.p: no message naming it and the file's line"
else
  echo "skipped: the inputs that differ between ranks (no mount namespace here)"
fi

for log in hang dead differs unreadable; do [[ -e $log.log ]] && { echo "--- $log.log"; cat "$log.log"; }; done
((failures == 0)) && echo "ok: MPI runs give the one-process run's files"
((failures == 0))
