#!/bin/sh
# cli-layer.sh -- the elastic layer on the command line (issue 18): a
# single solve's JSON keys, and --layer-family's table against its limits:
# at D = 1000 the layer is the half-space (Omega/lambda, h_min, h0 within
# 1e-4 relative: the deviation falls like D^-2, 4.5e-5 at D = 100), at D =
# 1e-3 its mapped Winkler limit (h_min, h0 within 1e-3); every row solved,
# the CSV complete, the JSON rows as many.  Seconds.  TAP output.

. "${top_srcdir:-$(dirname "$0")/..}/tests/cli-lib.sh"
cli_setup cli-layer

# a single solve: the layer's keys in JSON
(cd "$tmp" && "$prog" --substrate layer --thickness 0.5 --poisson 0.3 \
  --lambda 0.1 --format json) >"$tmp/one.json" 2>"$tmp/one.err"
rc=$?
keys_ok=0
for k in '"substrate": "layer"' '"thickness": 0.5' '"poisson": 0.3' \
  '"base": "bonded"' '"contact_halfwidth": 0.'; do
  grep -F -q -e "$k" "$tmp/one.json" || keys_ok=1
done
[ "$rc" -eq 0 ] && [ "$keys_ok" -eq 0 ]
ok $? "--substrate layer --thickness 0.5 --poisson 0.3 --lambda 0.1: exit $rc, JSON with substrate, thickness, poisson, base, contact_halfwidth"

# the family: 3 Lambda x (half-space, D = 1e-3 with its Winkler limit,
# D = 1000) = 12 rows
(cd "$tmp" && "$prog" --layer-family 1e-3,1000 --lambda-range 0.01:1:3 \
  --poisson 0.3 --tol 1e-5 --output fam.csv --format json) \
  >"$tmp/fam.json" 2>"$tmp/fam.err"
rc=$?
rows=$(grep -c '^\(half-space\|layer\|winkler\),' "$tmp/fam.csv" 2>/dev/null)
solved=$(grep -c ',success,' "$tmp/fam.csv" 2>/dev/null)
jrows=$(grep -c '"model": ' "$tmp/fam.json" 2>/dev/null)
[ "$rc" -eq 0 ] && [ "$rows" -eq 12 ] && [ "$solved" -eq 12 ] && [ "$jrows" -eq 12 ]
ok $? "--layer-family 1e-3,1000 over 3 Lambda: exit $rc, $rows CSV rows ($solved solved), $jrows JSON rows (12 each)"

# compare rows of model A (D_A) and model B (D_B) at each Lambda: columns
# 5 (Omega/lambda), 7 (h_min), 9 (h0); prints the largest relative
# difference
worst() {
  awk -F, -v a="$1" -v da="$2" -v b="$3" -v db="$4" '
    function abs(v) { return v < 0 ? -v : v }
    $1 == a && $2 + 0 == da + 0 { for (c = 5; c <= 9; c += 2) A[$3, c] = $c }
    $1 == b && ($2 == db || $2 + 0 == db + 0) { for (c = 5; c <= 9; c += 2) B[$3, c] = $c }
    END {
      w = 0
      for (k in A) if (k in B) {
        r = abs(A[k] - B[k]) / abs(B[k]); if (r > w) w = r; n++
      }
      printf "%.2e %d\n", (n ? w : -1), n
    }' "$tmp/fam.csv"
}
set -- $(worst layer 1000 half-space inf)
awk -v w="$1" -v n="$2" 'BEGIN { exit !(n == 9 && w >= 0 && w <= 1e-4) }'
ok $? "D = 1000 against the half-space: Omega/lambda, h_min, h0 within $1 <= 1e-4 relative ($2 values)"
set -- $(worst layer 0.001 winkler 0.001)
awk -v w="$1" -v n="$2" 'BEGIN { exit !(n == 9 && w >= 0 && w <= 1e-3) }'
ok $? "D = 1e-3 against its Winkler limit: within $1 <= 1e-3 relative ($2 values)"

# --sliding on a deep layer finds the half-space's state: D = 1000 (its
# deviation falls like D^-2: 5e-6 of h_min at Lambda = 0.01 from D = 1000)
(cd "$tmp" && "$prog" --sliding 0.01 --format json) >"$tmp/sl0.json" 2>&1
(cd "$tmp" && "$prog" --sliding 0.01 --substrate layer --thickness 1000 \
  --poisson 0.3 --format json) >"$tmp/sl1.json" 2>"$tmp/sl1.err"
rc=$?
L0=$(grep -o '{"Lambda": [^,]*' "$tmp/sl0.json" | sed -n '1s/.*: //p')
L1=$(grep -o '{"Lambda": [^,]*' "$tmp/sl1.json" | sed -n '1s/.*: //p')
awk -v a="$L1" -v b="$L0" 'BEGIN { d = a - b; if (d < 0) d = -d;
  exit !(b > 0 && d <= 1e-4 * b) }'
s=$?
[ "$rc" -eq 0 ] && [ "$s" -eq 0 ] && grep -q '"thickness": 1000' "$tmp/sl1.json"
ok $? "--sliding 0.01 on the layer D = 1000: exit $rc, Lambda = $L1 against the half-space's $L0 (1e-4 relative)"

# physical units: d = 1 mm under the half-space's a, the state found
(cd "$tmp" && "$prog" --radius 0.01 --load 10 --shear-modulus 1e5 \
  --poisson 0.45 --viscosity 1 --speed 0.01 --substrate layer \
  --thickness 1e-3 --format json) >"$tmp/si.json" 2>"$tmp/si.err"
rc=$?
grep -q '"substrate": "layer"' "$tmp/si.json" &&
  grep -q '"thickness_ratio": ' "$tmp/si.json" &&
  grep -q '"count": 1' "$tmp/si.json"
s=$?
[ "$rc" -eq 0 ] && [ "$s" -eq 0 ]
ok $? "physical units with --substrate layer --thickness 1e-3 (m): exit $rc, one state, d/a in the JSON"

# --torque-curves from a layer's sweep
(cd "$tmp" && "$prog" --sweep 0.01:10:6 --substrate layer --thickness 0.5 \
  --poisson 0.3 --tol 1e-4 --output lsw.csv >/dev/null 2>&1 &&
  "$prog" --torque-curves 0,0.05 --table lsw.csv) >"$tmp/curves.csv" \
  2>"$tmp/curves.err"
rc=$?
rows=$(grep -c '^0\(\.05\)\?,' "$tmp/curves.csv")
[ "$rc" -eq 0 ] && [ "$rows" -gt 4 ]
ok $? "--torque-curves 0,0.05 on a layer's --sweep: exit $rc, $rows curve rows"
echo "1..$count"
