#!/bin/sh
# The swarmnet run / scenarios / sweep / plot subcommands end to end:
#   swarmnet-commands.sh SWARMNET_BINARY SCENARIOS_DIR
#  1. bad scenario input (unknown key, wrong type, out-of-range value, vehicle
#     inside an obstacle, target outside the area, bad --set, unknown
#     scenario) exits 2, names file:line and key, and creates no database;
#  2. `swarmnet run` with a short duration records one run whose rows the
#     sqlite3 CLI reads (fig2: 3 flows, 4 vehicles' trajectories, params);
#  3. `scenarios --show` output parses back to the same scenario;
#  4. `plot` writes non-empty SVG and PNG files (file(1) says PNG) for a run
#     and for a sweep, and the sweep's 95% interval equals mean +- t s/sqrt(n)
#     recomputed here from the database with the tabulated t_{0.975,2}; it
#     plots into a folder named with a space, quotes and a dollar sign, hands
#     gnuplot the script path as its one argument (no shell), and explains a
#     gnuplot that fails or is missing.
# Exit 0 pass, 1 fail, 77 skipped (sqlite3, gnuplot or file missing).
set -u
SWARMNET=${1:?usage: swarmnet-commands.sh SWARMNET SCENARIOS_DIR}
SCEN=${2:?usage: swarmnet-commands.sh SWARMNET SCENARIOS_DIR}
for tool in sqlite3 gnuplot file; do
  command -v $tool >/dev/null || { echo "swarmnet-commands: $tool not found"; exit 77; }
done
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
cd "$TMP" || exit 1
fail() { echo "swarmnet-commands: FAIL: $*"; exit 1; }
q() { sqlite3 -batch -noheader "$1" "$2"; }

# --- 1. bad input: exit 2, message, no database -------------------------
"$SWARMNET" scenarios --show fig2 >base.toml || fail "scenarios --show fig2"
# expect_bad NAME PATTERN swarmnet-args...
expect_bad() {
  name=$1; pattern=$2; shift 2
  rm -f bad.db
  "$SWARMNET" "$@" --db bad.db >out.txt 2>err.txt
  rc=$?
  [ $rc = 2 ] || fail "$name: exit $rc, expected 2: $(cat err.txt)"
  grep -q -- "$pattern" err.txt || fail "$name: message lacks '$pattern': $(cat err.txt)"
  [ ! -e bad.db ] || fail "$name: the database was created"
  echo "ok: $name: $(head -1 err.txt)"
}
line_of() { grep -n -- "$1" base.toml | head -1 | cut -d: -f1; }
# Append a key to the [radio] table by rewriting one line.
L=$(line_of '^rts_cts')
sed "${L}a colour = 3" base.toml >unknown.toml
expect_bad unknown-key "unknown.toml:$((L + 1)): radio.colour: unknown key; allowed here:" run unknown.toml
L=$(line_of '^duration')
sed "${L}s/.*/duration = \"long\"/" base.toml >type.toml
expect_bad wrong-type "type.toml:$L: run.duration: got a string; allowed: a number > 0" run type.toml
L=$(line_of '^max_salvage_count')
sed "${L}s/.*/max_salvage_count = 99/" base.toml >range.toml
expect_bad out-of-range "range.toml:$L: dsr.max_salvage_count: 99 is out of range; allowed: an integer in 0..15" run range.toml
# Vehicle 0 onto the centre of obstacle 0, (6, 6).
L=$(line_of '^starts')
sed "${L}s/starts = \[\[[^]]*\]/starts = [[6, 6]/" base.toml >inside.toml
expect_bad vehicle-inside-obstacle "inside.toml:$L: vehicles\[0\].*inside world.obstacles\[0\]" run inside.toml
L=$(grep -n '^\[target\]' base.toml | cut -d: -f1); L=$((L + 1))
sed "${L}s/.*/center = [45, 30]/" base.toml >outside.toml
expect_bad target-outside-area "outside.toml:$L: target.center.*outside the area" run outside.toml
expect_bad bad-set-key "\-\-set: radio.colour: unknown key" run fig2 --set radio.colour=2
expect_bad bad-set-type "\-\-set: controller.algorithm: got a string" run fig2 --set controller.algorithm=two
expect_bad bad-set-range "\-\-set: controller.algorithm: 3 is out of range; allowed: an integer in 1..2" run fig2 --set controller.algorithm=3
expect_bad bad-set-geometry "target.center.*outside the area" run fig2 --set "target.center=[50, 50]"
expect_bad unknown-scenario "fig9: no such scenario file, and not a built-in" run fig9
printf 'base = "fig2"\nreplications = 2\n[parameters]\n"radio.colour" = [1]\n' >badsweep.toml
expect_bad bad-sweep-param "radio.colour: unknown key" sweep badsweep.toml

# --- 2. one run end to end ------------------------------------------------
"$SWARMNET" run --set run.duration=10 --db r.db >run.txt 2>run.err || fail "run: $(cat run.err)"
grep -q "^1 *0->3" run.txt || fail "summary lacks flow 1: $(cat run.txt)"
grep -q "vehicles: 4, alive" run.txt || fail "summary lacks vehicles: $(cat run.txt)"
[ "$(q r.db "SELECT count(*) FROM runs WHERE status = 'ok' AND algorithm = 'alg1'")" = 1 ] || fail "runs row"
[ "$(q r.db "SELECT count(*) FROM flows")" = 3 ] || fail "flows rows: $(q r.db "SELECT count(*) FROM flows")"
[ "$(q r.db "SELECT count(DISTINCT node) FROM trajectories")" = 4 ] || fail "trajectories"
[ "$(q r.db "SELECT value FROM params WHERE name = 'run.duration'")" = 10 ] || fail "params run.duration"
[ "$(q r.db "SELECT count(*) FROM flow_snapshots WHERE flow_id = 1")" -ge 10 ] || fail "flow_snapshots"
[ "$(q r.db "SELECT count(*) FROM world WHERE kind = 'obstacle'")" = 9 ] || fail "world obstacles"
[ "$(q r.db "SELECT count(*) FROM node_stats")" -gt 0 ] || fail "node_stats"
TX=$(q r.db "SELECT tx_packets FROM flows WHERE flow_id = 1")
grep -Eq "^1 +0->3 +[0-9.]+ +$TX " run.txt || fail "summary tx differs from the database ($TX)"
echo "ok: run recorded (flows: $(q r.db "SELECT group_concat(rx_packets) FROM flows"))"

# --- 3. --show round trip ----------------------------------------------------
"$SWARMNET" scenarios --show base.toml --set run.duration=10 >shown.toml || fail "--show file"
"$SWARMNET" scenarios --show fig2 --set run.duration=10 >shown2.toml || fail "--show fig2"
cmp -s shown.toml shown2.toml || fail "--show of the dumped file differs from the built-in"
"$SWARMNET" scenarios | grep -q "^fig5 " || fail "scenarios list"

# --- 3b. resume keys: the resolved scenario's content, the base found from the sweep file
mkdir -p sw other
"$SWARMNET" scenarios --show fig2 --set run.duration=3 >sw/mybase.toml || fail "show for resume"
printf 'base = "mybase.toml"\nname = "edit"\nreplications = 2\n' >sw/edit.toml
"$SWARMNET" sweep sw/edit.toml --db e.db >e1.txt 2>&1 || fail "edit sweep 1: $(cat e1.txt)"
grep -q "2 runs, 0 already done, 2 ran now" e1.txt || fail "edit sweep 1: $(cat e1.txt)"
(cd other && "$SWARMNET" sweep ../sw/edit.toml --db ../e.db >../e2.txt 2>&1) || fail "edit sweep 2: $(cat e2.txt)"
grep -q "2 runs, 2 already done, 0 ran now" e2.txt || fail "same sweep from another directory re-ran: $(cat e2.txt)"
sed -i 's/^detection_range = .*/detection_range = 4/' sw/mybase.toml
"$SWARMNET" sweep sw/edit.toml --db e.db >e3.txt 2>&1 || fail "edit sweep 3: $(cat e3.txt)"
grep -q "2 runs, 0 already done, 2 ran now" e3.txt || fail "an edited base kept old results as done: $(cat e3.txt)"
[ "$(q e.db "SELECT count(*) FROM runs WHERE sweep = 'edit'")" = 4 ] || fail "edit sweep rows"
echo "ok: resume keys follow the resolved scenario, not the working directory"

# --- 4. plots ------------------------------------------------------------------
"$SWARMNET" plot r.db --out plots >plot.txt 2>&1 || fail "plot run: $(cat plot.txt)"
for f in trajectories throughput; do
  [ -s plots/$f.svg ] || fail "plots/$f.svg empty"
  [ -s plots/$f.png ] || fail "plots/$f.png empty"
  file plots/$f.png | grep -q "PNG image data" || fail "plots/$f.png is not a PNG"
  grep -q "<svg" plots/$f.svg || fail "plots/$f.svg is not SVG"
done
[ ! -e plots/connectivity.svg ] || fail "a run without connectivity rows got a connectivity plot"
# With connectivity.enabled: lambda2 and components under the throughput.
"$SWARMNET" run fig2 --set run.duration=8 --set connectivity.enabled=true --db c.db --no-progress >c.txt 2>&1 ||
  fail "run with connectivity: $(cat c.txt)"
[ "$(q c.db "SELECT count(*) FROM connectivity")" -ge 8 ] || fail "connectivity rows"
"$SWARMNET" plot c.db --out cplots >plot.txt 2>&1 || fail "plot connectivity: $(cat plot.txt)"
grep -q "connectivity.svg, connectivity.png" plot.txt || fail "plot did not name connectivity: $(cat plot.txt)"
[ -s cplots/connectivity.svg ] && grep -q "<svg" cplots/connectivity.svg || fail "cplots/connectivity.svg"
file cplots/connectivity.png | grep -q "PNG image data" || fail "cplots/connectivity.png is not a PNG"
grep -q "components" cplots/connectivity.gp || fail "connectivity.gp draws no components"
echo "ok: connectivity plot"
printf 'base = "fig2"\nname = "s"\nreplications = 3\n[parameters]\n"radio.data_rate_mbps" = [2, 11]\n"run.duration" = [5]\n' >small.toml
"$SWARMNET" sweep small.toml --db s.db -j 2 >sweep.txt 2>&1 || fail "sweep: $(cat sweep.txt)"
[ "$(q s.db "SELECT count(*) FROM runs WHERE sweep = 's' AND status = 'ok'")" = 6 ] || fail "sweep runs"
# Titles name the scenario, the run number (runs.run) and the run_id as such.
grep -q "set title 'fig2 (alg1), seed 1 run 1 -- run_id 1: trajectories' noenhanced" plots/trajectories.gp ||
  fail "trajectory title: $(grep 'set title' plots/trajectories.gp)"
"$SWARMNET" plot s.db --sweep s --param radio.data_rate_mbps --metric delivery.flow1 --out plots >plot.txt 2>&1 || fail "plot sweep: $(cat plot.txt)"
P=plots/delivery.flow1-vs-radio.data_rate_mbps
[ -s $P.svg ] && [ -s $P.png ] || fail "sweep plot files"
file $P.png | grep -q "PNG image data" || fail "$P.png is not a PNG"
# Independent recomputation of the interval for data rate 2: sample sd over
# the three runs, t_{0.975,2} = 4.302652729749464 (Student t table).
WANT=$(q s.db "SELECT f.rx_packets * 1.0 / f.tx_packets FROM runs r JOIN flows f ON f.run_id = r.run_id AND f.flow_id = 1
  JOIN params p ON p.run_id = r.run_id AND p.name = 'radio.data_rate_mbps' AND p.value = '2'" |
  awk '{ x[NR] = $1; s += $1 } END { m = s / NR; for (i = 1; i <= NR; i++) v += (x[i] - m)^2;
         printf "%.9g %.9g\n", m, 4.302652729749464 * sqrt(v / (NR - 1)) / sqrt(NR) }')
GOT=$(awk '$1 == "2" { printf "%.9g %.9g\n", $3, $4 }' $P.dat)
[ "$WANT" = "$GOT" ] || fail "95% interval: plot has '$GOT', recomputed '$WANT'"
echo "ok: plots (sweep mean and half-width $GOT)"
# A scenario (runs.scenario: the file as given) and a sweep named with a
# single quote, a double quote and a backslash: gnuplot reads every title as
# written (a quote doubled inside '...', nothing else special) and exits 0;
# category labels of a string parameter come from xtics, quoted the same way.
ODDNAME="it's \"q\" \\ x.toml"
cp base.toml "$ODDNAME"
"$SWARMNET" run "$ODDNAME" --set run.duration=2 --db odd.db --no-progress >odd.txt 2>&1 ||
  fail "run $ODDNAME: $(cat odd.txt)"
"$SWARMNET" plot odd.db --out oddq >plot.txt 2>&1 || fail "plot of $ODDNAME: $(cat plot.txt)"
WANT="set title 'it''s \"q\" \\ x.toml (alg1), seed 1 run 1 -- run_id 1: trajectories' noenhanced"
grep -qxF "$WANT" oddq/trajectories.gp || fail "quoted title: $(grep 'set title' oddq/trajectories.gp)"
printf 'base = "%s"\nname = "it'"'"'s \\"q\\" \\\\"\n[parameters]\n"exchange.mode" = ["ideal", "inband"]\n"run.duration" = 2\n' \
  "it's \\\"q\\\" \\\\ x.toml" >oddsweep.toml
"$SWARMNET" sweep oddsweep.toml --db odd.db >sweep.txt 2>&1 || fail "odd sweep: $(cat sweep.txt) $(cat oddsweep.toml)"
"$SWARMNET" plot odd.db --sweep "it's \"q\" \\" --param exchange.mode --metric sim_time_s --out oddq \
  >plot.txt 2>&1 || fail "plot of the odd sweep: $(cat plot.txt)"
WANT="set title 'sweep it''s \"q\" \\: sim_time_s vs exchange.mode (mean, 95% CI)' noenhanced"
grep -qxF "$WANT" oddq/sim_time_s-vs-exchange.mode.gp ||
  fail "quoted sweep title: $(grep 'set title' oddq/sim_time_s-vs-exchange.mode.gp)"
grep -qF "set xtics ('ideal' 0, 'inband' 1) noenhanced" oddq/sim_time_s-vs-exchange.mode.gp ||
  fail "category labels: $(grep 'xtics' oddq/sim_time_s-vs-exchange.mode.gp)"
[ -s oddq/sim_time_s-vs-exchange.mode.png ] || fail "odd sweep plot missing"
echo "ok: titles with ' \" and \\ reach gnuplot intact"
# An output folder with a space, quotes and a dollar sign in its name: gnuplot
# runs without a shell (the script path is its one argument) and the scripts
# quote the folder the way gnuplot reads it.
ODD="$TMP/odd plots/it's \"q\" \$HOME"
"$SWARMNET" plot r.db --out "$ODD" >plot.txt 2>&1 || fail "plot into '$ODD': $(cat plot.txt)"
for f in trajectories throughput; do
  grep -q "<svg" "$ODD/$f.svg" || fail "$ODD/$f.svg is not SVG"
  file "$ODD/$f.png" | grep -q "PNG image data" || fail "$ODD/$f.png is not a PNG"
done
# What gnuplot is given, seen by a stand-in on PATH: one argument, the path as is.
mkdir fakebin
printf '#!/bin/sh\nprintf "%%s\\n" "$#" "$@" >>"%s/gnuplot-args.txt"\nexit ${FAKE_GNUPLOT_RC:-0}\n' "$TMP" >fakebin/gnuplot
chmod +x fakebin/gnuplot
PATH="$TMP/fakebin:$PATH" "$SWARMNET" plot r.db --out "$ODD" >plot.txt 2>&1 || fail "plot with the stand-in: $(cat plot.txt)"
printf '1\n%s\n1\n%s\n' "$ODD/trajectories.gp" "$ODD/throughput.gp" >want-args.txt
cmp -s want-args.txt gnuplot-args.txt || fail "gnuplot's arguments: $(cat gnuplot-args.txt)"
# gnuplot failing, and missing: exit 1 with the reason and the hint.
FAKE_GNUPLOT_RC=3 PATH="$TMP/fakebin:$PATH" "$SWARMNET" plot r.db --out "$ODD" >plot.txt 2>&1
rc=$?
[ $rc = 1 ] || fail "failing gnuplot: exit $rc"
grep -qF "gnuplot failed on $ODD/trajectories.gp (exit status 3); is gnuplot installed" plot.txt ||
  fail "failing gnuplot: $(cat plot.txt)"
PATH=/nonexistent "$SWARMNET" plot r.db --out "$ODD" >plot.txt 2>&1
rc=$?
[ $rc = 1 ] || fail "missing gnuplot: exit $rc"
grep -qF "gnuplot failed on $ODD/trajectories.gp (cannot start it: No such file or directory); is gnuplot installed" plot.txt ||
  fail "missing gnuplot: $(cat plot.txt)"
echo "ok: plot paths with a space and quotes; gnuplot gets one argument; failures explained"
echo "swarmnet-commands: PASS"
