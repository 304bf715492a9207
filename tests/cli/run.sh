#!/usr/bin/env bash
# run.sh -- the command-line test layer (make test runs it after Criterion).
#
#   1. every `build/gallop ...` line of the ```sh blocks of README.md and
#      docs/cli.md, shortened by fast.sed, run from a scratch directory:
#      exit status 0 and the key output of expect.txt;
#   2. --help of every command (exit 0), --version, the man page and the
#      help agreeing option for option (both come from the option tables);
#   3. usage errors: a missing value, an unknown option with a suggestion,
#      an unknown command, a bad --set, exit status 2;
#   4. outputs: a missing directory is created, an unwritable path is
#      refused before anything is computed, defaults go to the current
#      directory; tables found through the installed data directory;
#   5. onset --worst-ice-angle prints its table and writes its CSV, "none"
#      rows included; onset --curve refuses bad keys and ranges (exit 2)
#      and writes its CSV (5f);
#   5e. tests/cli/reliability.sh: the reproducers of issue 25;
#   6. make install into a DESTDIR, gallop check on an installed model from
#      another directory, make uninstall leaves nothing.
# Prints one line per check and `cli tests: N passed, M failed`; exit 1 on
# any failure.  Its numbers for docs/verification.md come from
# scripts/verification_numbers.sh, not from here.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
G=${GALLOP:-build/gallop}
case $G in /*) ;; *) G=$root/$G ;; esac
T=$(mktemp -d /tmp/gallop_cli.XXXXXX)
numbers=${CLI_NUMBERS:-$root/build/cli_numbers.txt}
trap 'rm -rf "$T"' EXIT
pass=0 fail=0
ok() { pass=$((pass + 1)); echo "ok   $*"; }
bad() { fail=$((fail + 1)); echo "FAIL $*"; }

# run NAME EXPECTED_RC PATTERN CMD...: CMD's status must be EXPECTED_RC and
# its stdout+stderr must match PATTERN (grep -E)
run() {
  local name=$1 want=$2 pat=$3; shift 3
  "$@" > "$T/out" 2>&1
  local rc=$?
  if [ "$rc" -ne "$want" ]; then bad "$name: exit $rc, expected $want"; sed 's/^/     | /' "$T/out" | tail -5; return; fi
  if ! grep -Eq -- "$pat" "$T/out"; then bad "$name: no line matching /$pat/"; sed 's/^/     | /' "$T/out" | tail -5; return; fi
  ok "$name"
}

# 1. the documented commands
doc_cmds() {
  for f in "$root/README.md" "$root/docs/cli.md"; do
    # a command continued with a trailing backslash is joined into one line
    awk '/^```sh/ { on = 1; next } /^```/ { on = 0 }
         on && (cont || /^build\/gallop /) { sub(/[ \t]+#.*$/, ""); line = line $0
           if (line ~ /\\$/) { sub(/[ \t]*\\$/, " ", line); cont = 1; next }
           gsub(/[ \t]+/, " ", line); print line; line = ""; cont = 0 }' "$f"
  done
}
mkdir -p "$T/work"
n_doc=0
while IFS= read -r line; do
  n_doc=$((n_doc + 1))
  cmdline=$(printf '%s\n' "$line" | sed -E -f "$here/fast.sed" \
            -e "s#^build/gallop#$G#" -e "s#(^| )models/#\\1$root/models/#g" -e "s#MODEL#$root/models/benchmark/benchmark.cfg#")
  sub=$(printf '%s\n' "$line" | awk '{ print $2 }')
  pat=$(awk -v c="$sub" '$1 == c { $1 = ""; sub(/^ +/, ""); print; exit }' "$here/expect.txt")
  [ -n "$pat" ] || pat='.'
  case " $line " in *" --help "*) pat='^usage: gallop ' ;; *" --version "*) pat='^git_commit = ' ;; esac
  cd "$T/work" || exit 1
  # shellcheck disable=SC2086
  run "docs: $line" 0 "$pat" $cmdline
  cd "$root" || exit 1
done < <(doc_cmds)
[ "$n_doc" -ge 8 ] && ok "docs: $n_doc documented commands found" || bad "docs: only $n_doc documented commands found"

# 2. help, version, man page
cmds=$("$G" help | awk '/^commands:$/ { on = 1; next } on && /^  [a-z]/ { print $1 } on && /^$/ { exit }' | grep -v '^help$')
[ "$(echo "$cmds" | wc -w)" -ge 8 ] && ok "help: $(echo $cmds) listed" || bad "help: commands missing: $cmds"
"$G" help --man > "$T/gallop.1" 2>&1 || bad "help --man: exit status"
for c in $cmds; do
  run "$c --help" 0 "^usage: gallop $c " "$G" "$c" --help
  # every option of `COMMAND --help` in the man page's section of COMMAND, and back
  "$G" "$c" --help | sed -n '/^options:$/,/^$/p' | grep -oE '^  --[a-z-]+' | tr -d ' ' | sort > "$T/h"
  awk -v c="$c" '/^\.S[SH]/ { on = ($0 ~ "^\\.SS \"gallop " c " ") } on && prev == ".TP" { print } { prev = $0 }' "$T/gallop.1" \
    | grep -oE '^\.BI? \\-\\-[a-z\\-]+' | sed -e 's/^\.BI* //' -e 's/\\-/-/g' | sort > "$T/m"
  if [ -s "$T/h" ] || [ "$c" = check ]; then
    cmp -s "$T/h" "$T/m" && ok "$c: --help and the man page list the same $(wc -l < "$T/h") options" \
      || { bad "$c: --help and the man page differ"; diff "$T/h" "$T/m" | head -5; }
  else bad "$c: --help lists no options"; fi
  # and `gallop help` has every one of them
  "$G" help > "$T/help"
  miss=$(while read -r o; do grep -q -- "  $o" "$T/help" || echo "$o"; done < "$T/h")
  [ -z "$miss" ] && ok "$c: gallop help lists every option" || bad "$c: gallop help misses $miss"
done
run "--version" 0 '^sundials = [0-9]' "$G" --version
run "--version: git commit" 0 '^git_commit = ' "$G" --version
run "--version: KLU, NLopt, LAPACK, BLAS" 0 '^blas = ' "$G" --version
"$G" --version > "$T/version.out"
for k in suitesparse nlopt lapack; do grep -q "^$k = [0-9]" "$T/version.out" || bad "--version: no $k"; done

# 3. usage errors
S1=$root/models/benchmark/S1_paper16.cfg
run "missing value" 2 'option --out needs a value FILE' "$G" modes "$S1" --out
run "missing value before an option" 2 "option --out needs a value FILE \\(got the option '--wind'\\)" "$G" modes "$S1" --out --wind 3
run "unknown option suggestion" 2 'did you mean --wind-range\?' "$G" stability "$S1" --wind-rnage 0:1 --out x.csv
run "unknown command suggestion" 2 'did you mean check\?' "$G" chek "$S1"
run "check --help is not a file" 0 '^usage: gallop check MODEL' "$G" check --help
run "missing MODEL" 2 'missing MODEL' "$G" static
run "bad range" 2 'wants A:B or A:B:STEP' "$G" stability "$S1" --wind-range 0:x --out x.csv
run "bad --set" 2 "--set needs KEY=VALUE" "$G" check "$S1" --set ice.angle
run "--set through the reader" 1 "key 'cable.elements'" "$G" check "$S1" --set cable.elements=0
run "--ice-angle is --set ice.angle" 0 '^ice_angle = 33 deg' "$G" check "$S1" --ice-angle 33
run "--steps bounded as static.steps" 2 'must lie within \[1, 10000\]' "$G" static "$S1" --steps 100000000
run "orbit --wind required" 2 '--wind is required' "$G" orbit "$S1"
run "onset --step still accepted" 0 'deprecated' "$G" onset "$S1" --wind-range 0:2 --step 1 --out "$T/o.csv"

# 4. outputs and paths
run "missing directories created" 0 '^converged = yes' "$G" static "$S1" --nodes "$T/new/dir/n.csv"
[ -s "$T/new/dir/n.csv" ] && [ -s "$T/new/dir/n.csv.meta" ] && ok "nodes CSV and .meta written" || bad "nodes CSV not written"
grep -qiE 'written|[0-9]{4}-[0-9]{2}-[0-9]{2}T' "$T/new/dir/n.csv.meta" && bad ".meta carries a time stamp" || ok ".meta has no time stamp"
grep -q '^sundials = ' "$T/new/dir/n.csv.meta" && grep -q '^git_commit = ' "$T/new/dir/n.csv.meta" \
  && ok ".meta records the versions" || bad ".meta lacks the versions"
mkdir -p "$T/ro" && chmod 555 "$T/ro"
if [ "$(id -u)" -ne 0 ]; then
  run "unwritable output refused" 1 "cannot write $T/ro/x.csv" "$G" run "$S1" --wind 10 --duration 600 --out "$T/ro/x.csv"
fi
touch "$T/afile"
start=$(date +%s)
run "output under a file refused before computing" 1 "cannot write $T/afile/x.csv" \
  "$G" run "$S1" --wind 10 --duration 600 --out "$T/afile/x.csv"
[ $(( $(date +%s) - start )) -le 2 ] && ok "... and at once" || bad "the unwritable output was found late"
mkdir -p "$T/cwd" && cd "$T/cwd" && "$G" onset "$S1" --wind-range 0:2:1 > /dev/null 2>&1
[ -f "$T/cwd/onset_S1_paper16.csv" ] && ok "onset's default output in the current directory" || bad "onset's default output not in the current directory"
cd "$root" || exit 1
cp "$S1" "$T/S1_elsewhere.cfg"
run "table not found: where the reader looked (absolute paths)" 1 "looked in /.*u_ice_representative.csv \\(beside the model\\) and .*models/aero/u_ice_representative.csv" \
  env GALLOP_DATADIR="$T/nowhere" "$G" check "$T/S1_elsewhere.cfg"
run "table found in the data directory" 0 '^valid = yes' env GALLOP_DATADIR="$root" "$G" check "$T/S1_elsewhere.cfg"

# 5. the worst-ice-angle table: every angle printed and written, none rows too
run "worst ice angle: table printed" 0 '^ice_angle_evaluation = 1: ' \
  "$G" onset "$S1" --worst-ice-angle --wind-range 0:1:0.5 --global-evals 3 --local-evals 0 \
  --out "$T/w.csv" --angles-out "$T/wa.csv"
[ "$(grep -c ',none$' "$T/wa.csv" 2>/dev/null)" -ge 1 ] && [ "$(wc -l < "$T/wa.csv")" -eq 4 ] \
  && ok "worst ice angle: CSV with its none rows" || bad "worst ice angle: CSV $(cat "$T/wa.csv" 2>/dev/null | tr '\n' ' ')"
[ -f "$T/w.csv" ] && ok "worst ice angle: --out written though no onset" || bad "worst ice angle: no --out"

# 5b. compare: skipped integrators as rows with their reason, the case on
#     every row, the figure's title and rtol labels
run "compare on the DAE" 0 '^cvode = skipped' "$G" compare "$S1" --wind 10 --duration 1 --tolerances 1e-3 \
  --out "$T/cmp/c.csv"
grep -q '^cvode,,,skipped,.*only IDA integrates the DAE' "$T/cmp/c.csv" && grep -q '^arkode,,,skipped,' "$T/cmp/c.csv" \
  && ok "compare: skipped rows with the reason" || bad "compare: no skipped rows"
awk -F, 'NR == 1 { n = NF } NR > 1 && (NF != n || $16 != 10 || $18 != 1) { bad = 1 } END { exit bad || NR < 4 }' "$T/cmp/c.csv" \
  && ok "compare: the case (model, W, J, duration) on every row" || bad "compare: case columns"
grep -q '^units = ' "$T/cmp/c.csv.meta" && ok "compare: units in the .meta" || bad "compare: no units"
grep -q "set title \"S1_paper16.cfg, W = 10 m/s, J = 0 kg m^2/m" "$T/cmp/c.csv.gp" && grep -q "only IDA integrates the paper's DAE" "$T/cmp/c.csv.gp" \
  && grep -q "sprintf('rtol" "$T/cmp/c.csv.gp" && ok "compare: figure title, DAE note and rtol labels" \
  || bad "compare: figure script lacks title, note or labels"

# 5c. figures for docs/verification.md (scripts/verification_numbers.sh
#     reads $CLI_NUMBERS): the assembled Jacobians of S1-S3 at 12 m/s
#     against central finite differences, through the documented CLI check
: > "$numbers"
for s in S1 S2 S3; do
  if "$G" static "$root/models/benchmark/${s}_paper16.cfg" --wind 12 --check-jacobian > "$T/jc" 2>&1; then
    ok "check-jacobian $s at 12 m/s"
  else bad "check-jacobian $s at 12 m/s: $(grep jacobian_check "$T/jc")"; fi
  awk -v s="$s" '/^jacobian_error_dF_d(q|qdot|W) = / { v[$1] = $3 }
    END { printf "assembled Jacobian %s at 12 m/s, relative error against central FD: dF/dq %s, dF/dqdot %s, dF/dW %s\n",
          s, v["jacobian_error_dF_dq"], v["jacobian_error_dF_dqdot"], v["jacobian_error_dF_dW"] }' "$T/jc" >> "$numbers"
done

# 5c'. line sections (issue 22): --check-jacobian on the five-span section
#      (strings with their wind load on flexible towers with dampers), the
#      section's keys in check and static
for m in five_span; do
  if "$G" static "$root/models/sections/$m.cfg" --wind 12 --check-jacobian > "$T/jc" 2>&1; then
    ok "check-jacobian sections/$m at 12 m/s"
  else bad "check-jacobian sections/$m at 12 m/s: $(grep jacobian_check "$T/jc")"; fi
  awk -v s="sections/$m" '/^jacobian_error_dF_d(q|qdot|W) = / { v[$1] = $3 }
    END { printf "assembled Jacobian %s at 12 m/s, relative error against central FD: dF/dq %s, dF/dqdot %s, dF/dW %s\n",
          s, v["jacobian_error_dF_dq"], v["jacobian_error_dF_dqdot"], v["jacobian_error_dF_dW"] }' "$T/jc" >> "$numbers"
done
grep -q '^support3_insulator_swing_transverse = ' "$T/jc" && grep -q '^span2_horizontal_tension = ' "$T/jc" \
  && ok "static on a section: the strings' swing and the spans' tensions" || bad "static on a section: keys missing"
"$G" check "$root/models/sections/five_span.cfg" > "$T/ck" 2>&1
grep -q '^span5_irvine_lambda2 = ' "$T/ck" && grep -q '^support6_type = dead-end' "$T/ck" && grep -q '^ruling_span = ' "$T/ck" \
  && ok "check on a section: spans, supports, ruling span" || bad "check on a section: keys missing"
if "$G" check "$root/models/sections/five_span.cfg" --set 'line.supports[2].type=dead-end' > "$T/ck" 2>&1; then
  bad "check: a dead-end between suspensions accepted"
elif grep -q "key 'line.supports\[2\].type': a dead-end can only be" "$T/ck"; then
  ok "check: a dead-end between suspensions refused, naming the key"
else bad "check: dead-end message: $(cat "$T/ck")"; fi

# 5c''. sweep, the worst ice angle and branch on a section (issue 22 item 3):
#      the three-span section on 8 elements a span (onset 2.3153 m/s, mode
#      in-plane-symmetric-1@+-+ at 0.2255 Hz, 0.12 % below the shipped mesh's)
SEC3="$root/models/sections/three_span.cfg"
sec3="--set line.elements=8 --set line.grading.end_length=20"
# shellcheck disable=SC2086
"$G" onset "$SEC3" $sec3 --wind-range 1:4 --out "$T/sec_on.csv" > "$T/sec_on.txt" 2>&1
sec_w=$(awk -F, '$1 == "onset" { print $2; exit }' "$T/sec_on.csv")
sec_f=$(awk -F, '$1 == "onset" { print $4; exit }' "$T/sec_on.csv")
[ -n "$sec_w" ] && grep -q 'mode in-plane-symmetric-1@+-+' "$T/sec_on.txt" \
  && ok "section onset: $sec_w m/s, in-plane-symmetric-1@+-+" || bad "section onset: $(grep '^onset' "$T/sec_on.txt")"
# the sweep: rest below the onset, growing above it at the onset mode's period
# shellcheck disable=SC2086
"$G" sweep "$SEC3" $sec3 --wind-range 2:3:1 --t-max 600 --out "$T/sec_sw.csv" > /dev/null 2>&1
awk -F, -v f="$sec_f" 'NR == 2 { r = ($7 == "rest") } NR == 3 { g = ($7 != "rest" && $3 > 0.01 && ($6 * f - 1) ^ 2 < 0.02 ^ 2) }
  END { exit !(r && g) }' "$T/sec_sw.csv" \
  && ok "section sweep: rest at 2 m/s, galloping at 3 m/s at 1/f of the onset mode" \
  || bad "section sweep: $(tail -n +2 "$T/sec_sw.csv" | tr '\n' '|')"
# the worst ice angle: the bare symmetric table (e = 0) is worst at 0 deg
# shellcheck disable=SC2086
"$G" onset "$SEC3" $sec3 --worst-ice-angle --angle-range -4:4 --wind-range 1:4 --out "$T/sec_w.csv" \
  --angles-out "$T/sec_wa.csv" > "$T/sec_w.txt" 2>&1
awk -v w="$sec_w" '/^worst_ice_angle = / { a = $3 } /^worst_onset = / { o = $3 }
  END { exit !(a != "" && a * a < 0.1 * 0.1 && o <= w + 1e-3) }' "$T/sec_w.txt" \
  && ok "section worst ice angle: $(sed -n 's/^worst_ice_angle = //p' "$T/sec_w.txt") (0 by symmetry)" \
  || bad "section worst ice angle: $(grep '^worst' "$T/sec_w.txt" | tr '\n' '|')"
# the branch: its Hopf end is the onset, the period 1/f, the first orbit stable (supercritical)
# shellcheck disable=SC2086
"$G" branch "$SEC3" $sec3 --wind-range 2:2.6 --max-points 2 --out "$T/sec_br.csv" > /dev/null 2>&1
awk -F, -v w="$sec_w" -v f="$sec_f" 'NR == 2 { h = ($11 == "hopf" && ($1 - w) ^ 2 < 1e-3 ^ 2 && ($2 * f - 1) ^ 2 < 1e-4 ^ 2) }
  NR == 3 { s = ($9 == "yes" && $3 > 0 && $1 > w) } END { exit !(h && s) }' "$T/sec_br.csv" \
  && ok "section branch: the Hopf end at the onset, period 1/f, a stable first orbit" \
  || bad "section branch: $(tail -n +2 "$T/sec_br.csv" | cut -c1-80 | tr '\n' '|')"

# compare on the five-span section (strings on flexible towers: their
# coupling masses in the rotary-inertia ODE, ode_rotary.h): every run
# completes and CVODE at rtol 1e-6 agrees with the reference to 1e-6 m; the
# pendulum section is refused with the reason and the way out (ida)
"$G" compare "$root/models/sections/five_span.cfg" --set line.elements=8 --set line.grading.end_length=20 \
  --wind 10 --duration 2 --rotary-inertia 2e-3 --integrators ida,cvode --out "$T/sec_cmp.csv" > /dev/null 2>&1 \
  && awk -F, 'NR > 1 { n++; if ($4 != "yes") bad = 1; if ($1 == "cvode" && $2 == 1e-06 && $6 + 0 < 1e-6) c = 1 }
    END { exit !(n >= 6 && !bad && c) }' "$T/sec_cmp.csv" \
  && ok "section compare: ida and cvode on flexible towers, cvode rtol 1e-6 within 1e-6 m" \
  || bad "section compare: $(cut -d, -f1-6 "$T/sec_cmp.csv" | tr '\n' '|')"
if "$G" compare "$root/models/sections/three_span_pendulums.cfg" --wind 3 --duration 1 --rotary-inertia 2e-3 \
  --out "$T/sec_cmp_p.csv" > "$T/sec_cmp_p.txt" 2>&1; then bad "section compare with pendulums: accepted"
elif grep -q "pendulums.*ida" "$T/sec_cmp_p.txt"; then ok "section compare with pendulums: refused, names ida"
else bad "section compare with pendulums: $(tail -1 "$T/sec_cmp_p.txt")"; fi

# 5d. units (issue 26 item 7): every column of a CSV has its unit in the
#     .meta's units line, in header order, none unknown ("?"); the table of
#     docs/cli.md is the same source's (scripts/columns_doc.sh --check)
units_match() {   # CSV: the units line names the header's columns in order, each with a unit
  local csv=$1
  awk -F', ' -v h="$(head -n 1 "$csv")" '
    /^units = / { sub(/^units = /, ""); n = split(h, c, ","); if (NF != n) exit 1
                  for (i = 1; i <= NF; i++) { split($i, w, " "); if (w[1] != c[i] || w[2] == "" || w[2] == "?") exit 1 }
                  found = 1 }
    END { exit !found }' "$csv.meta"
}
mkdir -p "$T/units"
"$G" run "$root/models/benchmark/S1_paper16.cfg" --wind 8 --duration 0.2 --out "$T/units/r.csv" --forces "$T/units/f.csv" \
  --fields "$T/units/fi.csv" > /dev/null 2>&1
"$G" run "$root/models/benchmark/S1_paper16.cfg" --wind 8 --duration 0.2 --stations 50,133.5 --out "$T/units/st.csv" > /dev/null 2>&1
"$G" static "$root/models/benchmark/S1_paper16.cfg" --wind 8 --nodes "$T/units/n.csv" > /dev/null 2>&1
for f in r f fi st n; do
  units_match "$T/units/$f.csv" && ok "units: every column of $f.csv in its .meta" || bad "units: $f.csv.meta lacks or mislabels units"
done
"$root/scripts/columns_doc.sh" --check "$G" "$root/docs/cli.md" > /dev/null 2>&1 \
  && ok "units: docs/cli.md's column tables are gallop help --columns" || bad "units: docs/cli.md columns stale (make docs)"

# 5e. the reproducers of issue 25 (no false success, validated values,
#     checked writes, studies that lose no case)
. "$here/reliability.sh"

# 5f. onset --curve: usage errors (exit 2, before anything is followed), and
#     a short curve's CSV and summary
DHS=$root/models/verification/den_hartog_separated.cfg
run "curve: not a numeric key" 2 "aero.table is not a numeric model key" "$G" onset "$S1" --curve aero.table=0:1 --out "$T/c.csv"
run "curve: unknown key" 2 "key 'ice.foo': unknown key" "$G" onset "$S1" --curve ice.foo=0:1 --out "$T/c.csv"
run "curve: an integer key" 2 "key 'cable.elements': must be an integer" "$G" onset "$S1" --curve cable.elements=10:20 --out "$T/c.csv"
run "curve: empty range" 2 "the range 5:5 is empty" "$G" onset "$S1" --curve ice.angle=5:5 --out "$T/c.csv"
run "curve: inverted range" 2 "the range 10:5 is inverted" "$G" onset "$S1" --curve ice.angle=10:5 --out "$T/c.csv"
run "curve: the wind speed is no key" 2 "the wind speed is the curve's own unknown" "$G" onset "$S1" --curve wind.speed=0:9 --out "$T/c.csv"
run "curve: no onset at the start" 2 "no onset at ice.angle = 0" "$G" onset "$S1" --curve ice.angle=0:5 --wind-range 0:2:1 --out "$T/c.csv"
run "curve: a short curve" 0 '^lowest_onset = 1\.01[0-9]* m/s at ice.angle = ' "$G" onset "$DHS" --curve ice.angle=0:2 \
  --wind-range 0:3:0.5 --out "$T/c.csv"
run "wind.yaw: outside (0, 180) refused" 1 "key 'wind.yaw': must lie within \(0, 180\) deg" "$G" check "$DHS" --set wind.yaw=180
run "wind.yaw: beside another direction refused" 1 "give wind.yaw or a wind.direction other than \[0, 1, 0\], not both" \
  "$G" check "$DHS" --set wind.yaw=60 --set 'wind.direction=[1.0, 1.0, 0.0]'
run "wind.yaw: a curve in the yaw" 0 '^lowest_onset = .* at wind.yaw = 90' "$G" onset "$DHS" --curve wind.yaw=70:90 \
  --wind-range 0:3:0.5 --out "$T/cy.csv"
head -n 1 "$T/c.csv" | grep -qx 'curve,parameter,value,wind_speed,frequency_hz,mode,kind,special' \
  && awk -F, 'NR == 2 && $8 == "start" { s = 1 } END { exit !(s && $8 == "end") }' "$T/c.csv" \
  && ok "curve: CSV columns, start and end rows" || bad "curve: CSV $(head -n 3 "$T/c.csv" | tr '\n' ' ')"

# 6. make install / uninstall into a DESTDIR
if make -s -C "$root" install DESTDIR="$T/dest" > "$T/inst.log" 2>&1; then
  ib=$(find "$T/dest" -path '*/bin/gallop' | head -n 1)
  im=$(find "$T/dest" -path '*/share/gallop/models/benchmark/S2_paper16.cfg' | head -n 1)
  mp=$(find "$T/dest" -name gallop.1 | head -n 1)
  [ -n "$ib" ] && [ -n "$im" ] && [ -n "$mp" ] && [ -n "$(find "$T/dest" -path '*/share/doc/gallop/cli.md')" ] \
    && ok "install: binary, man page, models, tables and docs" || bad "install: something missing"
  mkdir -p "$T/elsewhere" && cd "$T/elsewhere" || exit 1
  run "installed gallop check on an installed model, from another directory" 0 '^valid = yes' "$ib" check "$im"
  # every figure the installed documents link is installed beside them
  idoc=$(dirname "$(find "$T/dest" -path '*/share/doc/gallop/results.md' | head -n 1)")
  miss=""; nlinks=0
  for d in "$idoc"/*.md; do
    for l in $(grep -oE '\]\([^)#]+\)' "$d" | sed -e 's/^](//' -e 's/)$//' | grep -vE '^(https?:|mailto:)'); do
      nlinks=$((nlinks + 1)); [ -e "$idoc/$l" ] || miss="$miss $(basename "$d"):$l"
    done
  done
  [ -z "$miss" ] && [ "$nlinks" -ge 10 ] && ok "install: the $nlinks links of the installed documents resolve" \
    || bad "install: links that do not resolve:$(echo "$miss" | cut -c1-300)"
  cd "$root" || exit 1
  make -s -C "$root" uninstall DESTDIR="$T/dest" > /dev/null 2>&1
  [ -z "$(find "$T/dest" -type f)" ] && ok "uninstall: nothing left" || bad "uninstall left $(find "$T/dest" -type f | head -3)"
else
  bad "make install DESTDIR: $(tail -3 "$T/inst.log")"
fi

# 7. issue 26: what a new user reaches first
# 7a. README, make demo and the first examples on the recommended mesh
if grep -qE '^build/gallop .*models/benchmark/S[123](_paper16)?\.cfg' "$root/README.md"; then
  bad "README: a first command on the paper's mesh"; else ok "README: the commands use the recommended mesh"; fi
demo=$(make -s -n -C "$root" demo 2>/dev/null | grep -E 'gallop (check|static|onset)')
printf '%s\n' "$demo" > "$T/demo.txt"
grep -q 'S1_graded24.cfg' "$T/demo.txt" && ! grep -qE 'S1_paper16|benchmark\.cfg' "$T/demo.txt" \
  && ok "make demo runs the recommended mesh" || bad "make demo: $demo"
# 7b. the mesh warning of check repeated in the summaries (a 4-element
#     clamped cable warns, cheaply; the recommended mesh is silent)
small="--set cable.elements=4 --set aero.elements=2"
for c in "onset --wind-range 0:1:1 --out $T/mw_o.csv" "run --wind 5 --duration 0.2 --out $T/mw_r.csv" \
         "sweep --wind-range 5:5:1 --t-max 1 --out $T/mw_s.csv" "orbit --wind 5 --out $T/mw_b.csv" \
         "branch --wind-range 5:5.1 --max-points 2 --out $T/mw_br.csv"; do
  # shellcheck disable=SC2086
  "$G" ${c%% *} "$S1" $small ${c#* } > "$T/mw" 2>&1
  name=${c%% *}
  grep -q '^mesh_warning = the clamped end element (66.9 m)' "$T/mw" && grep -q "^gallop $name: warning: " "$T/mw" \
    && ok "$name: the mesh warning in the summary" || { bad "$name: no mesh warning"; tail -3 "$T/mw"; }
done
"$G" onset "$root/models/benchmark/S1_graded24.cfg" --wind-range 0:1:1 --out "$T/mw_g.csv" > "$T/mw" 2>&1
grep -q 'mesh_warning' "$T/mw" && bad "onset: a mesh warning on the recommended mesh" || ok "onset: the recommended mesh is silent"

# 7c. onset explains "no onset" and tells a divergence from the damping artefact
run "onset: no_onset_reason" 0 '^no_onset_reason = in 0:4 m/s .*angle of attack along the span .*still-air twist' \
  "$G" onset "$root/models/examples/S1_crescent10.cfg" --wind-range 0:4:1 --out "$T/none.csv"
grep -qx 'none,,,,,0,4,,' "$T/none.csv" && ok "onset: the CSV's none row" || bad "onset: no none row in $(cat "$T/none.csv")"
run "onset: a positive real eigenvalue named a static divergence" 0 '^real_eigenvalue_warning = .*: static divergence' \
  "$G" onset "$root/models/benchmark/S3_graded24.cfg" --set ice.angle=90 --wind-range 6:8:0.5 --out "$T/div.csv"

# 7d. small things: the trivial multiplier's distance by name, the option
#     help column, the man page's real directories
run "orbit: trivial_multiplier_distance beside trivial_multiplier" 0 '^trivial_multiplier_distance = [0-9.e+-]+ \(\|mu - 1\|' \
  "$G" orbit "$root/models/verification/den_hartog_taut.cfg" --set cable.elements=8 --set aero.elements=4 \
  --set damping.ratio=0.05 --set aero.diameter=0.3 --wind 12.2 --out "$T/orb.csv"
grep -q '^trivial_multiplier = ' "$T/out" && ok "orbit: trivial_multiplier kept" || bad "orbit: trivial_multiplier gone"
"$G" sweep --help > "$T/sweep_help.txt"
grep -q -- '--direction up|down|both$' "$T/sweep_help.txt" && ! grep -q 'bothdefault' "$T/sweep_help.txt" \
  && ok "sweep --help: the option and its help apart" || bad "sweep --help: $("$G" sweep --help | grep -- --direction)"
sed -n '/^\.SH FILES/,$p' "$T/gallop.1" > "$T/man_files.txt"
grep -q 'PREFIX' "$T/man_files.txt" && bad "man page: a literal PREFIX in FILES/SEE ALSO" \
  || ok "man page: FILES and SEE ALSO name the directories"
grep -q '/share/gallop/models/aero' "$T/gallop.1" && grep -q '/share/doc/gallop' "$T/gallop.1" \
  && ok "man page: the data and documentation directories" || bad "man page: directories missing"

# 7e. progress in a log (stderr not a terminal here): a line per branch
#     point, per Newton Jacobian of an orbit, per study case; none --quiet
DH="$root/models/verification/den_hartog_taut.cfg"
dh="--set cable.elements=8 --set aero.elements=4 --set damping.ratio=0.05 --set aero.diameter=0.3"
# shellcheck disable=SC2086
"$G" branch "$DH" $dh --max-points 3 --out "$T/br.csv" > /dev/null 2> "$T/br.err"
[ "$(grep -c '^gallop branch: point ' "$T/br.err")" -eq 3 ] && ok "branch: a log line per point" \
  || bad "branch: $(grep -c '^gallop branch: point ' "$T/br.err") point lines"
# shellcheck disable=SC2086
"$G" orbit "$DH" $dh --wind 12.2 --out "$T/o1.csv" > /dev/null 2> "$T/o1.err"
grep -q '^gallop orbit: Newton Jacobian 1: ' "$T/o1.err" && ok "orbit: a log line per Newton Jacobian" || bad "orbit: no progress lines"
# shellcheck disable=SC2086
"$G" orbit "$DH" $dh --wind 12.2 --out "$T/o2.csv" --quiet > "$T/o2.out" 2> "$T/o2.err"
! grep -q 'Newton Jacobian' "$T/o2.err" && grep -q '^converged = yes' "$T/o2.out" \
  && ok "orbit --quiet: no progress lines, the summary stays" || bad "orbit --quiet: $(head -2 "$T/o2.err")"
printf 'model = "%s";\nanalysis = "check";\nparameters = ( { key = "ice.angle"; values = [0.0, 10.0]; } );\n' \
  "$root/models/benchmark/S1_graded24.cfg" > "$T/st.cfg"
"$G" study "$T/st.cfg" --out "$T/st.csv" > /dev/null 2> "$T/st.err"
[ "$(grep -c '^gallop study: case [01] ok' "$T/st.err")" -eq 2 ] && ok "study: a log line per case" || bad "study: $(cat "$T/st.err")"
run "--verbose accepted by every command (check)" 0 '^valid = yes' "$G" check "$S1" --verbose
"$G" help > "$T/help.txt"
grep -q -- '--quiet' "$T/help.txt" && grep -q -- '--verbose' "$T/help.txt" && ok "help: --quiet and --verbose (common options)" \
  || bad "help: no --quiet/--verbose"

# 7f. gallop plot: every kind from the study's own tables in results/ (the
#     onset curves from section 5f's Den Hartog curve), a PNG of the
#     requested size, non-empty; an SVG; the wrong table refused
png_size() { od -An -tu1 -j16 -N8 "$1" | awk '{ printf "%dx%d", $1*16777216+$2*65536+$3*256+$4, $5*16777216+$6*65536+$7*256+$8 }'; }
R=$root/results
for k in "modes $R/modes_S1_shapes.csv" "envelope $R/envelope_S1_W10.csv" "forces $R/forces_S1_W10.csv" \
         "sweep $R/fig4_S1_graded24.csv" "branch $R/fig4_S1_graded24.csv $R/fig4_branch_S1_graded24_hopf.csv" \
         "stability $R/stability_S1_graded24.csv" "curves $T/c.csv" \
         "map $R/onset_map.csv" "study $R/onset_yaw.csv"; do
  set -- $k
  # shellcheck disable=SC2086
  if "$G" plot $k --out "$T/plot/$1.png" --size 640,400 > "$T/plot.out" 2>&1 && [ -s "$T/plot/$1.png" ] \
     && [ "$(png_size "$T/plot/$1.png")" = 640x400 ] && [ -s "$T/plot/$1.png.gp" ] && ! grep -qi 'warning' "$T/plot.out"; then
    ok "plot $1: a 640x400 PNG and its script"
  else bad "plot $1: $(png_size "$T/plot/$1.png" 2>/dev/null) $(tail -2 "$T/plot.out")"; fi
done
"$G" plot branch "$R/fig4_branch_S1_graded24_hopf.csv" --out "$T/plot/b.svg" > /dev/null 2>&1 && head -c 200 "$T/plot/b.svg" | grep -q '<svg' \
  && ok "plot: an SVG" || bad "plot: no SVG"
run "plot: the wrong table named" 1 "envelope_S1_W10.csv: no column 'mode'" "$G" plot modes "$R/envelope_S1_W10.csv" --out "$T/plot/x.png"
run "plot: an unknown kind" 2 'KIND is one of modes envelope' "$G" plot nothing "$R/envelope_S1_W10.csv"

# 7g. provenance in the .meta: the working directory, the model and its
#     table by absolute path with their SHA-256 (checked with coreutils'
#     sha256sum), the version block; a study's .meta too
mkdir -p "$T/prov" && cd "$T/prov" || exit 1
"$G" onset "$root/models/benchmark/S1_graded24.cfg" --wind-range 0:1:1 --out p.csv > /dev/null 2>&1
cd "$root" || exit 1
mt=$(realpath "$root/models/aero/u_ice_representative.csv")
grep -qx "working_directory = $(realpath "$T/prov")" "$T/prov/p.csv.meta" \
  && grep -qx "input_model = $(realpath "$root/models/benchmark/S1_graded24.cfg")" "$T/prov/p.csv.meta" \
  && grep -qx "input_model_sha256 = $(sha256sum "$root/models/benchmark/S1_graded24.cfg" | cut -d' ' -f1)" "$T/prov/p.csv.meta" \
  && grep -qx "input_aero_table = $mt" "$T/prov/p.csv.meta" \
  && grep -qx "input_aero_table_sha256 = $(sha256sum "$mt" | cut -d' ' -f1)" "$T/prov/p.csv.meta" \
  && grep -q '^nettle = ' "$T/prov/p.csv.meta" && ok ".meta: working directory, inputs with SHA-256, versions" \
  || { bad ".meta provenance"; sed 's/^/     | /' "$T/prov/p.csv.meta" | head -12; }
grep -q '^git_commit = ' "$T/st.csv.meta" && grep -qx "input_study_sha256 = $(sha256sum "$T/st.cfg" | cut -d' ' -f1)" "$T/st.csv.meta" \
  && ok "study .meta: the version block and the study file's SHA-256" || bad "study .meta: $(cat "$T/st.csv.meta" | tr '\n' ' ' | cut -c1-200)"

# 7h. run: --vtk-every/--vtk-from with the .pvd in seconds, a mode's .pvd
#     over its period, --from-state restarting where --state-out ended
S1g=$root/models/benchmark/S1_graded24.cfg
"$G" run "$S1g" --wind 10 --duration 2 --out "$T/ra.csv" --state-out "$T/ra.state" > /dev/null 2>&1
"$G" run "$S1g" --wind 10 --duration 4 --out "$T/rc.csv" > /dev/null 2>&1
"$G" run "$S1g" --duration 2 --from-state "$T/ra.state" --out "$T/rb.csv" --vtk "$T/vtk" --vtk-every 10 --vtk-from 3 \
  > "$T/rb.txt" 2>&1
grep -q '^start = state file .*t = 2 s' "$T/rb.txt" && [ "$(sed -n 2p "$T/rb.csv" | cut -d, -f1)" = 2 ] \
  && ok "run --from-state: the time goes on from the file's" || bad "run --from-state: $(grep -E '^start|rror' "$T/rb.txt")"
awk -F, 'NR == FNR { if (FNR > 1) z[sprintf("%.2f", $1)] = $3; next } FNR > 1 { k = sprintf("%.2f", $1)
  if (k in z) { d = $3 - z[k]; if (d < 0) d = -d; if (d > m) m = d; n++ } }
  END { printf "%g %d\n", m, n; exit !(n >= 40 && m < 1e-6) }' "$T/rc.csv" "$T/rb.csv" > "$T/rd" \
  && ok "run --from-state: within $(cut -d' ' -f1 "$T/rd") m of the continuous run (l/4, z)" || bad "run --from-state: $(cat "$T/rd")"
[ "$(grep -c '<DataSet' "$T/vtk/run.pvd")" -eq 3 ] && grep -q 'timestep="3"' "$T/vtk/run.pvd" && grep -q 'timestep="3.5"' "$T/vtk/run.pvd" \
  && ok "run --vtk-every 10 --vtk-from 3: 3 frames at 3, 3.5, 4 s" || bad "run --vtk: $(grep -o 'timestep="[^"]*"' "$T/vtk/run.pvd" | tr '\n' ' ')"
"$G" modes "$S1g" --wind 0 --modes out-of-plane-1 --vtk "$T/mvtk" --out "$T/m.csv" > "$T/m.txt" 2>&1
f1=$(awk -F, '$5 == "out-of-plane-1" { print $2 }' "$T/m.csv")
t1=$(sed -n 's/.*timestep="\([^"]*\)".*/\1/p' "$T/mvtk/mode_out-of-plane-1.pvd" | sed -n 2p)
awk -v f="$f1" -v t="$t1" 'BEGIN { exit !(f > 0 && (t * 24 * f - 1) < 1e-6 && (t * 24 * f - 1) > -1e-6) }' \
  && ok "modes --vtk: the .pvd in seconds, 24 frames a period (1/f = $(awk -v f="$f1" 'BEGIN { printf "%.4f", 1 / f }') s)" \
  || bad "modes --vtk: frame 2 at $t1 s, f = $f1 Hz"
run "run --vtk-every 0 refused" 2 'vtk-every must be at least 1' "$G" run "$S1g" --wind 10 --duration 1 --out "$T/x.csv" --vtk "$T/v0" --vtk-every 0

echo "cli tests: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
