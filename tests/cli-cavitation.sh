#!/bin/sh
# cli-cavitation.sh -- --sweep with --cavitation reynolds (issue 19): the
# parameter line records the outlet and P, the rows carry x_rupture and
# cavitated_length with their bars (the same numbers as a single solve), a
# resumed sweep of another outlet or P is refused with the .part kept, a
# resume of the same one equals the uninterrupted sweep, and the --table
# readers (Sommerfeld only) refuse a cavitating table by name; and
# --boundary-layer with the Reynolds outlet.  Thin coating on fixed grids
# and a 4-point thick study at tol 1e-4: about 6 s.  TAP output.

. "${top_srcdir:-$(dirname "$0")/..}/tests/cli-lib.sh"
cli_setup cli-cavitation

run() { (cd "$tmp" && exec "$prog" "$@") >"$tmp/out" 2>"$tmp/err"; rc=$?; }
# refused WANT ARG...: exit 2, one stderr line naming WANT, empty stdout
refused() {
  want=$1; shift
  run "$@"
  lines=$(awk 'END { print NR }' "$tmp/err")
  [ "$rc" -eq 2 ] && [ "$lines" -eq 1 ] && grep -F -q -e "$want" "$tmp/err" &&
    [ ! -s "$tmp/out" ]
  ok $? "$* : exit $rc, $lines line(s) naming $want"
  [ "$lines" -eq 1 ] || sed 's/^/# /' "$tmp/err"
}
# fields FILE: the field counts of lines 3.. (header and rows), one line
fields() { awk -F, 'NR >= 3 { print NF }' "$1" | sort -u | tr '\n' ' '; }

sw="--sweep 0.1:10:3 --substrate thin --n 800 --cavitation reynolds"
run $sw --cavity-pressure 0.5 --output s.csv
ok $rc "cavitating sweep (P = 0.5): exit $rc"
sed -n 2p "$tmp/s.csv" |
  grep -q ' method=nk cavitation=reynolds cavity_pressure=0.5$'
ok $? "line 2 records the outlet and P: $(sed -n 2p "$tmp/s.csv")"
sed -n 3p "$tmp/s.csv" | grep -q ',wall_s,x_rupture,x_rupture_error,cavitated_length,cavitated_length_error$'
ok $? "line 3 ends with the cavity's four columns"
[ "$(fields "$tmp/s.csv")" = "25 " ] && [ "$(grep -c '^[0-9]' "$tmp/s.csv")" -eq 3 ]
ok $? "header and 3 rows of 25 fields (got: $(fields "$tmp/s.csv"))"
# P = 0.5 closes the cavity: Lambda = 0.1 and 1 have none (nan, length 0),
# Lambda = 10 ruptures; the row is the single solve's, bit for bit
awk -F, '$1 == "0" || $1 == "1" { if ($22 != "nan" || $24 != "0") bad = 1 }
         $1 == "2" { if (!($22 > 1 && $24 > 0 && $23 > 0 && $25 > 0)) bad = 1 }
         END { exit bad }' "$tmp/s.csv"
ok $? "no cavity at Lambda = 0.1, 1 (nan, 0); at 10 x_rupture > 1, a length, bars > 0"
run --lambda 10 --substrate thin --n 800 --cavitation reynolds \
  --cavity-pressure 0.5 --format json
if command -v python3 >/dev/null 2>&1; then
  python3 -c "
import json,sys
d=json.load(open('$tmp/out')); e=d['error_estimate']
row=[l for l in open('$tmp/s.csv') if l.startswith('2,')][0].strip().split(',')
want=[d['x_rupture'],e['x_rupture'],d['cavitated_length'],e['cavitated_length'],d['h0'],d['A']]
got=[float(row[k]) for k in (21,22,23,24,16,6)]
sys.exit(0 if got==want else 1)"
  ok $? "row Lambda = 10 equals the single solve (x_rupture, cavitated_length, bars, h0, A)"
else
  count=$((count + 1)); echo "ok $count # SKIP python3 not installed"
fi

# resumption: another P, another outlet, the same one
head -n 4 "$tmp/s.csv" >"$tmp/r.csv.part"
cp "$tmp/r.csv.part" "$tmp/r.keep"
refused "different sweep" $sw --cavity-pressure 0.25 --output r.csv --resume
cmp -s "$tmp/r.csv.part" "$tmp/r.keep"
ok $? "  .part kept unchanged"
refused "different sweep" --sweep 0.1:10:3 --substrate thin --n 800 \
  --output r.csv --resume
refused "different sweep" $sw --output r.csv --resume
run $sw --cavity-pressure 0.5 --output r.csv --resume
[ "$rc" -eq 0 ] && [ ! -e "$tmp/r.csv.part" ] &&
  cut -d, -f1-20,22- "$tmp/r.csv" >"$tmp/r.cut" &&
  cut -d, -f1-20,22- "$tmp/s.csv" >"$tmp/s.cut" && cmp -s "$tmp/r.cut" "$tmp/s.cut"
ok $? "resumed cavitating sweep (exit $rc) equals the uninterrupted one"
# a Sommerfeld .part is not resumed as a cavitating sweep
run --sweep 0.1:10:3 --substrate thin --n 800 --output n.csv
head -n 4 "$tmp/n.csv" >"$tmp/m.csv.part"
[ "$(sed -n 2p "$tmp/n.csv" | grep -c cavitation)" -eq 0 ] &&
  [ "$(fields "$tmp/n.csv")" = "21 " ]
ok $? "a Sommerfeld sweep's file: no cavitation word, 21 fields"
refused "different sweep" $sw --output m.csv --resume

# damaged cavitating files
sed '2s/cavitation=reynolds/cavitation=jfo/' "$tmp/s.csv" >"$tmp/d1.csv.part"
refused "line 2" $sw --cavity-pressure 0.5 --output d1.csv --resume
sed '2s/cavity_pressure=0.5/cavity_pressure=-1/' "$tmp/s.csv" >"$tmp/d2.csv.part"
refused "line 2" $sw --cavity-pressure 0.5 --output d2.csv --resume
cut -d, -f1-21 "$tmp/s.csv" | sed '1,2d' >"$tmp/body"
{ sed -n 1,2p "$tmp/s.csv"; cat "$tmp/body"; } >"$tmp/d3.csv.part"
refused "line 3" $sw --cavity-pressure 0.5 --output d3.csv --resume
{ sed -n 1,3p "$tmp/s.csv"; sed -n 4p "$tmp/s.csv" | cut -d, -f1-21; } >"$tmp/d4.csv.part"
refused "too few fields" $sw --cavity-pressure 0.5 --output d4.csv --resume

# the --table readers take Sommerfeld sweeps only
refused "cavitating sweep" --torque-curves 0 --table s.csv --substrate thin
refused "cavitating sweep" --sliding 2 --table s.csv --substrate thin --n 800
refused "--torque-curves" $sw --output t.csv --torque-curves 0

# the thick substrate, P = 0: the cavity runs to x_max
run --sweep 1:10:2 --n 800 --cavitation reynolds --output k.csv
awk -F, 'NR > 3 { if (!($3 == 1 && $22 > 1 && $24 > 0)) bad = 1; n++ }
         END { exit bad || n != 2 }' "$tmp/k.csv"
ok $? "thick sweep 1:10:2 (exit $rc): 2 converged rows with a rupture past x = 1"

# --boundary-layer with the Reynolds outlet: h0, h_min ~ Lambda^(3/5) and
# the constriction Lambda^(2/5) before the dry edge (a negative prefactor)
run --boundary-layer --lambda-range 1e-6:1e-3:4 --cavitation reynolds \
  --tol 1e-4 --format json
if command -v python3 >/dev/null 2>&1; then
  python3 -c "
import json,sys
d=json.load(open('$tmp/out'))
f={q['quantity']: q for q in d['fits']}
good=d['cavitation']=='reynolds' and d['cavity_pressure']==0 and d['converged']
for q in ('h0','h_min','outlet_offset','inlet_width'):
    e=f[q]
    print('# %s: exponent %.5f +- %.2g (theory %.1f), prefactor %.5g +- %.2g' % (q, e['exponent'], e['exponent_ci'], e['theory_exponent'], e['prefactor'], e['prefactor_ci']))
    good = good and abs(e['exponent']-e['theory_exponent']) <= e['exponent_ci'] and e['points']==4
good = good and f['outlet_offset']['prefactor'] < 0 < f['h_min']['prefactor']
good = good and all(r['outlet_offset'] < 0 for r in d['rows'])
sys.exit(0 if good else 1)"
  ok $? "--boundary-layer --cavitation reynolds (exit $rc): h0, h_min, the offsets at their exponents within the 95 % intervals, outlet_offset < 0"
  run --boundary-layer --lambda-range 1e-3:1e-2:3 --format json
  python3 -c "
import json,sys
d=json.load(open('$tmp/out'))
sys.exit(0 if 'cavitation' not in d and 'cavity_pressure' not in d else 1)"
  ok $? "a Sommerfeld --boundary-layer JSON (exit $rc) has no cavitation keys"
else
  count=$((count + 1)); echo "ok $count # SKIP python3 not installed"
  count=$((count + 1)); echo "ok $count # SKIP python3 not installed"
fi
echo "1..$count"
