#!/bin/sh
# cli-output.sh -- what ehl-spectral prints on success: the JSON contract
# (issue 2), the text block, the --profile CSV, --help and --version, and
# exit status 3 with "converged": false when a solve fails.  TAP output.
# Every solve is small (n <= 512) but the --boundary-layer block at the end
# (about 15 s).
#
# EHL_SPECTRAL          the program (default ./apps/ehl-spectral)
# EHL_SPECTRAL_WRAPPER  optional command prefix, split on blanks (valgrind)

# shellcheck disable=SC2086  # the wrapper and $args are split on purpose

. "${top_srcdir:-$(dirname "$0")/..}/tests/cli-lib.sh"
cli_setup cli-output

have_python=no
command -v python3 >/dev/null 2>&1 && have_python=yes

ok_if() {   # ok_if DESCRIPTION COMMAND...: pass if COMMAND succeeds
  desc=$1
  shift
  "$@"
  ok $? "$desc"
}
skip() {    # skip REASON
  count=$((count + 1))
  echo "ok $count # SKIP $1"
}
run() {     # run NAME ARG...: stdout in $tmp/NAME.out, stderr .err, $rc
  name=$1
  shift
  (cd "$tmp" && exec $EHL_SPECTRAL_WRAPPER "$prog" "$@") \
    >"$tmp/$name.out" 2>"$tmp/$name.err"
  rc=$?
}
# pycheck FILE EXPR: the Python expression EXPR is true, with d the JSON
# object read from FILE; prints the failing detail as a TAP comment.
pycheck() {
  python3 - "$1" "$2" <<'EOF'
import json, math, sys
with open(sys.argv[1]) as f:
    d = json.load(f)
try:
    good = eval("(" + sys.argv[2] + ")")  # may span lines
except Exception as e:
    print("# %s: %r" % (type(e).__name__, e))
    good = False
sys.exit(0 if good else 1)
EOF
}
diag_file() { sed 's/^/# /' "$1"; }

contract="substrate Lambda T c A B E h_min x_h_min h0 p_max x_p_max Omega
lambda D error_estimate n newton_iterations krylov_iterations residual
converged wall_s"
extra="version x_min x_max observed_order continuation_steps load_error
flux_error message"
estimated="c A B E h_min x_h_min h0 p_max x_p_max Omega lambda D"
py_list() { printf '%s\n' $1 | sed "s/.*/'&'/" | paste -s -d, -; }

# ------------------------------------------------------------------ JSON
run json --lambda 1 --n 512 --format json
ok $rc "--lambda 1 --n 512 --format json: exit $rc, want 0"
[ $rc -eq 0 ] || diag_file "$tmp/json.err"
[ -s "$tmp/json.err" ]
ok $((1 - $?)) "success leaves stderr empty"

if [ $have_python = yes ]; then
  pycheck "$tmp/json.out" 'isinstance(d, dict)'
  ok $? "stdout is exactly one JSON object (python3 json.load)"
  pycheck "$tmp/json.out" "all(k in d for k in [$(py_list "$contract")])"
  ok $? "every contract key is present: $(printf "%s " $contract)"
  pycheck "$tmp/json.out" "all(k in d for k in [$(py_list "$extra")])"
  ok $? "the extra keys are present: $(printf "%s " $extra)"
  pycheck "$tmp/json.out" "all(type(d['error_estimate'].get(k)) in (int, float)
    and d['error_estimate'][k] >= 0 for k in [$(py_list "$estimated")])"
  ok $? "error_estimate: a finite error >= 0 for $(printf "%s " $estimated)"
  pycheck "$tmp/json.out" 'd["converged"] is True'
  ok $? "converged is true"
  # x_rupture and cavitated_length are null by design without cavitation
  pycheck "$tmp/json.out" 'None not in [v for k, v in d.items()
    if k not in ("x_rupture", "cavitated_length")] and
    None not in [v for k, v in d["error_estimate"].items()
    if k not in ("x_rupture", "cavitated_length")]'
  ok $? "no null (non-finite) number in a converged result"
  pycheck "$tmp/json.out" 'd["x_rupture"] is None and
    d["cavitated_length"] is None'
  ok $? "without --cavitation: x_rupture and cavitated_length are null"
  pycheck "$tmp/json.out" 'd["n"] == 512 and d["substrate"] == "thick" and
    d["Lambda"] == 1 and d["T"] == 0'
  ok $? "inputs echoed: n = 512, substrate thick, Lambda = 1, T = 0"
  pycheck "$tmp/json.out" 'abs(d["lambda"] + d["Omega"] - d["Lambda"]) <=
    1e-12 + 10 * (d["error_estimate"]["Omega"] + d["error_estimate"]["lambda"])'
  ok $? "lambda + Omega = Lambda (to 1e-12 + 10 x their error estimates)"
else
  skip "python3 not found: JSON not parsed"
  missing=
  for k in $contract; do
    grep -q "\"$k\":" "$tmp/json.out" || missing="$missing $k"
  done
  ok_if "every contract key is present (grep)$missing" [ -z "$missing" ]
  grep -q '"converged": *true' "$tmp/json.out"
  ok $? "converged is true (grep)"
fi

# The same command twice gives the same output, the wall time aside.
run json2 --lambda 1 --n 512 --format json
grep -v '"wall_s"' "$tmp/json.out" >"$tmp/a"
grep -v '"wall_s"' "$tmp/json2.out" >"$tmp/b"
cmp -s "$tmp/a" "$tmp/b"
ok $? "repeated run: identical JSON except wall_s (reproducibility)"

# ---------------------------------------------------------------- torque
# T only post-processes one solve (doc/model.md sec. 3): c, A, B stay,
# D moves by exactly T, Omega by (Lambda/2) 6 pi T / B (thick substrate).
run torque --lambda 1 --n 512 --torque 0.1 --format json
ok $rc "--torque 0.1: exit $rc, want 0"
if [ $have_python = yes ] && [ $rc -eq 0 ]; then
  python3 - "$tmp/json.out" "$tmp/torque.out" >"$tmp/torque.tap" <<'EOF'
import json, math, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
ea, eb = a["error_estimate"], b["error_estimate"]
same = all(a[k] == b[k] for k in ("c", "A", "B", "E"))
print("%s c, A, B, E do not depend on T" % ("ok" if same else "not ok"))
dD = b["D"] - a["D"]
tol = 1e-12 + 10 * (ea["D"] + eb["D"])
print("%s D(0.1) - D(0) = %.17g, want T = 0.1, tol %.2g (10 x errors)"
      % ("ok" if abs(dD - 0.1) <= tol else "not ok", dD, tol))
want = 0.5 * 6 * math.pi * 0.1 / a["B"]
dO = b["Omega"] - a["Omega"]
tol = abs(want) * (1e-10 + 10 * ea["B"] / abs(a["B"]))
print("%s Omega(0.1) - Omega(0) = %.17g, want 3 pi Lambda T / B = %.17g, "
      "tol %.2g (10 x rel error of B)"
      % ("ok" if abs(dO - want) <= tol else "not ok", dO, want, tol))
EOF
  status=$?
  [ $status -eq 0 ] || ok 1 "the torque checks (python3) ran: exit $status"
  while read -r line; do
    case $line in
      "not ok "*) ok 1 "${line#not ok }" ;;
      "ok "*) ok 0 "${line#ok }" ;;
      *) echo "# $line" ;;
    esac
  done <"$tmp/torque.tap"
else
  skip "torque identities need python3 and a successful run"
fi

# ------------------------------------------------------------------ text
run text --lambda 1 --n 512
ok $rc "text format: exit $rc, want 0"
grep -q '^ *c *= .*±' "$tmp/text.out"
ok $? "text shows c with ± its error"
missing=
for label in c A B E h_min 'h(0)' p_max Omega lambda D; do
  grep -F -q -e "  $label " "$tmp/text.out" || missing="$missing $label"
done
ok_if "text shows c A B E h_min h(0) p_max Omega lambda D$missing" \
  [ -z "$missing" ]
grep -q 'converged *yes' "$tmp/text.out"
ok $? "text says converged yes"
grep -q -E '^  tolerance +(met|none asked)' "$tmp/text.out"
ok $? "text says the tolerance was met (or none asked of a fixed grid)"

# --------------------------------------------------------------- profile
mkdir "$tmp/prof"
run prof --lambda 1 --n 512 --grid clustered --format json --profile "$tmp/prof/out.csv"
ok $rc "--profile: exit $rc, want 0"
[ "$(head -n 1 "$tmp/prof/out.csv" 2>/dev/null)" = "x,p,h,delta" ]
ok $? "profile header is x,p,h,delta"
rows=$(awk 'END { print NR - 1 }' "$tmp/prof/out.csv" 2>/dev/null)
nodes=$(sed -n 's/^ *"nodes": *\([0-9]*\),*$/\1/p' "$tmp/prof.out")
ok_if "profile has $rows data rows, want the JSON's nodes = $nodes (< n)" \
  [ "${nodes:-0}" -gt 0 -a "$rows" = "${nodes:-x}" -a "${nodes:-0}" -lt 512 ]
run profg --lambda 1e-4 --n 512 --format json --profile "$tmp/g.csv"
rows=$(awk 'END { print NR - 1 }' "$tmp/g.csv" 2>/dev/null)
nodes=$(sed -n 's/^ *"nodes": *\([0-9]*\),*$/\1/p' "$tmp/profg.out")
grid=$(sed -n 's/^ *"grid": *"\([a-z]*\)",*$/\1/p' "$tmp/profg.out")
ok_if "graded profile (the default for one Lambda): $rows rows, nodes $nodes, grid $grid; want 513, 513, graded" \
  [ "$rows" = 513 -a "${nodes:-x}" = 513 -a "${grid:-x}" = graded ]
run profu --lambda 1 --n 512 --grid uniform --profile "$tmp/u.csv"
rows=$(awk 'END { print NR - 1 }' "$tmp/u.csv" 2>/dev/null)
ok_if "--grid uniform profile has $rows data rows, want n = 512" \
  [ "$rows" = 512 ]
awk -F, 'NR > 1 && (NF != 4 || $0 !~ /^[-+0-9.eE,]+$/) { bad++ }
         END { exit bad ? 1 : 0 }' "$tmp/prof/out.csv" 2>/dev/null
ok $? "every profile row is four finite numbers"
left=$(ls -A "$tmp/prof")
ok_if "only out.csv in its directory (no temporary left): $left" \
  [ "$left" = out.csv ]
if stat -c %a "$tmp/prof/out.csv" >/dev/null 2>&1; then
  rm -f "$tmp/prof/out.csv"
  (umask 022; cd "$tmp" && exec $EHL_SPECTRAL_WRAPPER "$prog" --lambda 1 \
    --n 512 --profile "$tmp/prof/out.csv") >/dev/null 2>&1
  mode=$(stat -c %a "$tmp/prof/out.csv" 2>/dev/null)
  ok_if "new profile has mode $mode, want 644 under umask 022" [ "$mode" = 644 ]
else
  skip "stat -c not available"
fi

# ---------------------------------------------------- --help, --version
run help --help
ok $rc "--help: exit $rc, want 0"
grep -q -e '--lambda' "$tmp/help.out"
ok $? "--help mentions --lambda"
run version --version
ok $rc "--version: exit $rc, want 0"
grep -q '^ehl-spectral ' "$tmp/version.out"
ok $? "--version prints 'ehl-spectral ...': $(head -n 1 "$tmp/version.out")"
if [ -w /dev/full ]; then
  (exec $EHL_SPECTRAL_WRAPPER "$prog" --help) >/dev/full 2>"$tmp/full.err"
  rc=$?
  ok_if "--help >/dev/full: exit $rc, want 4" [ $rc -eq 4 ]
  grep -q 'standard output' "$tmp/full.err"
  ok $? "write error on standard output is reported"
else
  skip "/dev/full not available"
  skip "/dev/full not available"
fi

# ------------------------------------------------------------ thin coating
run thin --lambda 1 --n 2048 --substrate thin --format json
ok $rc "--substrate thin --n 2048: exit $rc, want 0"
[ $rc -eq 0 ] || diag_file "$tmp/thin.err"
if [ $have_python = yes ] && [ $rc -eq 0 ]; then
  pycheck "$tmp/thin.out" 'd["substrate"] == "thin" and d["converged"] is True'
  ok $? "thin: substrate \"thin\", converged true"
else
  skip "needs python3 and a successful run"
fi

# ------------------------------------------------------- non-convergence
# Far outside the supported range on a coarse grid, a solve may fail
# cheaply.  If every candidate converges, there is no cheap way to provoke
# a failure through the CLI, and the check is skipped (not faked).
provoked=no
limit=
command -v timeout >/dev/null 2>&1 && limit="timeout 120"
for args in "--lambda 1e-12 --n 64" "--lambda 1e12 --n 64"; do
  (cd "$tmp" && exec $limit $EHL_SPECTRAL_WRAPPER "$prog" $args --format json) \
    >"$tmp/nc.out" 2>"$tmp/nc.err"
  rc=$?
  case $rc in
    0) continue ;;
    3) provoked=yes; break ;;
    *) ok 1 "$args: exit $rc, want 0 or 3 (124: timed out)"
       diag_file "$tmp/nc.err"
       provoked=error; break ;;
  esac
done
if [ $provoked = yes ]; then
  ok 0 "$args: exit 3"
  lines=$(awk 'END { print NR }' "$tmp/nc.err")
  ok_if "$args: one line on stderr ($lines): $(cat "$tmp/nc.err")" \
    [ "$lines" -eq 1 ]
  if [ $have_python = yes ]; then
    pycheck "$tmp/nc.out" "d['converged'] is False and
      all(k in d for k in [$(py_list "$contract")])"
    ok $? "$args: output still printed, all keys, \"converged\": false"
    # no number stands for what was not computed: a 0 only where it is an
    # input (T) or a count
    pycheck "$tmp/nc.out" "(lambda walk: walk(walk, d, ''))(
      lambda w, x, p: all(w(w, v, p + '.' + k) for k, v in x.items())
      if isinstance(x, dict) else
      (not isinstance(x, (int, float)) or isinstance(x, bool) or x != 0 or
       p.split('.')[-1] in ('T', 'error_levels', 'continuation_steps',
                            'newton_iterations', 'krylov_iterations',
                            'convolutions', 'total_convolutions')))"
    ok $? "$args: no numeric 0 for a missing value in the JSON"
    (cd "$tmp" && exec $limit $EHL_SPECTRAL_WRAPPER "$prog" $args) \
      >"$tmp/nc.txt" 2>/dev/null
    ! grep -E '^  [A-Za-z(0)_]+ +=' "$tmp/nc.txt" | grep -v -E '= undefined +± \?' |
      grep -q .
    ok $? "$args: every value line of the text reads 'undefined ± ?'"
    grep -q -E '^  tolerance +not known' "$tmp/nc.txt" &&
      grep -q -E '^  converged +no' "$tmp/nc.txt"
    ok $? "$args: the text says 'converged no' and 'tolerance not known'"
  else
    grep -q '"converged": *false' "$tmp/nc.out"
    ok $? "$args: \"converged\": false (grep)"
  fi
elif [ $provoked = no ]; then
  skip "no cheap non-converging case (Lambda 1e-12, 1e12 at n 64 converged)"
fi

# ------------------------------------------------- --boundary-layer, short of --tol
# (the one slow block, about 15 s.)  Every point misses a tol of 1e-11 within
# the grid limit: exit 3, each row converged but not tol_met, and the fits
# still use every point whose bars are small.  Their h0 exponent agrees,
# within the intervals, with that of a run whose points meet the default tol.
if [ $have_python = yes ]; then
  run bl_short --boundary-layer --lambda-range 1e-2:1e-1:3 --tol 1e-11 --format json
  ok $((rc == 3 ? 0 : 1)) "--boundary-layer with every point short of --tol: exit $rc, want 3"
  pycheck "$tmp/bl_short.out" "all(r['converged'] and not r['tol_met'] for r in d['rows'])"
  ok $? "every row converged, none met the tolerance"
  run bl_met --boundary-layer --lambda-range 1e-2:1e-1:3 --format json
  ok $((rc == 0 ? 0 : 1)) "--boundary-layer at the default tol: exit $rc, want 0"
  python3 - "$tmp/bl_short.out" "$tmp/bl_met.out" <<'EOF2'
import json, sys
short, met = (json.load(open(f)) for f in sys.argv[1:3])
a = [f for f in short['fits'] if f['quantity'] == 'h0'][0]
b = [f for f in met['fits'] if f['quantity'] == 'h0'][0]
good = (a['points'] == 3 and b['points'] == 3 and
        abs(a['exponent'] - b['exponent']) <= a['exponent_ci'] + b['exponent_ci'])
print("# h0 exponent %.6f +- %.1e (short of tol) against %.6f +- %.1e"
      % (a['exponent'], a['exponent_ci'], b['exponent'], b['exponent_ci']))
sys.exit(0 if good else 1)
EOF2
  ok $? "the fits use the points short of --tol: h0 over 3 points, its exponent as at the default tol"
fi

# ------------------------------------- --constants: disjoint halves (thin)
# Each small-Lambda limit is also extrapolated from the two halves of its
# points: the small-Lambda half (the better one) lies within the bars of
# the whole fit and its own, and the bar is not more than 10x what the
# halves show (their spread, or their own bars where they agree closer).
if [ $have_python = yes ]; then
  run const_thin --constants --substrate thin --format json
  ok $((rc == 0 ? 0 : 1)) "--constants --substrate thin: exit $rc, want 0"
  python3 - "$tmp/const_thin.out" <<'EOF2'
import json, sys
d = json.load(open(sys.argv[1]))
good, seen = True, 0
for name, c in d.items():
    if "halves" not in c:
        continue
    seen += 1
    lo, hi = c["halves"]
    spread = abs(lo["value"] - hi["value"])
    real = max(spread, lo["error"], hi["error"])
    cover = abs(c["value"] - hi["value"]) <= c["error"] + hi["error"]
    honest = c["error"] <= 10 * real
    print("# %s %.9g +- %.2g; halves %.9g +- %.2g, %.9g +- %.2g: %s, bar/real "
          "spread %.2f" % (name, c["value"], c["error"], lo["value"],
                           lo["error"], hi["value"], hi["error"],
                           "covers" if cover else "MISSES", c["error"] / real))
    good = good and cover and honest
sys.exit(0 if good and seen > 0 else 1)
EOF2
  ok $? "--constants thin: the small-Lambda half within the bars, bars at most 10x the halves' spread"
fi

# a sweep point that fails writes nan, never 0 (the uniform grid of 201
# points cannot follow the continuation to Lambda = 1e-12)
run failsweep --sweep 1e-12:1e-11:2 --grid uniform --n 201 --output fs.csv
awk -F, 'NR > 3 { n++; if ($3 != 0) bad = 1
                  for (k = 5; k <= 20; k++) if ($k != "nan") bad = 1 }
         END { exit bad || n != 2 }' "$tmp/fs.csv" && [ "$rc" -eq 3 ]
ok $? "a failed sweep point (exit $rc): converged 0 and every value and bar nan"
# a failed solve without the outlet prints no rupture or cavity lines
run failsolve --lambda 1e-12 --grid uniform --n 201
[ "$rc" -eq 3 ] && grep -q "undefined" "$tmp/failsolve.out" &&
  ! grep -q "rupture\|cavity" "$tmp/failsolve.out"
ok $? "a failed solve (exit $rc): values undefined, no rupture lines without --cavitation"

echo "1..$count"
