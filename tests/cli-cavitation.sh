#!/bin/sh
# cli-cavitation.sh -- --sweep with --cavitation reynolds (issue 19): the
# parameter line records the outlet and P, the rows carry x_rupture and
# cavitated_length with their bars (the same numbers as a single solve), a
# resumed sweep of another outlet or P is refused with the .part kept, a
# resume of the same one equals the uninterrupted sweep; the --table
# readers: --torque-curves takes the table's outlet, --sliding needs the
# same one on its command line (its state reproduces lambda_s in a direct
# solve); --sliding and physical units with the Reynolds outlet (P in Pa:
# P = PA / p_Hertz; a P large enough gives the Sommerfeld states);
# --boundary-layer with the Reynolds outlet; and the thin coating's
# cavitating constants against their closed forms.  Thin coating on fixed
# grids, a 4-point thick study at tol 1e-4 and --constants --substrate
# thin: about 15 s.  TAP output.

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

# the --table readers: --torque-curves takes the table's outlet and names
# it; at the table's own Lambda its Omega is the row's (Akima through the
# nodes), Lambda - lambda with lambda from the row's A and B (Akima needs
# 5 rows: a sweep of 6)
sw6="--sweep 0.1:10:6 --substrate thin --n 800 --cavitation reynolds"
run $sw6 --cavity-pressure 0.5 --output c6.csv
run --sweep 0.1:10:6 --substrate thin --n 800 --output n6.csv
run --torque-curves 0 --table c6.csv --substrate thin --format json
if command -v python3 >/dev/null 2>&1; then
  python3 -c "
import json,sys,math
d=json.load(open('$tmp/out'))
row=[l for l in open('$tmp/c6.csv') if l.startswith('5,')][0].strip().split(',')
L,A,B=float(row[1]),float(row[6]),float(row[8])
lam=0.5*L*(1+3*A/B)
pts=[p for p in d['curves'][0]['points'] if abs(p['Lambda']/L-1)<1e-12]
good=d['cavitation']=='reynolds' and d['cavity_pressure']==0.5 and len(pts)==1
good=good and abs(pts[0]['lambda']-lam)<=1e-12*lam and abs(pts[0]['Omega']-(L-lam))<=1e-12*L
print('# Lambda %g: curve lambda %.12g, from the row %.12g' % (L, pts[0]['lambda'] if pts else float('nan'), lam))
sys.exit(0 if good else 1)"
  ok $? "--torque-curves on a cavitating table (exit $rc): names the outlet, the row's Omega at its Lambda"
else
  count=$((count + 1)); echo "ok $count # SKIP python3 not installed"
fi
run --torque-curves 0 --table n6.csv --substrate thin --format json
grep -q cavitation "$tmp/out"
[ $? -ne 0 ] && [ "$rc" -eq 0 ]
ok $? "--torque-curves on a Sommerfeld table (exit $rc): no cavitation key"
# --sliding needs the table's outlet
refused "cavitating sweep" --sliding 2 --table s.csv --substrate thin --n 800
refused "cavity_pressure=0.5" --sliding 2 --table s.csv --substrate thin \
  --n 800 --cavitation reynolds --cavity-pressure 0.25
refused "Sommerfeld sweep" --sliding 2 --table n.csv --substrate thin \
  --n 800 --cavitation reynolds
run --sliding 8 --table s.csv --substrate thin --n 800 --cavitation reynolds \
  --cavity-pressure 0.5 --format json
cp "$tmp/out" "$tmp/sl.json"
run --lambda 10 --substrate thin --n 800 --cavitation reynolds \
  --cavity-pressure 0.5 --format json
if command -v python3 >/dev/null 2>&1; then
  python3 -c "
import json,sys
d=json.load(open('$tmp/sl.json')); s=d['states'][0]
good=d['cavitation']=='reynolds' and d['cavity_pressure']==0.5 and d['count']==1
# the rupture moves with Lambda along the branch: compare at the state
print('# state Lambda %.10g +- %.2g, x_rupture %.8g +- %.2g' % (s['Lambda'], s['error_estimate']['Lambda'], s['x_rupture'], s['error_estimate']['x_rupture']))
good=good and s['x_rupture']>1 and s['cavitated_length']>0 and s['error_estimate']['x_rupture']>0
sys.exit(0 if good else 1)"
  ok $? "--sliding 8 on the cavitating table (P = 0.5): one state with a rupture and its bars"
  L=$(python3 -c "import json; print(repr(json.load(open('$tmp/sl.json'))['states'][0]['Lambda']))")
  run --lambda "$L" --substrate thin --n 800 --cavitation reynolds \
    --cavity-pressure 0.5 --format json
  python3 -c "
import json,sys
s=json.load(open('$tmp/sl.json'))['states'][0]; d=json.load(open('$tmp/out'))
e=d['error_estimate']
good=abs(d['lambda']-8)<=e['lambda']+1e-9 and abs(d['x_rupture']-s['x_rupture'])<=e['x_rupture']+s['error_estimate']['x_rupture']
print('# direct solve at the state: lambda %.10g +- %.2g (want 8), x_rupture %.8g' % (d['lambda'], e['lambda'], d['x_rupture']))
sys.exit(0 if good else 1)"
  ok $? "  a direct solve at the state's Lambda has lambda = 8 and its rupture within the bars"
else
  count=$((count + 2)); echo "ok $count # SKIP python3 not installed"
fi
# --sweep --torque-curves with the outlet
run $sw6 --cavity-pressure 0.5 --output t.csv --torque-curves 0
[ "$rc" -eq 0 ] && grep -q '^# Reynolds outlet' "$tmp/out" &&
  [ "$(grep -c '^0,' "$tmp/out")" -eq 41 ]
ok $? "--sweep --torque-curves --cavitation reynolds (exit $rc): the outlet named, 41 points"

# physical units: P in Pa is P / p_Hertz; with P large the states are the
# Sommerfeld ones on the same (graded) grid within their bars (the film is
# the same to round-off, but a cavitating run reports its finest grid's
# value where the Sommerfeld one extrapolates: doc/model.md sec. 8)
si="--radius 0.01 --load 100 --shear-modulus 1e5 --poisson 0.3 --viscosity 1
  --speed 0.3 --substrate thin --thickness 5e-5 --n 800 --lambda-range 0.3:30:6"
run $si --cavitation reynolds --cavity-pressure-si 20000 --format json
cp "$tmp/out" "$tmp/si_cav.json"
run $si --cavitation reynolds --cavity-pressure-si 1e16 --format json
cp "$tmp/out" "$tmp/si_big.json"
run $si --grid graded --format json
cp "$tmp/out" "$tmp/si_som.json"
if command -v python3 >/dev/null 2>&1; then
  python3 -c "
import json,sys
c,b,n=(json.load(open('$tmp/'+f)) for f in ('si_cav.json','si_big.json','si_som.json'))
P=20000/c['si']['p_hertz_Pa']
good=abs(c['cavity_pressure']-P)<=1e-15*P and c['si']['cavity_pressure_Pa']==20000 and c['count']>=1
s=c['states'][0]
print('# P = %.10g (20000 Pa / p_Hertz %.6g Pa); state Lambda %.10g, x_rupture %.6g m' % (c['cavity_pressure'], c['si']['p_hertz_Pa'], s['Lambda'], s['si']['x_rupture_m']['value']))
good=good and abs(s['si']['x_rupture_m']['value']-s['x_rupture']*c['si']['half_width_m'])<=1e-15*s['si']['x_rupture_m']['value']
ok2=b['count']==n['count']>0 and all(abs(x['Lambda']-y['Lambda'])<=x['error_estimate']['Lambda']+y['error_estimate']['Lambda'] and abs(x['h0']-y['h0'])<=x['error_estimate']['h0']+y['error_estimate']['h0'] for x,y in zip(b['states'],n['states']))
print('# P = 1e16 Pa: %d states, Lambda %s; Sommerfeld %s' % (b['count'], [x['Lambda'] for x in b['states']], [y['Lambda'] for y in n['states']]))
sys.exit(0 if good and ok2 else 1)"
  ok $? "physical units with --cavity-pressure-si: P = PA / p_Hertz, the rupture in m; P = 1e16 Pa gives the Sommerfeld states"
else
  count=$((count + 1)); echo "ok $count # SKIP python3 not installed"
fi

# the thick substrate, P = 0: the cavity runs to x_max
run --sweep 1:10:2 --n 800 --cavitation reynolds --output k.csv
awk -F, 'NR > 3 { if (!($3 == 1 && $22 > 1 && $24 == "inf")) bad = 1; n++ }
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
# the thin coating's cavitating constants against their closed forms
# (the issue's digits: K = 0.2039570, X_r = 0.4751299; sqrt(6)/9), the
# rolling ratio against the rigid film's (1 - r)/(1 + r) computed from
# them and against the Sommerfeld small-Lambda ratio
run --constants --substrate thin --format json
if command -v python3 >/dev/null 2>&1; then
  python3 -c "
import json,sys,math
d=json.load(open('$tmp/out'))
X=0.4751299; K=0.2039570
I1=math.atan(X)+math.pi/2; I2=0.5*(X/(1+X*X)+math.atan(X))+math.pi/4
r=3*(I1-(1+X*X)*I2)/math.pi
want={'thin_rigid_h0_cavitating': 3*K/4, 'thin_rigid_rupture_cavitating': X,
      'thin_rigid_rolling_ratio_cavitating': (1-r)/(1+r),
      'thin_H_star_cavitating': math.sqrt(6)/9}
good=True
for k,w in want.items():
    c=d[k]
    ok1=abs(c['value']-c['closed_form'])<=c['error'] and abs(c['closed_form']-w)<=1e-7 and c['error']<1e-4
    print('# %s %.9g +- %.2g, closed form %.9g, independent %.9g: %s' % (k, c['value'], c['error'], c['closed_form'], w, 'ok' if ok1 else 'MISSES'))
    good=good and ok1
a,b=d['thin_rolling_ratio_cavitating'],d['thin_rolling_ratio']
ok1=abs(a['value']-b['value'])<=a['error']+b['error']
print('# thin_rolling_ratio_cavitating %.9g +- %.2g, Sommerfeld %.9g +- %.2g' % (a['value'],a['error'],b['value'],b['error']))
sys.exit(0 if good and ok1 else 1)" && [ "$rc" -eq 0 ]
  ok $? "--constants --substrate thin (exit $rc): the cavitating constants at their closed forms within the bars"
  # thin_Lambda_c0_cavitating (on n = 6400) against c on the finer fixed
  # grid n = 12800 (c's bars 2e-9, against 6e-8 at the default tol): c
  # changes sign across root +- its bar, beyond c's own bars
  cp "$tmp/out" "$tmp/const.json"
  set -- $(python3 -c "
import json
c=json.load(open('$tmp/const.json'))['thin_Lambda_c0_cavitating']
print(repr(c['value']-c['error']), repr(c['value']+c['error']))")
  run --lambda "$1" --substrate thin --cavitation reynolds --n 12800 \
    --format json
  cp "$tmp/out" "$tmp/lo.json"
  run --lambda "$2" --substrate thin --cavitation reynolds --n 12800 \
    --format json
  python3 -c "
import json,sys
a=json.load(open('$tmp/lo.json')); b=json.load(open('$tmp/out'))
ca,ea,cb,eb=a['c'],a['error_estimate']['c'],b['c'],b['error_estimate']['c']
print('# c(root - bar) = %.3g +- %.2g, c(root + bar) = %.3g +- %.2g (n = %d, %d)' % (ca,ea,cb,eb,a['n'],b['n']))
sys.exit(0 if ca > ea and cb < -eb else 1)"
  ok $? "thin_Lambda_c0_cavitating: c changes sign across its bar on a finer grid"
else
  count=$((count + 1)); echo "ok $count # SKIP python3 not installed"
fi
echo "1..$count"
