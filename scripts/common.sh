# shellcheck shell=bash
# Shared by serve.sh and test.sh: packages, builds and step reporting. Sourced, not run.

DUALARM_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
DUALARM_JOBS="${DUALARM_JOBS:-2}"
# shellcheck disable=SC2034 # read by the scripts that source this file
DUALARM_WASM_MODULE="$DUALARM_ROOT/build-wasm/wasm/dualarm.mjs"
DUALARM_PACKAGES=(cmake g++ libeigen3-dev nlohmann-json3-dev catch2 libcli11-dev libvalijson-dev
                  zlib1g-dev emscripten nodejs clang libclang-rt-14-dev clang-format chromium)
# Debian's emcc loads acorn from the system's Node modules.
export NODE_PATH="${NODE_PATH:+$NODE_PATH:}/usr/share/nodejs"

DUALARM_SUMMARY=()

die() {
  echo "error: $*" >&2
  exit 1
}

print_summary() {
  [ "${#DUALARM_SUMMARY[@]}" -eq 0 ] && return 0
  echo "---- summary ----"
  printf '%s\n' "${DUALARM_SUMMARY[@]}"
}

# CPU seconds (user + system) used so far by the script's finished children: fields 16 and 17
# (cutime, cstime) of /proc/PID/stat, in clock ticks. The command name in field 2 may hold spaces.
children_cpu_seconds() {
  local stat
  stat=$(cat "/proc/$$/stat" 2>/dev/null) || { echo 0; return; }
  stat=${stat##*) }
  awk -v ticks="$(getconf CLK_TCK)" '{ printf "%d", ($14 + $15) / ticks }' <<<"$stat"
}

# run_step NAME COMMAND...: runs the command with errexit on, times it (wall clock and CPU, since a
# shared machine stretches the first), and on failure prints the summary so far and stops. The
# subshell keeps errexit working inside shell functions.
run_step() {
  local name=$1
  shift
  echo "==> $name"
  local started=$SECONDS cpu_before rc=0
  cpu_before=$(children_cpu_seconds)
  set +e
  (set -euo pipefail; "$@")
  rc=$?
  set -e
  local times
  times=$(printf '%5ds wall %5ds cpu' "$((SECONDS - started))" \
    "$(($(children_cpu_seconds) - cpu_before))")
  if [ "$rc" -ne 0 ]; then
    DUALARM_SUMMARY+=("FAIL $times  $name")
    print_summary
    die "step '$name' failed (exit status $rc)"
  fi
  DUALARM_SUMMARY+=("ok   $times  $name")
}

package_installed() {
  dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q 'install ok installed'
}

# Installs the Debian packages of DUALARM_PACKAGES that are missing; does nothing when none is.
ensure_packages() {
  command -v dpkg-query >/dev/null || die "dpkg-query not found: the set-up scripts need Debian or Ubuntu"
  local missing=() package
  for package in "${DUALARM_PACKAGES[@]}"; do
    package_installed "$package" || missing+=("$package")
  done
  if [ "${#missing[@]}" -eq 0 ]; then
    echo "all packages present"
    return 0
  fi
  echo "installing: ${missing[*]}"
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || die "not root and no sudo: install ${missing[*]} by hand"
    sudo=(sudo)
  fi
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y "${missing[@]}"
}

# Installs the npm packages of package-lock.json (playwright-core, which drives Debian's Chromium)
# with `npm ci` when node_modules is missing or older than the lockfile. Never a browser: no install
# scripts run, and Playwright is told not to download one.
ensure_node_modules() {
  command -v npm >/dev/null || die "npm not found: install Node.js 20 or later with its npm"
  local lock="$DUALARM_ROOT/package-lock.json"
  local installed="$DUALARM_ROOT/node_modules/.package-lock.json"  # written by every npm install
  [ -f "$lock" ] || die "package-lock.json is missing"
  if [ -f "$installed" ] && [ "$installed" -nt "$lock" ]; then
    echo "node_modules is up to date with package-lock.json"
    return 0
  fi
  (cd "$DUALARM_ROOT" &&
    PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --ignore-scripts --no-audit --no-fund)
}

# configure_native DIR [CMAKE ARGS...]: a native build folder under the repo, Release by default.
configure_native() {
  local dir=$1
  shift
  cmake -S "$DUALARM_ROOT" -B "$DUALARM_ROOT/$dir" -DCMAKE_BUILD_TYPE=Release "$@"
}

# configure_wasm DIR [CMAKE ARGS...]: the Emscripten build; Node runs its tests (no global fetch,
# which breaks Emscripten 3.1.6's loader).
configure_wasm() {
  local dir=$1
  shift
  emcmake cmake -S "$DUALARM_ROOT" -B "$DUALARM_ROOT/$dir" -DCMAKE_BUILD_TYPE=Release \
    "-DCMAKE_CROSSCOMPILING_EMULATOR=$(command -v node);--no-experimental-fetch" "$@"
}

# build DIR [--target T...]
build() {
  local dir=$1
  shift
  cmake --build "$DUALARM_ROOT/$dir" -j"$DUALARM_JOBS" "$@"
}
