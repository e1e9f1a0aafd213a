#!/usr/bin/env bash
# The README's second command and CI's: installs what is missing, builds native (warnings as
# errors) and wasm, runs every test suite, checks formatting, runs the sanitizers and the fuzzers,
# and checks that the page's server starts. Stops at the first failing step.
set -euo pipefail
# shellcheck source=scripts/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

# Seconds of fuzzing per target: three targets, about 30 s in all.
fuzz_seconds="${DUALARM_FUZZ_SECONDS:-10}"
fuzz_targets=(scene_reader_fuzz plan_reader_fuzz link_decoder_fuzz)
artifacts="$DUALARM_ROOT/test-artifacts"

# Every C++ file of ours that .clang-format governs.
format_check() {
  local files=() drift=() file
  mapfile -t files < <(cd "$DUALARM_ROOT" && find core native wasm tests \
    -type f \( -name '*.cpp' -o -name '*.h' \) | sort)
  [ "${#files[@]}" -gt 0 ] || die "no C++ files found to check"
  for file in "${files[@]}"; do
    if ! (cd "$DUALARM_ROOT" && clang-format --dry-run -Werror "$file" >/dev/null 2>&1); then
      drift+=("$file")
    fi
  done
  if [ "${#drift[@]}" -gt 0 ]; then
    echo "clang-format drift in ${#drift[@]} file(s); fix with clang-format -i:" >&2
    printf '  %s\n' "${drift[@]}" >&2
    return 1
  fi
  echo "${#files[@]} files formatted"
}

run_ctest() {
  ctest --test-dir "$DUALARM_ROOT/$1" --output-on-failure -j"$DUALARM_JOBS"
}

# clang, -O1 and line tables only: the shortest build that gives readable traces. Warnings are not
# errors here, since flow warnings misfire under the sanitizers (the native build holds -Werror).
# The fuzz targets are built in the same folder: one sanitized, coverage-instrumented core serves
# them all.
sanitizer_tests() {
  configure_native build-asan -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" -DDUALARM_SANITIZE=ON -DDUALARM_FUZZ=ON \
    -DDUALARM_WERROR=OFF
  build build-asan --target dualarm_tests "${fuzz_targets[@]}"
  (cd "$DUALARM_ROOT" && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
    UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    build-asan/tests/dualarm_tests "[scene_io],[plan_io],[check],[geometry],[collision],[validity],[large_buffer],[cgrasp],[chain3],[planner2],[planner3]~[seeds],[trajectory],[trajectory_io]")
}

# fuzz TARGET: a target sanitizer_tests built, on its corpus tests/fuzz/corpus/<TARGET without
# _fuzz>/, for fuzz_seconds. A failing input is kept as test-artifacts/TARGET-crash-<sha1> (or
# leak-, timeout-, oom-).
fuzz() {
  local target=$1
  local seeds="$DUALARM_ROOT/tests/fuzz/corpus/${target%_fuzz}"
  [ -d "$seeds" ] || die "${seeds#"$DUALARM_ROOT/"} is missing"
  # A copy, since libFuzzer adds what it finds to the corpus folder.
  local corpus
  corpus="$(mktemp -d)"
  cp -R "$seeds/." "$corpus/"
  mkdir -p "$artifacts"
  local rc=0
  "$DUALARM_ROOT/build-asan/tests/$target" -max_total_time="$fuzz_seconds" -timeout=10 \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$artifacts/$target-" "$corpus" ||
    rc=$?
  rm -rf "$corpus"
  if [ "$rc" -ne 0 ]; then
    echo "$target found a failing input; see $artifacts/$target-*" >&2
    return "$rc"
  fi
}

# GET url, print status, content type and size; fail unless 200 and the body contains `expect`.
fetch_expect() {
  # shellcheck disable=SC2016 # JavaScript, not shell
  node --input-type=module -e '
    const [url, type, expect] = process.argv.slice(1);
    const response = await fetch(url);
    const body = await response.text();
    const got = response.headers.get("content-type") ?? "";
    console.log(`${response.status} ${got} ${body.length} bytes  ${url}`);
    if (response.status !== 200) throw new Error(`${url}: HTTP ${response.status}`);
    if (!got.startsWith(type)) throw new Error(`${url}: content type ${got}, expected ${type}`);
    if (!body.includes(expect)) throw new Error(`${url}: body lacks ${JSON.stringify(expect)}`);
  ' "$@"
}

# playwright-core from the lockfile, then the page end to end in Debian's Chromium (headless).
# Node keeps its global fetch here, which playwright-core needs; the tests load the wasm module in
# a child Node without it.
browser_tests() {
  ensure_node_modules
  (cd "$DUALARM_ROOT" && PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 node --test tests/browser/)
}

# serve.sh on a free port (it rebuilds nothing after the steps above), then the three kinds of URL.
serve_smoke() {
  local log pid url="" tries
  log="$(mktemp)"
  bash "$DUALARM_ROOT/scripts/serve.sh" --port 0 >"$log" 2>&1 </dev/null &
  pid=$!
  trap 'kill "$pid" 2>/dev/null || true' EXIT
  for tries in $(seq 1 240); do
    url="$(grep -o 'serving http://127\.0\.0\.1:[0-9]*/' "$log" | head -n 1 | cut -d' ' -f2 || true)"
    [ -n "$url" ] && break
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.5
  done
  if [ -z "$url" ]; then
    cat "$log" >&2
    die "serve.sh did not print 'serving http://127.0.0.1:PORT/' (after $tries tries)"
  fi
  echo "server up at $url"
  fetch_expect "$url" "text/html" "app.js"
  fetch_expect "${url}scenes/index.json" "application/json" '"scenes"'
  fetch_expect "${url}wasm/dualarm.mjs" "text/javascript" "createDualarm"
  kill "$pid"
  wait "$pid" 2>/dev/null || true
  trap - EXIT
  rm -f "$log"
}

started=$SECONDS
cd "$DUALARM_ROOT"
[ "${CI:-}" = true ] && echo "CI run on $(nproc) cores, -j$DUALARM_JOBS"

run_step "install missing packages" ensure_packages
run_step "clang-format drift" format_check
run_step "configure native (build/, warnings as errors)" configure_native build -DDUALARM_WERROR=ON
run_step "build native" build build
run_step "configure wasm (build-wasm/)" configure_wasm build-wasm -DDUALARM_WERROR=ON \
  "-DDUALARM_CLI=$DUALARM_ROOT/build/native/dualarm"
run_step "build wasm" build build-wasm
run_step "native tests (unit, schema, CLI)" run_ctest build
# Figures, not a pass/fail test: how soon each planner stops after a time limit or a cancel.
run_step "stop latency (native, figures only)" build/native/dualarm_stop_latency --quick
run_step "wasm tests (unit under Node, node --test)" run_ctest build-wasm
run_step "browser tests (Chromium, end to end)" browser_tests
run_step "ASan+UBSan: [scene_io],[plan_io],[check],[geometry],[collision],[validity],[large_buffer],[cgrasp],[chain3],[planner2],[planner3]~[seeds],[trajectory],[trajectory_io]" sanitizer_tests
for target in "${fuzz_targets[@]}"; do
  run_step "libFuzzer: $target for ${fuzz_seconds}s" fuzz "$target"
done
run_step "serve.sh smoke test" serve_smoke
print_summary
echo "all steps passed in $((SECONDS - started))s"
