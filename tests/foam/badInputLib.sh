# Shared by the bad-input drivers (tests/foam/badInput*): sourced, not run.
#
#   source badInputLib.sh <scratch dir>
#   seedCase [-s <solver>] <name> <tutorial dir> [<command run in the case before its run>]
#       copy the tutorial to $scratch/seed.<name>, run blockMesh if it has a
#       blockMeshDict, apply the command (e.g. a short endTime) and run
#       poroDemFoam once, so that the case holds earlier results
#       (postProcessing/, time directories) that a bad run must not touch.
#       With PORODEM_SEED_RUN=no the seed is not run (a fresh case).
#   expectFailure [-s <solver>] <name> <message regex> <seed> <command>
#       copy seed.<seed> to $scratch/<name>, run the command in it (a bash
#       snippet, cwd = the case: sed, printf, rm ...), take checksums of
#       postProcessing/ and every time directory, run the solver (default
#       poroDemFoam) and require: a non-zero exit, the message regex in its
#       output, the checksums unchanged (no earlier result modified), no
#       core dump or signal (exit status < 128) and no lock file left.
#   expectRunFailure [-s <solver>] <name> <message regex> <seed> <command>
#       a failure during the run of valid input (an instability): a new run
#       from time 0 replaces the earlier results as it goes, so only the
#       exit status, the message and the absence of a signal are checked.
#   expectWarning [-s <solver>] <name> <message regex> <seed> <command>
#       the same, but the run must succeed (exit 0) with the message (a
#       warning) in its output; results may change.
#   finish   prints the count and returns non-zero if anything failed.
scratch=$1
failures=0
mkdir -p "$scratch"

# Checksums of everything a run writes and a failed run must keep.
resultChecksums() {  # resultChecksums <case>
    (cd "$1" && find . -path ./constant -prune -o -path ./system -prune -o -type f -print \
        | grep -Ev '^\./(log\.|Allrun|Allclean|checkResults|README)' | LC_ALL=C sort \
        | xargs -r md5sum)
}

seedCase() {  # seedCase [-s <solver>] <name> <tutorial dir> [<command>]
    local solver=poroDemFoam
    if [ "$1" = -s ]; then solver=$2; shift 2; fi
    local name=$1 src=$2 edit=${3:-true} case=$scratch/seed.$1
    rm -rf "$case"; cp -r "$src" "$case"
    [ -x "$case/Allclean" ] && (cd "$case" && ./Allclean > /dev/null 2>&1)
    if [ -d "$case/0.orig" ]; then rm -rf "$case/0"; cp -r "$case/0.orig" "$case/0"; fi
    if [ -f "$case/system/blockMeshDict" ]; then
        blockMesh -case "$case" > "$case/log.blockMesh" 2>&1 || { echo "FAILED: blockMesh in $case"; exit 1; }
    fi
    (cd "$case" && eval "$edit")
    if [ "${PORODEM_SEED_RUN:-yes}" = yes ]; then
        "$solver" -case "$case" > "$case/log.seed" 2>&1 \
            || { echo "FAILED: seed run of $case"; tail -20 "$case/log.seed"; exit 1; }
    fi
}

_runBad() {  # _runBad <mode> [-s solver] <name> <regex> <seed> <command>
    local mode=$1; shift
    local solver=poroDemFoam
    if [ "$1" = -s ]; then solver=$2; shift 2; fi
    local name=$1 pattern=$2 seed=$3 edit=$4 case=$scratch/$1
    rm -rf "$case"; cp -r "$scratch/seed.$seed" "$case"
    (cd "$case" && eval "$edit")
    local before after out status problem=""
    before=$(resultChecksums "$case")
    out=$(cd "$case" && timeout 300 "$solver" -case "$case" 2>&1); status=$?
    after=$(resultChecksums "$case")
    if [ "$mode" = failure ] || [ "$mode" = runFailure ]; then
        [ $status -ne 0 ] || problem="exit 0 (expected a failure)"
        [ $status -lt 124 ] || problem="exit $status (killed, trapped or timed out)"
    fi
    if [ "$mode" = failure ]; then
        [ "$before" = "$after" ] || problem="earlier results modified: $(diff <(echo "$before") <(echo "$after") | grep '^[<>]' | head -5 | tr '\n' ' ')"
    elif [ "$mode" = warning ]; then
        [ $status -eq 0 ] || problem="exit $status (expected a warning and a normal end)"
    fi
    # (the regex may span lines: the message and FatalIOError's file line)
    grep -Eq "$pattern" <<<"$(tr '\n' ' ' <<<"$out")" || problem="${problem:+$problem; }message '$pattern' not found"
    [ ! -e "$case/.poroDemFoam.lock" ] || problem="${problem:+$problem; }lock file left behind"
    if [ -z "$problem" ]; then
        echo "ok: $name (exit $status, message matches '$pattern')"
    else
        echo "FAILED: $name: $problem; output ends:"
        tail -15 <<<"$out"
        failures=$((failures + 1))
    fi
}
expectFailure() { _runBad failure "$@"; }
expectWarning() { _runBad warning "$@"; }
expectRunFailure() { _runBad runFailure "$@"; }

finish() {
    echo "$(basename "$0"): $failures failure(s)"
    [ $failures -eq 0 ]
}
