#!/bin/sh
# `swarmnet replay` without a browser (the page itself: tests/browser/):
#  1. a run's page is one self-contained file: no external script, style,
#     image or URL; it carries the viewer and the run's data.
#  2. --sweep writes an index linking each completed run's page, and lists
#     a failed run without a link.
#  3. bad input exits 2 naming what is wrong: a missing database, an unknown
#     --run, a failed run, an unknown --sweep, --out naming a directory.
# Exit 0 pass, 1 fail, 77 skipped (sqlite3 missing).
set -eu
SWARMNET=$1
command -v sqlite3 >/dev/null || { echo "SKIP: sqlite3 missing"; exit 77; }
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
cd "$W"
fail() { echo "FAIL: $*" >&2; exit 1; }

# --- 1. one run ---
"$SWARMNET" run fig2 --set run.duration=8 --db r.db --no-progress >/dev/null
"$SWARMNET" replay r.db --out "out dir/fig2.html" >replay.txt || fail "replay: $(cat replay.txt)"
P="out dir/fig2.html"
[ -s "$P" ] || fail "no page written"
grep -q "wrote .*fig2.html (.* kB): run_id 1, fig2" replay.txt || fail "summary line: $(cat replay.txt)"
grep -q '<script type="application/json" id="replay-data">{' "$P" || fail "no inline data"
grep -q 'SN.decode = function' "$P" || fail "the viewer script is not inlined"
if grep -Eiq '<script[^>]* src=|<link |https?://|<img ' "$P"; then
  fail "the page refers to something outside itself: $(grep -Eio '<script[^>]* src=[^>]*|<link [^>]*|https?://[^ "]*|<img [^>]*' "$P" | head -3)"
fi
echo "ok: self-contained page, $(wc -c <"$P") bytes"
# A stored text that looks like markup stays data: the page still has its
# two script elements only.
cp r.db odd.db
sqlite3 odd.db "UPDATE runs SET scenario = '</script><!--<script>x' WHERE run_id = 1"
"$SWARMNET" replay odd.db --out odd.html >/dev/null
N=$(grep -o '</script>' odd.html | wc -l)
[ "$N" = 2 ] || fail "a scenario name with </script> changed the page's structure ($N script ends)"
grep -q '&lt;/script&gt;&lt;!--&lt;script&gt;x' odd.html || fail "the title does not escape the scenario name"
echo "ok: markup in stored text is escaped"

# --- 2. a sweep ---
cat >s.toml <<'TOML'
base = "fig2"
name = "replay-sweep"
replications = 2
[parameters]
"run.duration" = [5]
TOML
"$SWARMNET" sweep s.toml --db s.db -j 1 >/dev/null 2>&1 || fail "sweep"
sqlite3 s.db "INSERT INTO runs (sweep, run_key, scenario, seed, run, status, error) VALUES ('replay-sweep', 'broken', 'fig2', 9, 9, 'failed', 'it broke')"
"$SWARMNET" replay s.db --sweep replay-sweep --out idx/index.html >sweep.txt || fail "replay --sweep: $(cat sweep.txt)"
grep -q "3 runs of sweep replay-sweep, 2 replays" sweep.txt || fail "sweep summary: $(cat sweep.txt)"
for id in 1 2; do
  [ -s "idx/index-run$id.html" ] || fail "no idx/index-run$id.html"
  grep -q "href=\"index-run$id.html\"" idx/index.html || fail "index lacks a link to run $id"
done
grep -q "failed: it broke" idx/index.html || fail "index does not list the failed run"
echo "ok: sweep index"

# --- 3. bad input ---
expect2() {  # expect2 MESSAGE COMMAND...
  msg=$1; shift
  set +e; "$@" >out.txt 2>err.txt; rc=$?; set -e
  [ "$rc" = 2 ] || fail "$*: exit $rc, expected 2 ($(cat err.txt))"
  grep -qF -- "$msg" err.txt || fail "$*: stderr lacks '$msg': $(cat err.txt)"
  echo "ok: $* -> exit 2: $(head -1 err.txt)"
}
expect2 "nothere.db" "$SWARMNET" replay nothere.db --out x.html
expect2 "--run 99: r.db: no run with run_id 99" "$SWARMNET" replay r.db --run 99 --out x.html
FAILED=$(sqlite3 s.db "SELECT run_id FROM runs WHERE status = 'failed'")
expect2 "--run $FAILED: the run failed (it broke)" "$SWARMNET" replay s.db --run "$FAILED" --out x.html
expect2 "--sweep nope: no runs of that sweep in s.db (sweeps: replay-sweep)" "$SWARMNET" replay s.db --sweep nope --out x.html
mkdir adir
expect2 "--out adir: must name a file" "$SWARMNET" replay r.db --out adir
[ ! -e x.html ] || fail "a failed replay wrote x.html"
echo "ok: replay"
