#!/usr/bin/env bash
# The test suites under sanitizers (tests/README.md, "Sanitizers"), with GCC:
#   tests/sanitizers/run_sanitized.sh asan [SUITE ...]   ASan + UBSan in build-asan/
#   tests/sanitizers/run_sanitized.sh tsan [SUITE ...]   TSan in build-tsan/
# configures the tree if needed (-O1 -g, no benchmarks), builds only the
# suites, runs them with ctest -L (each suite is labelled with its name) and
# fails if any test fails; a sanitizer report fails the test that hit it.
# Without SUITE arguments it runs the lists below: ASan + UBSan every suite
# but the slow end-to-end ones, TSan the suites whose scenes run on threads.
set -euo pipefail
cd "$(dirname "$0")/../.."
ROOT=$PWD
MODE=${1:?usage: $0 asan|tsan [SUITE ...]}
shift

# ASan + UBSan (CI runs these, .ci/run): every suite that takes under about
# half a minute under ASan on 2 cores (tests/README.md has the times), and
# test_parallel without its two longest cases (EXCLUDE, a ctest -E regex;
# it applies to the default list only). The others take minutes each under
# ASan; give them as arguments:
#   test_ledger_closure test_freezing test_settling test_impact test_bed_preparation
#   test_hard_cases test_sweep_recipe test_sweep_charts test_kinds test_render test_charts
ASAN_SUITES=(
  test_fuzz_regressions test_bed_file test_collision test_rolling test_energy_conservation
  test_contact_physics test_release test_neighbours test_determinism test_parallel test_time_step
  test_health test_bed_structure test_poncelet test_recipe test_checkpoint test_preparation_resume
  test_lammps_dump
)
ASAN_EXCLUDE='ARunIsBitIdenticalOnOneTwoAndThreeThreads|FusedKickDrift[.]RunGivesTheBitsOfOneStepAtATime'
# TSan: the suites that step scenes on several threads of the pool, with
# CRATER_ITEMS_PER_THREAD (below) low enough that small scenes share out. The
# other suites' scenes step on one thread (StepSettings::threads is 1 unless
# set); test_cli runs crater on 3 threads but needs all of crater built.
TSAN_SUITES=(test_parallel)

SUPP="$ROOT/tests/sanitizers"
case $MODE in
  asan)
    BUILD=${SANITIZE_BUILD:-$ROOT/build-asan}
    SANITIZE="address;undefined"
    DEFAULT_SUITES=("${ASAN_SUITES[@]}")
    DEFAULT_EXCLUDE=$ASAN_EXCLUDE
    export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_stack_use_after_return=1:strict_string_checks=1}
    export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
    [ -f "$SUPP/ubsan.supp" ] && UBSAN_OPTIONS="$UBSAN_OPTIONS:suppressions=$SUPP/ubsan.supp"
    [ -f "$SUPP/lsan.supp" ] && export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$SUPP/lsan.supp}
    ;;
  tsan)
    BUILD=${SANITIZE_BUILD:-$ROOT/build-tsan}
    SANITIZE="thread"
    DEFAULT_SUITES=("${TSAN_SUITES[@]}")
    DEFAULT_EXCLUDE=
    export TSAN_OPTIONS=${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1}
    [ -f "$SUPP/tsan.supp" ] && TSAN_OPTIONS="$TSAN_OPTIONS:suppressions=$SUPP/tsan.supp"
    export CRATER_ITEMS_PER_THREAD=${CRATER_ITEMS_PER_THREAD:-16}
    ;;
  *) echo "$0: mode '$MODE' is not asan or tsan" >&2; exit 2 ;;
esac
SUITES=("$@")
if [ ${#SUITES[@]} -eq 0 ]; then
  SUITES=("${DEFAULT_SUITES[@]}")
  EXCLUDE=${EXCLUDE-$DEFAULT_EXCLUDE}
fi
EXCLUDE=${EXCLUDE-}

if [ ! -f "$BUILD/build.ninja" ]; then
  cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" \
    -DCRATER_SANITIZE="$SANITIZE" -DCRATER_BUILD_BENCH=OFF
fi
start=$(date +%s)
cmake --build "$BUILD" -j2 --target "${SUITES[@]}"
built=$(date +%s)
labels=$(IFS='|'; echo "^(${SUITES[*]})\$")
ctest --test-dir "$BUILD" --output-on-failure -j2 -L "$labels" ${EXCLUDE:+-E "$EXCLUDE"}
echo "$MODE: built in $((built - start)) s, ran in $(($(date +%s) - built)) s: ${SUITES[*]}"
