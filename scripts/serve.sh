#!/usr/bin/env bash
# The README's first command: installs what is missing, builds the CLI and the wasm module, and
# serves the page on http://127.0.0.1:PORT/ (default 8080; --port 0 picks a free one).
set -euo pipefail
# shellcheck source=scripts/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

port=8080
while [ $# -gt 0 ]; do
  case "$1" in
    --port)
      [ $# -ge 2 ] || die "--port needs a value"
      port=$2
      shift 2
      ;;
    --port=*)
      port=${1#--port=}
      shift
      ;;
    -h | --help)
      echo "usage: bash scripts/serve.sh [--port N]"
      exit 0
      ;;
    *) die "unknown argument '$1' (usage: bash scripts/serve.sh [--port N])" ;;
  esac
done
if ! [[ "$port" =~ ^[0-9]+$ ]] || [ "$port" -gt 65535 ]; then
  die "--port must be 0 to 65535 (0: any free port), got '$port'"
fi

run_step "install missing packages" ensure_packages
run_step "configure native (build/)" configure_native build
run_step "build the dualarm CLI (build/)" build build --target dualarm
run_step "configure wasm (build-wasm/)" configure_wasm build-wasm
run_step "build the wasm module (build-wasm/)" build build-wasm --target dualarm_wasm
print_summary
exec node "$DUALARM_ROOT/web/serve.mjs" --port "$port" --wasm "$DUALARM_WASM_MODULE"
