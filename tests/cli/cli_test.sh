#!/usr/bin/env bash
# End-to-end checks of the `dualarm` CLI: exit codes and the lines people and scripts rely on.
# Usage: bash cli_test.sh <dualarm binary> <repo root>
set -euo pipefail

if [[ $# -ne 2 ]]; then
  echo "usage: bash cli_test.sh <dualarm binary> <repo root>" >&2
  exit 2
fi
BIN=$1
ROOT=$2
[[ -x "$BIN" ]] || { echo "not an executable: $BIN" >&2; exit 2; }
[[ -d "$ROOT/scenes" ]] || { echo "not the repo root: $ROOT" >&2; exit 2; }

TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
OUT="$TMP/stdout"
ERR="$TMP/stderr"
PASSED=0
FAILED=0
CASE=""

pass() { PASSED=$((PASSED + 1)); }
fail() {
  FAILED=$((FAILED + 1))
  echo "FAIL [$CASE] $1" >&2
  echo "  stdout: $(head -c 600 "$OUT")" >&2
  echo "  stderr: $(head -c 600 "$ERR")" >&2
}

# run NAME EXPECTED_EXIT ARGS...: runs the CLI and checks its exit code.
run() {
  CASE=$1
  local expected=$2
  shift 2
  local rc=0
  "$BIN" "$@" >"$OUT" 2>"$ERR" || rc=$?
  if [[ $rc -eq $expected ]]; then pass; else fail "exit $rc, expected $expected"; fi
}

# out_has / err_has PATTERN: an extended regex that some line of stdout / stderr must match.
out_has() { if grep -Eq -- "$1" "$OUT"; then pass; else fail "stdout lacks /$1/"; fi; }
err_has() { if grep -Eq -- "$1" "$ERR"; then pass; else fail "stderr lacks /$1/"; fi; }
out_empty() { if [[ ! -s "$OUT" ]]; then pass; else fail "stdout is not empty"; fi; }
err_empty() { if [[ ! -s "$ERR" ]]; then pass; else fail "stderr is not empty"; fi; }
out_lines() {
  local n
  n=$(wc -l <"$OUT")
  if [[ $n -eq $1 ]]; then pass; else fail "stdout has $n lines, expected $1"; fi
}

SIMPLE="$ROOT/tests/data/scenes/render-simple.json"

# Documents made here: a free motion, a bar that moves in a transit, a malformed plan, a bad scene.
cat >"$TMP/good-plan.json" <<'EOF'
{"format": "dualarm-plan/1", "scene": "render-simple", "planner": "hand", "status": "solved",
 "message": "", "seed": 0, "stats": {"time_ms": 0, "regrasps": 0},
 "segments": [{"kind": "two_arm_transit", "waypoints": [
   {"arms": [[1.2, 0.3], [1.9, -0.3]], "object": [5, 5, 0]},
   {"arms": [[1.0, 0.5], [2.1, -0.5]], "object": [5, 5, 0]}]}]}
EOF
cat >"$TMP/bar-moves-plan.json" <<'EOF'
{"format": "dualarm-plan/1", "scene": "render-simple", "planner": "hand", "status": "solved",
 "message": "", "seed": 0, "stats": {"time_ms": 0, "regrasps": 0},
 "segments": [{"kind": "two_arm_transit", "waypoints": [
   {"arms": [[1.2, 0.3], [1.9, -0.3]], "object": [5, 5, 0]},
   {"arms": [[1.1, 0.4], [2.0, -0.4]], "object": [5, 5.5, 0]},
   {"arms": [[1.0, 0.5], [2.1, -0.5]], "object": [5, 5, 0]}]}]}
EOF
sed 's/"two_arm_transit"/"fly"/' "$TMP/good-plan.json" >"$TMP/malformed-plan.json"
cat >"$TMP/failed-plan.json" <<'EOF'
{"format": "dualarm-plan/1", "scene": "render-simple", "planner": "hand", "status": "failed",
 "message": "no way around <the block>", "seed": 0, "stats": {"time_ms": 1, "regrasps": 0},
 "segments": []}
EOF
sed 's/"links": \[2, 2\], "radius": 0.05 },/"links": [2, -1], "radius": 0.05 },/' "$SIMPLE" \
  >"$TMP/bad-scene.json"
grep -q -- '-1' "$TMP/bad-scene.json" || { echo "could not make the bad scene" >&2; exit 2; }
: >"$TMP/empty.json"

# ---- top level ----
run "top-level help" 0 --help
out_has '^Usage: dualarm '
for verb in validate check render plan export link bench generate; do out_has "^  $verb "; done
run "version" 0 --version
out_has '^dualarm [0-9]+\.[0-9]+\.[0-9]+$'
run "no verb" 2
err_has 'subcommand is required'
run "unknown verb" 2 frobnicate "$SIMPLE"
err_has "^unknown verb 'frobnicate'"
out_empty
run "unknown option" 2 validate --frobnicate "$SIMPLE"
err_has 'frobnicate'

# ---- validate ----
run "validate help" 0 validate --help
out_has '^Usage: dualarm validate \[OPTIONS\] SCENE'
out_has '--json'
for scene in "$ROOT"/scenes/*.json; do
  name=$(basename "$scene" .json)
  run "validate bundled $name" 0 validate "$scene"
  out_has "^valid: $name\$"
done
run "validate a good scene" 0 validate "$SIMPLE"
out_has '^valid: render-simple$'
err_empty
run "validate a good scene as JSON" 0 validate --json "$SIMPLE"
out_has '"valid":true'
out_has '"name":"render-simple"'
out_lines 1
run "validate a bad scene" 1 validate "$TMP/bad-scene.json"
err_has '^arms\[0\]\.links\[1\]: '
out_empty
run "validate a bad scene as JSON" 1 validate --json "$TMP/bad-scene.json"
out_has '"valid":false'
out_has 'arms\[0\]\.links\[1\]: '
run "validate a missing file" 2 validate "$TMP/no-such-scene.json"
err_has "^cannot read '$TMP/no-such-scene.json': No such file or directory$"
out_empty
run "validate a directory" 2 validate "$TMP"
err_has "^cannot read '$TMP': Is a directory$"
run "validate an empty file" 1 validate "$TMP/empty.json"
err_has '.'
# one byte over the cap: read (capped), then refused by the reader's size rule
head -c $((16 * 1024 * 1024 + 1)) /dev/zero | tr '\0' ' ' >"$TMP/huge.json"
run "validate a file over 16 MiB" 1 validate "$TMP/huge.json"
err_has '16 MiB|16777216|too large|over'
rm -f "$TMP/huge.json"
run "validate without a scene" 2 validate
err_has 'SCENE is required'
# the tolerances are absolute, so a workspace may not be larger than 1000 m a side
sed -e 's/"min": \[0, 0\]/"min": [-1e10, -1e10]/' -e 's/"max": \[10, 8\]/"max": [1e10, 1e10]/' \
  "$ROOT/scenes/figure-4.json" >"$TMP/huge-workspace.json"
run "validate a workspace of 2e10 m" 1 validate "$TMP/huge-workspace.json"
err_has '^workspace: each side must be at most 1000 m \(got 2e\+10 by 2e\+10 m\)$'

# ---- check ----
run "check help" 0 check --help
out_has '^Usage: dualarm check \[OPTIONS\] SCENE PLAN'
out_has '--max-violations'
run "check a valid plan" 0 check "$SIMPLE" "$TMP/good-plan.json"
out_has '^valid: plan accepted \([0-9]+ samples\)$'
out_lines 1
run "check a valid plan as JSON" 0 check --json "$SIMPLE" "$TMP/good-plan.json"
out_has '^\{.*"valid":true.*\}$'
out_has '"violations":\[\]'
run "check a plan whose bar moves in a transit" 1 check "$SIMPLE" "$TMP/bar-moves-plan.json"
out_has '^invalid: plan rejected \([0-9]+ violations?, [0-9]+ samples'
out_has '^segment 0, waypoint [0-9]+ \(t=[0-9]\.[0-9]{2}\): bar-moves: .+'
run "check as JSON, invalid" 1 check --json "$SIMPLE" "$TMP/bar-moves-plan.json"
out_has '"valid":false'
out_has '"rule":"bar-moves"'
run "check with one violation at most" 1 check --max-violations 1 "$SIMPLE" \
  "$TMP/bar-moves-plan.json"
out_lines 2
out_has 'stopped at --max-violations'
run "check with zero violations allowed" 2 check --max-violations 0 "$SIMPLE" \
  "$TMP/good-plan.json"
err_has 'max-violations'
run "check a plan that is not solved" 1 check "$SIMPLE" "$TMP/failed-plan.json"
out_has ': status: '
run "check a malformed plan" 2 check "$SIMPLE" "$TMP/malformed-plan.json"
err_has '^plan\.segments\[0\]\.kind: '
out_empty
run "check against a bad scene" 2 check "$TMP/bad-scene.json" "$TMP/good-plan.json"
err_has '^scene\.arms\[0\]\.links\[1\]: '
out_empty
run "check a missing plan" 2 check "$SIMPLE" "$TMP/no-such-plan.json"
err_has "^cannot read '$TMP/no-such-plan.json': No such file or directory$"
run "check without a plan" 2 check "$SIMPLE"
err_has 'PLAN is required'

# the path checker's fixtures, when they have been generated: each gets its stated verdict
MANIFEST="$ROOT/tests/data/plans/manifest.json"
if [[ -f "$MANIFEST" ]] && command -v node >/dev/null; then
  node -e '
    const m = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8"));
    for (const c of m.cases) {
      console.log([c.name, c.scene, c.plan, c.valid ? 1 : 0, c.rule ?? "-",
                   c.segment ?? "-", c.waypoint ?? "-"].join("\t"));
    }' "$MANIFEST" >"$TMP/cases.tsv"
  while IFS=$'\t' read -r name scene plan valid rule segment waypoint; do
    if [[ $valid -eq 1 ]]; then
      run "fixture $name" 0 check "$ROOT/$scene" "$ROOT/$plan"
      out_has '^valid: plan accepted'
    else
      run "fixture $name" 1 check "$ROOT/$scene" "$ROOT/$plan"
      # the first violation is the one the fixture is named after
      place="segment $segment"
      [[ $segment == "-" ]] && place="plan"
      [[ $waypoint != "-" && $segment != "-" ]] && place="$place, waypoint $waypoint \\(t="
      if sed -n 2p "$OUT" | grep -Eq "^$place.*: $rule: "; then pass; else
        fail "first violation is not '$place ...: $rule:'"
      fi
    fi
  done <"$TMP/cases.tsv"
fi

# ---- render ----
run "render help" 0 render --help
out_has '^Usage: dualarm render \[OPTIONS\] SCENE \[PLAN\]'
for option in --output --columns --between; do out_has "$option"; done
run "render a scene" 0 render "$SIMPLE" -o "$TMP/scene.svg"
out_has "^wrote $TMP/scene.svg\$"
if head -c 5 "$TMP/scene.svg" | grep -q '<?xml' && tail -n 1 "$TMP/scene.svg" | grep -q '</svg>'; then
  pass
else
  fail "scene.svg is not a whole SVG document"
fi
if grep -q '&lt;block &amp; co&gt;' "$TMP/scene.svg" && ! grep -q '<block' "$TMP/scene.svg"; then
  pass
else
  fail "the obstacle's name is not escaped"
fi
run "render a plan, events only" 0 render "$SIMPLE" "$TMP/good-plan.json" -o "$TMP/plan.svg" \
  --columns 2 --between 0
panels=$(grep -c 'class="panel"' "$TMP/plan.svg" || true)
if [[ $panels -eq 2 ]]; then pass; else fail "$panels panels, expected 2 (start, goal)"; fi
run "render a plan with panels between" 0 render "$SIMPLE" "$TMP/good-plan.json" \
  -o "$TMP/plan3.svg" --between 3
panels=$(grep -c 'class="panel"' "$TMP/plan3.svg" || true)
if [[ $panels -eq 5 ]]; then pass; else fail "$panels panels, expected 5"; fi
if grep -q '>(e) goal<' "$TMP/plan3.svg"; then pass; else fail "no '(e) goal' label"; fi
run "render to standard output" 0 render "$SIMPLE" -o -
out_has '^<\?xml'
out_has '</svg>'
run "render a plan that is not solved" 0 render "$SIMPLE" "$TMP/failed-plan.json" -o -
out_has 'plan failed: no way around &lt;the block&gt;'
run "render without an output" 2 render "$SIMPLE"
err_has 'output is required'
run "render with zero columns" 2 render "$SIMPLE" -o "$TMP/x.svg" --columns 0
err_has 'columns'
run "render a malformed plan" 2 render "$SIMPLE" "$TMP/malformed-plan.json" -o "$TMP/x.svg"
err_has '^plan\.segments\[0\]\.kind: '
run "render a bad scene" 2 render "$TMP/bad-scene.json" -o "$TMP/x.svg"
err_has '^scene\.arms\[0\]\.links\[1\]: '
if [[ ! -e "$TMP/x.svg" ]]; then pass; else fail "an SVG was written for bad input"; fi
run "render an empty plan file" 2 render "$SIMPLE" "$TMP/empty.json" -o "$TMP/x.svg"
err_has "^cannot read '$TMP/empty.json': file is empty$"
run "render into a missing folder" 2 render "$SIMPLE" -o "$TMP/no/such/dir/x.svg"
err_has "^cannot write '$TMP/no/such/dir/x.svg': No such file or directory$"

# ---- plan ----
# Coarse grids keep each run to milliseconds.
FREE="$ROOT/tests/data/scenes/p1-free.json"
WALL="$ROOT/scenes/p1-wall.json"
COARSE=(--grid 32x32x40)
SUMMARY_SOLVED='^solved in [0-9.]+ m?s: [0-9]+ regrasps?, [0-9]+ segments?$'
echo '{"grid": [32, 32, 4]}' >"$TMP/bad-grid.json"
echo '{"grid": [32, 32, 40], "seed": 7}' >"$TMP/seed7.json"
echo '{"grid": [32, 32, 40], "gird": 1}' >"$TMP/misspelt.json"
echo '{"grid": ' >"$TMP/not-json.json"

run "plan help" 0 plan --help
out_has '^Usage: dualarm plan \[OPTIONS\] SCENE'
for option in --planner --grid --time-limit --seed --no-regrasps --options --output --json; do
  out_has "$option"
done
out_has '4 internal error'

# The three tiers: no path is exit 1 and a plan; a setting out of range is exit 2 before any
# planning, nothing written; an internal error (a plan the planner's own checker rejects) exits 4.
run "plan a scene with no path at its grid" 1 plan "$WALL" --grid 24x20x16 -o "$TMP/tier-failed.json"
err_has '^failed in '
if grep -q '"status": "failed"' "$TMP/tier-failed.json"; then pass; else fail "no failed plan"; fi
echo '{"planner": 3, "walk_probability": 1.5}' >"$TMP/walk-1.5.json"
run "plan refuses a setting out of range before planning" 2 plan "$ROOT/scenes/figure-5.json" \
  --options "$TMP/walk-1.5.json" -o "$TMP/tier-refused.json"
err_has '^options\.walk_probability: must be from 0 to 1 \(got 1\.5\)$'
if [[ ! -e "$TMP/tier-refused.json" ]]; then pass; else fail "a plan was written on exit 2"; fi
run "the help names the internal error's exit code" 0 --help
out_has '4 internal$'
run "plan a small scene to a file" 0 plan "$FREE" "${COARSE[@]}" -o "$TMP/free-plan.json"
err_has "$SUMMARY_SOLVED"
out_empty
if grep -q '"status": "solved"' "$TMP/free-plan.json"; then pass; else fail "no solved plan written"; fi
run "the planned plan passes the checker" 0 check "$FREE" "$TMP/free-plan.json"
out_has '^valid: plan accepted'
run "plan to standard output" 0 plan "$FREE" "${COARSE[@]}"
out_has '^  "format": "dualarm-plan/1",$'
out_has '^  "seed": 1,$'
run "plan as the api's JSON" 0 plan "$FREE" "${COARSE[@]}" --json -o -
out_lines 1
out_has '^\{"format":"dualarm-plan/1",.*"status":"solved"'
run "plan with a seed" 0 plan "$FREE" "${COARSE[@]}" --seed 42
out_has '^  "seed": 42,$'
run "plan with an options file" 0 plan "$FREE" --options "$TMP/seed7.json"
out_has '^  "seed": 7,$'
run "plan with a flag over the options file" 0 plan "$FREE" --options "$TMP/seed7.json" --seed 9
out_has '^  "seed": 9,$'
run "plan a scene without a way through" 1 plan "$WALL" "${COARSE[@]}" -o "$TMP/wall-plan.json"
err_has '^failed in [0-9.]+ m?s: .+'
if grep -q '"status": "failed"' "$TMP/wall-plan.json"; then pass; else fail "no failed plan written"; fi
run "plan a scene outside planner 1's assumptions" 1 plan "$ROOT/scenes/figure-1.json"
err_has '^invalid_scene in [0-9.]+ m?s: .*arms_layer'
out_has '"status": "invalid_scene"'
run "plan past its time limit" 1 plan "$ROOT/scenes/figure-2.json" --time-limit 0.000001
err_has '^timeout in '
out_has '"status": "timeout"'
run "plan with options out of range" 2 plan "$FREE" --options "$TMP/bad-grid.json" \
  -o "$TMP/never.json"
err_has '^options\.grid\[2\]: must be from 8 to 720 \(got 4\)$'
out_empty
if [[ ! -e "$TMP/never.json" ]]; then pass; else fail "a plan was written for bad options"; fi
run "plan with a misspelt option" 2 plan "$FREE" --options "$TMP/misspelt.json"
err_has '^options\.gird: unknown key'
run "plan with an options file that is not JSON" 2 plan "$FREE" --options "$TMP/not-json.json"
err_has '^options: '
run "plan with a missing options file" 2 plan "$FREE" --options "$TMP/no-such-options.json"
err_has "^cannot read '$TMP/no-such-options.json': No such file or directory$"
run "plan a bad scene" 2 plan "$TMP/bad-scene.json"
err_has '^scene\.arms\[0\]\.links\[1\]: '
out_empty
run "plan a missing scene" 2 plan "$TMP/no-such-scene.json"
err_has "^cannot read '$TMP/no-such-scene.json'"
run "plan with a grid too small" 2 plan "$FREE" --grid 2x32x40
err_has '--grid: NX and NY must be 4 to 1024, NTHETA 8 to 720 \(got 2x32x40\)'
run "plan with a grid that is not NXxNYxNTHETA" 2 plan "$FREE" --grid 32x32
err_has '--grid: must be NXxNYxNTHETA'
run "plan with a negative seed" 2 plan "$FREE" --seed -1
err_has '--seed: must be an unsigned 64-bit integer \(got -1\)'
run "plan with a zero time limit" 2 plan "$FREE" --time-limit 0
err_has '--time-limit: must be > 0'
run "plan with an unknown planner" 2 plan "$FREE" --planner 9
err_has '--planner: unknown planner 9 \(available: 1, 2, 3\)'

# ---- export ----
FIG2="$ROOT/scenes/figure-2.json"
FIG5="$ROOT/scenes/figure-5.json"
SCARA="$ROOT/tests/data/mappings/figure-2-scara.json"
PUMA="$ROOT/docs/examples/puma-mapping.json"
BASIC="$ROOT/tests/data/scenes/check-basic.json"
sed 's/"sign": -1, "offset": 0.5/"sign": 2, "offset": 0.5/' "$SCARA" >"$TMP/bad-mapping.json"
grep -q '"sign": 2' "$TMP/bad-mapping.json" || { echo "could not make the bad mapping" >&2; exit 2; }

run "export help" 0 export --help
out_has '^Usage: dualarm export \[OPTIONS\] SCENE PLAN'
for option in --format --rate --blend --mapping --output --plot; do out_has "$option"; done
run "plan figure 2 to export it" 0 plan "$FIG2" -o "$TMP/fig2-plan.json"
run "export a plan as JSON" 0 export "$FIG2" "$TMP/fig2-plan.json" -o "$TMP/fig2.json"
out_has "^wrote $TMP/fig2.json \([0-9]+\.[0-9]{2} s, [0-9]+ samples at 100 Hz, [0-9]+ grip events\)\$"
out_lines 1
if grep -q '^  "format": "dualarm-trajectory/1",$' "$TMP/fig2.json" &&
  grep -q '"joint_names": \["left_joint1", "left_joint2", "right_joint1", "right_joint2"\]' \
    "$TMP/fig2.json" && grep -q '"type": "grasp"' "$TMP/fig2.json" &&
  grep -q '"type": "release"' "$TMP/fig2.json"; then
  pass
else
  fail "fig2.json lacks the format, the joint names or the grip events"
fi
run "export a plan as CSV at 50 Hz" 0 export "$FIG2" "$TMP/fig2-plan.json" --format csv \
  --rate 50 -o "$TMP/fig2.csv"
out_has "^wrote $TMP/fig2.csv \(.* samples at 50 Hz, "
if [[ $(head -n 1 "$TMP/fig2.csv") == "time,left_joint1,left_joint2,right_joint1,right_joint2,left_grip,right_grip" ]]; then
  pass
else
  fail "the CSV header is $(head -n 1 "$TMP/fig2.csv")"
fi
if sed -n 2p "$TMP/fig2.csv" | grep -Eq '^0,.*,[01],[01]$' && sed -n 3p "$TMP/fig2.csv" | grep -q '^0.02,'; then
  pass
else
  fail "the CSV's first rows are not at 0 and 0.02 s"
fi
run "export the same plan as JSON at 50 Hz" 0 export "$FIG2" "$TMP/fig2-plan.json" --rate 50 -o "$TMP/fig2-50.json"
points=$(grep -c '"time_from_start"' "$TMP/fig2-50.json" || true)
events=$(grep -c '"type": ' "$TMP/fig2-50.json" || true)
rows=$(($(wc -l <"$TMP/fig2.csv") - 1))
if [[ $rows -eq $((points - events)) && $rows -gt 1 ]]; then pass; else
  fail "$rows CSV rows, $((points - events)) JSON points"
fi
run "export to standard output" 0 export "$FIG2" "$TMP/fig2-plan.json" --format csv -o -
out_has '^time,left_joint1,'
if cmp -s "$OUT" <("$BIN" export "$FIG2" "$TMP/fig2-plan.json" --format csv -o - 2>/dev/null); then
  pass
else
  fail "two exports of one plan differ"
fi
run "export with a plot" 0 export "$FIG2" "$TMP/fig2-plan.json" -o "$TMP/fig2b.json" --plot "$TMP/fig2.svg"
out_has "^wrote $TMP/fig2.svg\$"
panels=$(grep -c '<g class="joint"' "$TMP/fig2.svg" || true)
if [[ $panels -eq 4 ]]; then pass; else fail "$panels joint panels, expected 4"; fi
if grep -q 'class="event-label"' "$TMP/fig2.svg" && tail -n 1 "$TMP/fig2.svg" | grep -q '</svg>'; then
  pass
else
  fail "fig2.svg is not a whole plot with its events"
fi
if cmp -s "$TMP/fig2.json" "$TMP/fig2b.json"; then pass; else fail "--plot changed the trajectory"; fi
run "export with a mapping" 0 export "$FIG2" "$TMP/fig2-plan.json" --mapping "$SCARA" --format csv \
  -o "$TMP/fig2-scara.csv"
if head -n 1 "$TMP/fig2-scara.csv" | grep -q '^time,scara_l_lift,scara_l_shoulder,scara_l_elbow,scara_l_wrist,scara_r_lift,scara_r_shoulder,scara_r_elbow,scara_r_wrist,scara_l_grip,scara_r_grip$'; then
  pass
else
  fail "the mapped CSV header is $(head -n 1 "$TMP/fig2-scara.csv")"
fi
# held joints at their values in every row: scara_l's lift (0.2) and scara_r's wrist (-0.3)
if awk -F, 'NR > 1 && ($2 != "0.20000000000000001" || $9 != "-0.29999999999999999") { bad = 1 } END { exit bad }' \
  "$TMP/fig2-scara.csv"; then
  pass
else
  fail "a held joint moved"
fi
run "plan figure 5 with planner 3 to export it" 0 plan "$FIG5" --planner 3 --seed 1 -o "$TMP/fig5-plan.json"
run "export figure 5 onto the documented PUMA arms" 0 export "$FIG5" "$TMP/fig5-plan.json" \
  --mapping "$PUMA" -o "$TMP/fig5.json" --blend 0
if grep -q '^  "joint_names": \["puma_left_joint_1", "puma_left_joint_2", ' "$TMP/fig5.json" &&
  grep -q ', "puma_right_joint_6"\],$' "$TMP/fig5.json" &&
  grep -q '"name": "puma_right"' "$TMP/fig5.json"; then
  pass
else
  fail "fig5.json lacks the PUMA joints"
fi
run "export a plan the checker rejects" 2 export "$BASIC" "$ROOT/tests/data/plans/collision-with-block.json" \
  -o "$TMP/rejected.json"
err_has '^plan: rejected by the path checker at segment 4, waypoint 1 \(t=[0-9.]+\): collision: '
out_empty
if [[ ! -e "$TMP/rejected.json" ]]; then pass; else fail "a trajectory was written for a rejected plan"; fi
run "export a plan that is not solved" 2 export "$SIMPLE" "$TMP/failed-plan.json" -o "$TMP/x.json"
err_has '^plan\.status: must be solved to be timed \(got failed: no way around <the block>\)$'
run "export a malformed plan" 2 export "$SIMPLE" "$TMP/malformed-plan.json" -o "$TMP/x.json"
err_has '^plan\.segments\[0\]\.kind: '
run "export against a bad scene" 2 export "$TMP/bad-scene.json" "$TMP/good-plan.json" -o "$TMP/x.json"
err_has '^scene\.arms\[0\]\.links\[1\]: '
run "export with a bad mapping" 2 export "$FIG2" "$TMP/fig2-plan.json" --mapping "$TMP/bad-mapping.json" \
  -o "$TMP/x.json" --plot "$TMP/x.svg"
err_has '^mapping\.arms\[0\]\.map\[0\]\.sign: must be 1 or -1 \(got 2\)$'
run "export with an empty mapping file" 2 export "$FIG2" "$TMP/fig2-plan.json" --mapping "$TMP/empty.json" \
  -o "$TMP/x.json"
err_has "^cannot read '$TMP/empty.json': file is empty$"
run "export at a rate of 0" 2 export "$FIG2" "$TMP/fig2-plan.json" --rate 0 -o "$TMP/x.json"
err_has 'rate: must be from 1 to 10000 samples per second \(got 0\)'
run "export at a rate that is not a number" 2 export "$FIG2" "$TMP/fig2-plan.json" --rate fast -o "$TMP/x.json"
err_has 'rate'
run "export at too high a rate" 2 export "$FIG2" "$TMP/fig2-plan.json" --rate 20000 -o "$TMP/x.json"
err_has 'rate'
run "export an unknown format" 2 export "$FIG2" "$TMP/fig2-plan.json" --format xml -o "$TMP/x.json"
err_has "unknown format 'xml' \(formats: json, csv\)"
run "export with a negative blend" 2 export "$FIG2" "$TMP/fig2-plan.json" --blend -1 -o "$TMP/x.json"
err_has 'blend'
run "export without an output" 2 export "$FIG2" "$TMP/fig2-plan.json"
err_has 'output is required'
run "export without a plan" 2 export "$FIG2" -o "$TMP/x.json"
err_has 'PLAN is required'
if [[ ! -e "$TMP/x.json" && ! -e "$TMP/x.svg" ]]; then pass; else fail "a file was written for bad input"; fi

# figure-4's plan is proven free between its samples too, so it exports at any rate (a sampling
# checker once passed a plan whose swap crossed the bar between two samples, and 200 Hz found it)
run "plan figure-4 with planner 2" 0 plan "$ROOT/scenes/figure-4.json" --planner 2 -o "$TMP/fig4.json"
for rate in 200 250; do
  run "export figure-4 at $rate Hz" 0 export "$ROOT/scenes/figure-4.json" "$TMP/fig4.json" \
    --rate "$rate" -o "$TMP/fig4-$rate.json"
  out_has "^wrote $TMP/fig4-$rate.json \([0-9.]+ s, [0-9]+ samples at $rate Hz, "
done

# ---- link, and links in place of a scene ----
BASE_URL="http://127.0.0.1:8080/"
echo '{"grid": [32, 32, 40], "seed": 5}' >"$TMP/seed5.json"
run "link help" 0 link --help
out_has '^Usage: dualarm link \[OPTIONS\] SCENE'
for option in --options --base; do out_has "$option"; done
run "link a scene" 0 link "$FREE"
out_lines 1
out_has "^${BASE_URL//./\\.}#scene=[A-Za-z0-9_-]+\$"
err_empty
FREE_LINK=$(cat "$OUT")
run "link with options and a base" 0 link "$FREE" --options "$TMP/seed5.json" --base https://example.org/p
out_has '^https://example\.org/p#scene=[A-Za-z0-9_-]+$'
SEED5_LINK=$(cat "$OUT")
run "link a bad scene with bad options" 2 link "$TMP/bad-scene.json" --options "$TMP/bad-grid.json"
err_has '^scene\.arms\[0\]\.links\[1\]: '
err_has '^options\.grid\[2\]: must be from 8 to 720 \(got 4\)$'
out_empty
run "link with a base that has a fragment" 2 link "$FREE" --base 'http://x/#top'
err_has "^link: the base must not hold a '#'\$"
out_empty
run "link a missing scene" 2 link "$TMP/no-such-scene.json"
err_has "^cannot read '$TMP/no-such-scene.json': No such file or directory\$"

# the links of the shared vectors, made from files by the CLI
VECTORS="$ROOT/tests/data/links/vectors.json"
if command -v node >/dev/null; then
  node -e '
    const v = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8")).vectors;
    for (const c of v) {
      if (!c.scene_file || c.base === "") continue;
      console.log([c.name, c.scene_file, c.settings_text, c.base, c.link].join("\t"));
    }' "$VECTORS" >"$TMP/vectors.tsv"
  while IFS=$'\t' read -r name scene settings base link; do
    if [[ $settings == "{}" ]]; then
      run "link vector $name" 0 link "$ROOT/$scene" --base "$base"
    else
      printf '%s\n' "$settings" >"$TMP/vector-options.json"
      run "link vector $name" 0 link "$ROOT/$scene" --base "$base" --options "$TMP/vector-options.json"
    fi
    if [[ $(cat "$OUT") == "$link" ]]; then pass; else fail "the link differs from the vector's"; fi
  done <"$TMP/vectors.tsv"
fi

run "plan a link" 0 plan "$FREE_LINK" "${COARSE[@]}" --json
out_has '"status":"solved"'
run "plan a link with its settings" 0 plan "$SEED5_LINK"
out_has '^  "seed": 5,$'
run "plan a link, a flag over its settings" 0 plan "$SEED5_LINK" --seed 9
out_has '^  "seed": 9,$'
run "plan a link, an options file in place of its settings" 0 plan "$SEED5_LINK" \
  --options "$TMP/seed7.json"
out_has '^  "seed": 7,$'
# the CLI makes no link with bad settings; web/link.js does, as a hand-edited page could
if command -v node >/dev/null; then
  BAD_GRID_LINK=$(node --input-type=module -e '
    import { readFileSync } from "node:fs";
    const { encodeLink } = await import(process.argv[1]);
    console.log(encodeLink(readFileSync(process.argv[2], "utf8"), "{\"grid\":[32,32,4]}", ""));
  ' "$ROOT/web/link.js" "$FREE")
  run "plan a link whose settings are out of range" 2 plan "$BAD_GRID_LINK" -o "$TMP/never.json"
  err_has '^options\.grid\[2\]: must be from 8 to 720 \(got 4\)$'
  if [[ ! -e "$TMP/never.json" ]]; then pass; else fail "a plan was written for a bad link"; fi
fi
run "plan a broken link" 2 plan "${BASE_URL}#scene=Zm9v%" -o "$TMP/never.json"
err_has "^link: the payload is not base64url \(character 5 is '%'\)\$"
out_empty
if [[ ! -e "$TMP/never.json" ]]; then pass; else fail "a plan was written for a broken link"; fi
run "plan a link that is not DEFLATE" 2 plan "${BASE_URL}#scene=____"
err_has '^link: the payload is not raw DEFLATE data$'
run "plan a link too long" 2 plan "${BASE_URL}#scene=$(head -c 70001 /dev/zero | tr '\0' A)"
err_has '^link: the payload is longer than 65536 characters \(got 70001\)$'
SIMPLE_LINK=$("$BIN" link "$SIMPLE")
run "render a link" 0 render "$SIMPLE_LINK" -o "$TMP/link-scene.svg"
"$BIN" render "$SIMPLE" -o "$TMP/file-scene.svg" >/dev/null
if cmp -s "$TMP/link-scene.svg" "$TMP/file-scene.svg"; then pass; else
  fail "rendering the link differs from rendering its file"
fi
run "render a link with a plan" 0 render "$SIMPLE_LINK" "$TMP/good-plan.json" -o -
out_has 'class="panel"'
run "render a broken link" 2 render "${BASE_URL}#scene=" -o "$TMP/x.svg"
err_has '^link: the payload is empty$'
if [[ ! -e "$TMP/x.svg" ]]; then pass; else fail "an SVG was written for a broken link"; fi

# ---- bench ----
run "bench help" 0 bench --help
out_has '^Usage: dualarm bench \[OPTIONS\]'
for option in --runs --scene --planner; do out_has "$option"; done
run "bench one scene once" 0 bench --runs 1 --scene "$FREE" --scene "$ROOT/scenes/figure-1.json"
out_has '^dualarm bench: planner 1, 1 run per scene'
out_has '^machine: .+, [0-9]+ cores?; build: [A-Za-z ]+, .+, native$'
out_has '^scene +status +regrasps +stat +median +min +max$'
out_has '^p1-free +solved +[0-9]+ +time_ms( +[0-9]+\.[0-9]{3}){3}$'
out_has '^ +[a-z_]+_ms( +[0-9]+\.[0-9]{3}){3}$'
out_has '^figure-1 +skipped: .*arms_layer'
run "bench with no runs" 2 bench --runs 0 --scene "$FREE"
err_has 'runs'
run "bench a missing scene" 2 bench --scene "$TMP/no-such-scene.json"
err_has "^cannot read '$TMP/no-such-scene.json'"
run "bench says what the planners are" 0 bench --help
out_has '1 \(the paper.s first'
out_has '3 \(its third: redundant 3-link arms'
run "plan says what the planners are" 0 plan --help
out_has '2 \(its second: 2-link arms in'
out_has 'randomized, so --seed matters'
# seeds 1 to 2 of a scene that planner 1 solves, one it fails (about 0.3 s a run) and one it skips
WALL="$ROOT/scenes/p1-wall.json"
run "bench over seeds" 0 bench --seeds 2 --scene "$FREE" --scene "$WALL" --scene "$ROOT/scenes/figure-1.json"
out_has '^dualarm bench: planner 1, seeds 1 to 2, one run each per scene, default options'
out_has '^machine: .+, [0-9]+ cores?; build: [A-Za-z ]+, .+, native$'
out_has '^scene +runs +solved +rate +median +p95 +median_solved +p95_solved$'
out_has '^p1-free +2 +2 +100\.0%( +[0-9]+\.[0-9]{3}){4}$'
out_has '^p1-wall +2 +0 +0\.0%( +[0-9]+\.[0-9]{3}){2} +- +-$'
out_has '^ +not solved: 2 failed$'
out_has '^ +2  failed: no bar path at 128x128x120: '
out_has '^figure-1 +skipped: .*arms_layer'
run "bench over one seed" 0 bench --seeds 1 --scene "$FREE"
out_has '^dualarm bench: planner 1, seed 1, one run per scene'
out_has '^p1-free +1 +1 +100\.0%'
run "bench with runs and seeds" 2 bench --runs 2 --seeds 2 --scene "$FREE"
err_has 'excludes'
out_empty
run "bench with no seeds" 2 bench --seeds 0 --scene "$FREE"
err_has 'seeds'
mkdir -p "$TMP/bench-dir" "$TMP/no-scenes"
cp "$FREE" "$TMP/bench-dir/b.json"
cp "$ROOT/tests/data/scenes/p2-free.json" "$TMP/bench-dir/a.json"
: >"$TMP/bench-dir/notes.txt"
run "bench a scene folder" 0 bench --seeds 1 --planner 2 --scene-dir "$TMP/bench-dir"
if grep -En '^(a|b) ' "$OUT" | cut -d: -f2 | cut -c1 | tr -d '\n' | grep -qx ab; then pass; else
  fail "the folder's scenes are not a then b"
fi
out_has '^a +1 +1 +100\.0%'
out_has '^b +skipped: '
run "bench a folder without scenes" 2 bench --scene-dir "$TMP/no-scenes"
err_has "^no scenes in '$TMP/no-scenes'"
run "bench a missing folder" 2 bench --scene-dir "$TMP/no-such-dir"
err_has "^cannot read '$TMP/no-such-dir'"

# ---- generate ----
run "generate help" 0 generate --help
out_has '^Usage: dualarm generate \[OPTIONS\]'
for option in --count --seed --output; do out_has "$option"; done
run "generate three scenes" 0 generate --count 3 --seed 5 -o "$TMP/gen/a"
out_lines 3
for k in 1 2 3; do
  out_has "^wrote $TMP/gen/a/random-5-$k.json\$"
  if "$BIN" validate "$TMP/gen/a/random-5-$k.json" >"$TMP/validate-out" 2>&1 &&
    grep -qx "valid: random-5-$k" "$TMP/validate-out"; then
    pass
  else
    fail "random-5-$k is not valid"
  fi
done
if [[ $(find "$TMP/gen/a" -type f | wc -l) -eq 3 ]]; then pass; else fail "not 3 files in the folder"; fi
run "generate the same seed again" 0 generate --count 2 --seed 5 --output "$TMP/gen/b"
for k in 1 2; do
  if cmp -s "$TMP/gen/a/random-5-$k.json" "$TMP/gen/b/random-5-$k.json"; then pass; else
    fail "random-5-$k.json differs between two runs of the same seed"
  fi
done
run "generate another seed" 0 generate --seed 6 -o "$TMP/gen/c"
out_lines 1
if ! cmp -s "$TMP/gen/a/random-5-1.json" "$TMP/gen/c/random-6-1.json"; then pass; else
  fail "seeds 5 and 6 gave the same scene"
fi
if ! cmp -s "$TMP/gen/a/random-5-1.json" "$TMP/gen/a/random-5-2.json"; then pass; else
  fail "scenes 1 and 2 of seed 5 are the same"
fi
run "generate without a folder" 2 generate --count 1
err_has 'output'
out_empty
run "generate no scenes" 2 generate --count 0 -o "$TMP/gen/d"
err_has 'count'
run "generate too many scenes" 2 generate --count 10001 -o "$TMP/gen/d"
err_has 'count'
run "generate a count that is not a number" 2 generate --count two -o "$TMP/gen/d"
err_has 'count'
run "generate a negative seed" 2 generate --seed -1 -o "$TMP/gen/d"
err_has 'unsigned 64-bit integer'
if [[ ! -e "$TMP/gen/d" ]]; then pass; else fail "a folder was made for bad arguments"; fi
run "generate into a file" 2 generate -o "$FREE"
err_has "^cannot write into '$FREE': not a folder$"
out_empty

# ---- writes that cannot destroy, and output that must arrive ----
W="$TMP/writes"
mkdir -p "$W"
# no_temp_left DIR: a failed write removes its temporary file
no_temp_left() {
  local left
  left=$(find "$1" -name '.*.tmp-*' | head -n 1)
  if [[ -z $left ]]; then pass; else fail "a temporary file was left: $left"; fi
}
# under a file size limit the write fails (File too large) and the old plan stays, byte for byte
cp "$TMP/good-plan.json" "$W/v.json"
CASE="plan under ulimit -f"
rc=0
(ulimit -f 4 && exec "$BIN" plan "$FIG2" -o "$W/v.json") >"$OUT" 2>"$ERR" || rc=$?
if [[ $rc -eq 3 ]]; then pass; else fail "exit $rc, expected 3"; fi
err_has "^cannot write '$W/v.json': File too large$"
if cmp -s "$W/v.json" "$TMP/good-plan.json"; then pass; else fail "the old plan was changed"; fi
no_temp_left "$W"
CASE="export under ulimit -f"
cp "$TMP/good-plan.json" "$W/t.json"
rc=0
(ulimit -f 16 && exec "$BIN" export "$FIG2" "$TMP/fig2-plan.json" -o "$W/t.json") >"$OUT" 2>"$ERR" || rc=$?
if [[ $rc -eq 3 ]]; then pass; else fail "exit $rc, expected 3"; fi
if cmp -s "$W/t.json" "$TMP/good-plan.json"; then pass; else fail "the old file was changed"; fi
no_temp_left "$W"
rm -f "$W/v.json" "$W/t.json"

# a replaced file keeps its mode; a link is followed and stays a link
cp "$TMP/good-plan.json" "$W/kept.json"
chmod 640 "$W/kept.json"
ln -s kept.json "$W/link.json"
run "plan over a file through a link" 0 plan "$FREE" "${COARSE[@]}" -o "$W/link.json"
if [[ -L "$W/link.json" && $(stat -c %a "$W/kept.json") == 640 ]] &&
  grep -q '"status": "solved"' "$W/kept.json"; then
  pass
else
  fail "the link or the mode was not kept: $(ls -l "$W")"
fi
rm -f "$W/link.json" "$W/kept.json"

# exit 2 writes nothing: every output is checked before the first is written
run "export with a folder as the plot" 2 export "$FIG2" "$TMP/fig2-plan.json" -o "$W/new.json" --plot "$W"
err_has "^cannot write '$W': Is a directory$"
if [[ ! -e "$W/new.json" ]]; then pass; else fail "new.json was written on exit 2"; fi
run "export with the plot in a missing folder" 2 export "$FIG2" "$TMP/fig2-plan.json" -o "$W/new.json" \
  --plot "$W/no/such/plot.svg"
err_has "^cannot write '$W/no/such/plot.svg': No such file or directory$"
if [[ ! -e "$W/new.json" ]]; then pass; else fail "new.json was written on exit 2"; fi
run "export with -o and --plot naming one file" 2 export "$FIG2" "$TMP/fig2-plan.json" -o "$W/new.json" \
  --plot "$W/../writes/new.json"
err_has "^-o and --plot name the same file"
if [[ ! -e "$W/new.json" ]]; then pass; else fail "new.json was written on exit 2"; fi
run "plan into a folder" 2 plan "$FREE" "${COARSE[@]}" -o "$W"
err_has "^cannot write '$W': Is a directory$"
run "render under a file" 2 render "$SIMPLE" -o "$FREE/x.svg"
err_has "^cannot write '$FREE/x.svg': Not a directory$"
run "generate under a file" 2 generate -o "$FREE/sub"
err_has "^cannot make the folder '$FREE/sub': Not a directory$"
if [[ -z $(ls -A "$W") ]]; then pass; else fail "files were written on exit 2: $(ls -A "$W")"; fi

# a killed export leaves the old file: the plot goes to a FIFO that this shell holds open and does
# not drain, so the export blocks while writing it, after the trajectory's text is complete, until
# it is killed
CASE="export killed while writing"
K="$TMP/killed"
mkdir -p "$K"
mkfifo "$K/plot.svg"
plot_bytes=$(wc -c <"$TMP/fig2.svg")
# a pipe holds 16 pages (64 KiB): a longer plot cannot be written whole while it is not read
pipe_bytes=$((16 * $(getconf PAGESIZE)))
if [[ $plot_bytes -gt $((pipe_bytes + 4096)) ]]; then pass; else
  fail "the plot is $plot_bytes bytes, too short to fill a pipe of $pipe_bytes bytes"
fi
cp "$TMP/good-plan.json" "$K/existing.json"
exec 3<>"$K/plot.svg"
"$BIN" export "$FIG2" "$TMP/fig2-plan.json" -o "$K/existing.json" --plot "$K/plot.svg" >"$OUT" 2>"$ERR" &
pid=$!
# the plot's first bytes: the export is past the trajectory's write and blocked on the pipe
if read -r -t 120 -N 64 -u 3 _; then pass; else fail "no plot came through the pipe"; fi
# (the shell's "Killed" notice goes with the block's stderr)
{
  kill -KILL "$pid"
  wait "$pid" || true
} 2>/dev/null
exec 3<&-
if cmp -s "$K/existing.json" "$TMP/good-plan.json"; then pass; else fail "the old file was changed"; fi

# standard output that cannot be written is an error, for every verb that prints
if [[ -w /dev/full ]]; then
  # full NAME ARGS...: the verb's standard output goes to /dev/full
  full() {
    CASE="$1 > /dev/full"
    shift
    local rc=0
    : >"$OUT"
    "$BIN" "$@" >/dev/full 2>"$ERR" || rc=$?
    if [[ $rc -eq 3 ]]; then pass; else fail "exit $rc, expected 3"; fi
    err_has '^cannot write to standard output: No space left on device$'
  }
  full "link" link "$SIMPLE"
  full "validate" validate "$SIMPLE"
  full "validate --json" validate --json "$SIMPLE"
  full "validate --json of a bad scene" validate --json "$TMP/bad-scene.json"
  full "check" check "$SIMPLE" "$TMP/good-plan.json"
  full "check --json" check --json "$SIMPLE" "$TMP/good-plan.json"
  full "check of a rejected plan" check "$SIMPLE" "$TMP/bar-moves-plan.json"
  full "render -o -" render "$SIMPLE" -o -
  full "render" render "$SIMPLE" -o "$W/full.svg"
  full "plan" plan "$FREE" "${COARSE[@]}"
  full "export -o -" export "$FIG2" "$TMP/fig2-plan.json" -o -
  full "export --plot -" export "$FIG2" "$TMP/fig2-plan.json" -o "$W/full-t.json" --plot -
  full "bench" bench --runs 1 --scene "$FREE"
  full "generate" generate -o "$W/full-gen"
  full "help" --help
  full "version" --version
  full "verb help" plan --help
  rm -rf "$W"/full*
fi

# a document over the limit is refused with its own size, not the size read
truncate -s 20M "$TMP/20mib.json"
run "validate a 20 MiB file" 1 validate "$TMP/20mib.json"
err_has '^document is 20\.0 MiB, over the 16 MiB limit$'
run "validate a 20 MiB file as JSON" 1 validate --json "$TMP/20mib.json"
out_has '"errors":\["document is 20\.0 MiB, over the 16 MiB limit"\]'
run "check a 20 MiB plan" 2 check "$SIMPLE" "$TMP/20mib.json"
err_has '^plan: document is 20\.0 MiB, over the 16 MiB limit$'
run "plan with a 20 MiB options file" 2 plan "$SIMPLE" --options "$TMP/20mib.json"
err_has '^options: document is 20\.0 MiB, over the 16 MiB limit$'
CASE="validate 17 MiB from a pipe"
rc=0
"$BIN" validate /dev/stdin < <(head -c $((17 * 1024 * 1024)) /dev/zero) >"$OUT" 2>"$ERR" || rc=$?
if [[ $rc -eq 1 ]]; then pass; else fail "exit $rc, expected 1"; fi
err_has '^document is more than the 16 MiB limit$'
rm -f "$TMP/20mib.json"

# ---- docs/cli.md stays true to --help ----
DOC="$ROOT/docs/cli.md"
for verb in validate check render plan export link bench generate; do
  CASE="docs of $verb"
  "$BIN" "$verb" --help >"$OUT" 2>"$ERR"
  if grep -q "^## \`dualarm $verb " "$DOC"; then pass; else fail "no section for $verb"; fi
  for option in $(grep -Eo -- '--[a-z][a-z-]+' "$OUT" | sort -u); do
    [[ $option == --help ]] && continue
    if grep -q -- "\`$option" "$DOC"; then pass; else fail "$option is not documented"; fi
  done
done

# ---- the README's picture is what the renderer draws today ----
CASE="README picture"
if "$BIN" render "$ROOT/scenes/figure-1.json" -o - >"$OUT" 2>"$ERR" &&
  cmp -s "$OUT" "$ROOT/docs/figure-1.svg"; then
  pass
else
  fail "docs/figure-1.svg differs from 'dualarm render scenes/figure-1.json'; regenerate it"
fi

echo "$PASSED passed, $FAILED failed"
[[ $FAILED -eq 0 ]]
