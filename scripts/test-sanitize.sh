#!/usr/bin/env bash
# The test suite under AddressSanitizer + UndefinedBehaviorSanitizer (+ LeakSanitizer):
#   scripts/test-sanitize.sh [ctest args...]     e.g. scripts/test-sanitize.sh -L core
# Configures build-asan (-DFACET_SANITIZE=ON, -O1 -g1, no bench/, warnings as errors), builds it and
# runs ctest with the options below. Any report fails its test: ASan and LSan abort, UBSan is
# built with -fno-sanitize-recover. The only suppressions are Mesa's / the GL stack's own leaks
# (scripts/sanitizers/lsan.supp, documented in scripts/sanitizers/README.md).
#
# Environment: FACET_ASAN_BUILD (default build-asan), FACET_ASAN_JOBS (default nproc),
# CC / CXX (default: the system gcc; clang works too).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
build=${FACET_ASAN_BUILD:-build-asan}
jobs=${FACET_ASAN_JOBS:-$(nproc)}

# Set before building too: doctest_discover_tests runs each test binary at build time.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:check_initialization_order=1:strict_init_order=1:detect_stack_use_after_return=1:${ASAN_OPTIONS_EXTRA:-}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# use_tls=0: LeakSanitizer does not take thread-local storage as a root. GCC 12's LSan crashes in
# its tracer scanning a bogus dynamic-TLS range that glibc 2.36 leaves in its table once the GL
# driver has been loaded ("DTLS 12 at 0x000000000d8e-0x001800001e90", then "Tracer caught signal
# 11: addr=0xd90", deterministic for one runtime test in CI). Fewer roots can only add reports,
# never hide a leak; the two it adds, glibc's own per-thread state, are suppressed by name (lsan.supp).
export LSAN_OPTIONS="suppressions=$root/scripts/sanitizers/lsan.supp:print_suppressions=0:use_tls=0"
# Mesa's on-disk shader cache writes from a thread of its own; when that thread is still busy
# as the process exits, LeakSanitizer's tracer crashes while it stops the world ("Tracer caught
# signal 11", no report, the test had passed): deterministic for a test whose shader variant was
# not yet cached (tests/passes/negative_scale_test.cpp run from build-asan/tests). The cache is a
# driver speed-up, not our code; the Release suite keeps it on.
# Mesa's on-disk shader cache stays on: the Release suite, run just before (scripts/test.sh), has
# filled it with every program the suite builds (the GLSL is the same), so the sanitizer suite
# reads its LLVM-compiled shaders instead of compiling each one again in every test process
# (842 s of test time with the cache off, see scripts/sanitizers/README.md). With nothing new to
# write, Mesa's writer thread is idle at exit, which is what once made LSan's tracer crash.
# FACET_ASAN_SHADER_CACHE=0 turns it off (as before 2026-12-22).
if [ "${FACET_ASAN_SHADER_CACHE:-1}" = 0 ]; then
  export MESA_SHADER_CACHE_DISABLE=true
fi

start=$(date +%s)
# -O1 -g1: instrumented code at -O2 -g takes GCC several times longer to build, and the tests'
# time goes mostly to Mesa (not instrumented); -O1 keeps ASan's reports exact and -g1 gives file
# and line in every stack. bench/ is left out: those executables are never tests. Configured on
# every run (cheap) so a build dir made with other flags is brought to these.
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFACET_SANITIZE=ON \
  -DFACET_WERROR=ON -DFACET_BUILD_BENCH=OFF "${FACET_UNITY_FLAG:--DFACET_UNITY=ON}" \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" >/dev/null
cmake --build "$build" --parallel "$jobs"
built=$(date +%s)
junit="$root/$build/sanitizer-tests.xml"
rm -f "$junit"
set +e
ctest --test-dir "$build" --output-on-failure --parallel "$jobs" --timeout 900 --output-junit "$junit" "$@"
rc=$?
set -e
if [ $rc -ne 0 ]; then
  # One retry, only for failures that are LeakSanitizer's own tracer crashing at exit after the
  # test passed with no report (scripts/sanitizers/tracer_crashes.py says why and how it is told
  # apart); any other failure fails the run at once, and so does a second failure of a retried test.
  if crashed=$(python3 scripts/sanitizers/tracer_crashes.py "$junit"); then
    echo "test-sanitize: LeakSanitizer's tracer crashed at exit (no report; the test had passed) in:" >&2
    echo "$crashed" | sed 's/^/  /' >&2
    echo "test-sanitize: running those once more" >&2
    ctest --test-dir "$build" --rerun-failed --output-on-failure --timeout 900
  else
    exit $rc
  fi
fi
done_at=$(date +%s)
echo "test-sanitize: build $((built - start))s, tests $((done_at - built))s"
