#!/bin/sh
# cli-coupling.sh -- issue 5 on the command line: bad input of the new
# options (exit 2, one line naming the argument, nothing written), the
# sweep file (written, refused when truncated, corrupted or of another
# sweep, with nothing lost, resumed), --torque-curves and --sliding JSON.
# Small fixed grids: seconds.  TAP output.

. "${top_srcdir:-$(dirname "$0")/..}/tests/cli-lib.sh"
cli_setup cli-coupling

# bad WANT ARG...: exit 2, one stderr line naming WANT, empty stdout
bad() {
  want=$1; shift
  (cd "$tmp" && exec "$prog" "$@") >"$tmp/out" 2>"$tmp/err"
  rc=$?
  lines=$(awk 'END { print NR }' "$tmp/err")
  [ "$rc" -eq 2 ] && [ "$lines" -eq 1 ] && grep -F -q -e "$want" "$tmp/err" &&
    [ ! -s "$tmp/out" ]
  ok $? "$* : exit $rc, $lines line(s) naming $want"
  [ "$lines" -eq 1 ] || sed 's/^/# /' "$tmp/err"
}
si="--radius 0.01 --load 100 --poisson 0.3 --viscosity 1 --speed 1e-3"
bad --radius --radius 0 --load 100 --shear-modulus 1e5 --poisson 0.3 --viscosity 1 --speed 1
bad --load $si --load 5 --shear-modulus 1e5
bad --shear-modulus --radius 1 --load 1 --shear-modulus -1 --poisson 0.3 --viscosity 1 --speed 1
bad --youngs-modulus $si --shear-modulus 1e5 --youngs-modulus 3e5
bad --poisson --radius 1 --load 1 --shear-modulus 1 --poisson 0.6 --viscosity 1 --speed 1
bad --poisson --radius 1 --load 1 --shear-modulus 1 --poisson -1 --viscosity 1 --speed 1
bad --poisson --radius 1 --load 1 --shear-modulus 1 --poisson 0.5 --viscosity 1 --speed 1 --substrate thin --thickness 1e-4
bad --viscosity --radius 1 --load 1 --shear-modulus 1 --poisson 0.3 --viscosity nan --speed 1
bad --thickness $si --shear-modulus 1e5 --thickness 1e-4
bad --thickness $si --shear-modulus 1e5 --substrate thin
bad --speed --radius 1 --load 1 --shear-modulus 1 --poisson 0.3 --viscosity 1
bad --torque $si --shear-modulus 1e5 --torque 0.1
bad --sliding --sliding inf
bad --lambda --sliding 0.1 --lambda 1
bad --sweep --sweep 1:0.1:5 --output x.csv
bad --sweep --sweep 0.1:1 --output x.csv
bad --output --sweep 0.1:1:5
bad --torque-curves --torque-curves 0,,1 --table x.csv
bad --table --torque-curves 0.1
bad --resume --sweep 0.1:1:5 --resume
bad --threads --sweep 0.1:1:5 --output x.csv --threads 0
bad --threads --sweep 0.1:1:5 --output x.csv --threads 65
bad --threads --sweep 0.1:1:5 --output x.csv --threads two
bad --threads --lambda 1 --threads 2
bad --table --sliding 0.1 --table "$tmp/none.csv"

# a sweep, its curves, and resumption
run() { (cd "$tmp" && exec "$prog" "$@") >"$tmp/out" 2>"$tmp/err"; rc=$?; }
sw="--sweep 1:100:6 --substrate thin --n 1024"
run $sw --output s.csv
ok $rc "sweep 1:100:6: exit $rc"
[ -f "$tmp/s.csv" ] && [ ! -e "$tmp/s.csv.part" ] &&
  [ "$(grep -c '^[0-9]' "$tmp/s.csv")" -eq 6 ]
ok $? "s.csv has 6 rows, no .part left"
run --torque-curves 0,+-0.1 --table s.csv --substrate thin
[ "$rc" -eq 0 ] && [ "$(grep -c '^-0.1,' "$tmp/out")" -eq 41 ]
ok $? "--torque-curves: exit $rc, 41 points on the T = -0.1 curve"
head -n 5 "$tmp/s.csv" >"$tmp/t.csv.part"
printf '2,2.51' >>"$tmp/t.csv.part"
cp "$tmp/t.csv.part" "$tmp/t.keep"
run $sw --output t.csv --resume
[ "$rc" -eq 2 ] && grep -q truncated "$tmp/err" && cmp -s "$tmp/t.csv.part" "$tmp/t.keep"
ok $? "truncated .part refused (exit $rc), file unchanged"
head -n 5 "$tmp/s.csv" | sed '5s/,1,/,7,/' >"$tmp/c.csv.part"
run $sw --output c.csv --resume
[ "$rc" -eq 2 ] && grep -q "line 5" "$tmp/err"
ok $? "corrupted row refused (exit $rc): $(cat "$tmp/err")"
sed '1s/v1/v9/' "$tmp/s.csv" >"$tmp/v.csv.part"
run $sw --output v.csv --resume
[ "$rc" -eq 2 ] && grep -q "version 9" "$tmp/err"
ok $? "other format version refused (exit $rc)"
head -n 5 "$tmp/s.csv" >"$tmp/r.csv.part"
run --sweep 1:100:6 --substrate thin --n 2048 --output r.csv --resume
[ "$rc" -eq 2 ] && grep -q "different sweep" "$tmp/err" && [ -f "$tmp/r.csv.part" ]
ok $? "a different sweep refused (exit $rc), .part kept"
run $sw --output r.csv
[ "$rc" -eq 2 ] && grep -q -- "--resume" "$tmp/err"
ok $? "an existing .part without --resume refused (exit $rc)"
run $sw --output r.csv --resume
[ "$rc" -eq 0 ] && [ ! -e "$tmp/r.csv.part" ] && cmp -s "$(cut -d, -f1-20 "$tmp/r.csv" >"$tmp/r.cut"; echo "$tmp/r.cut")" \
  "$(cut -d, -f1-20 "$tmp/s.csv" >"$tmp/s.cut"; echo "$tmp/s.cut")"
ok $? "resumed sweep (exit $rc) equals the uninterrupted one"
# the points run on threads: the table is the same for any number of them
# (all but the wall_s column), and rows are written in order
run $sw --output p1.csv --threads 1
rc1=$rc
run $sw --output p3.csv --threads 3
[ "$rc1" -eq 0 ] && [ "$rc" -eq 0 ] && cmp -s "$(cut -d, -f1-20 "$tmp/p1.csv" >"$tmp/p1.cut"; echo "$tmp/p1.cut")" \
  "$(cut -d, -f1-20 "$tmp/p3.csv" >"$tmp/p3.cut"; echo "$tmp/p3.cut")" &&
  cmp -s "$tmp/p1.cut" "$tmp/s.cut"
ok $? "--threads 1 and 3 (exit $rc1, $rc) write the same table, equal to the default's"

# --sliding from the table, JSON
run --sliding 2 --torque 0.05 --substrate thin --n 1024 --table s.csv --format json
if command -v python3 >/dev/null 2>&1; then
  python3 -c "
import json,sys
d=json.load(open('$tmp/out'))
s=d['states']
sys.exit(0 if d['count']==len(s)==1 and abs(s[0]['lambda']-2)<1e-12 and abs(s[0]['Lambda']-s[0]['Omega']-2)<1e-9 else 1)"
  ok $? "--sliding 2 --torque 0.05 --table: one state, Lambda - Omega = 2 (exit $rc)"
else
  count=$((count + 1)); echo "ok $count # SKIP python3 not installed"
fi
echo "1..$count"
