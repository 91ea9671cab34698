#!/bin/sh
# doc/figures.sh -- redraw the figures of doc/model.md section 5 from the
# program's own output ("make figures" runs it).
#
#   sh doc/figures.sh EHL_SPECTRAL GNUPLOT DATADIR FIGDIR
#
# EHL_SPECTRAL  the built apps/ehl-spectral
# GNUPLOT       the gnuplot to run (5.x, pngcairo terminal)
# DATADIR       where the data files go (the build directory's figures-data)
# FIGDIR        where the PNGs go (doc/figures in the source tree)
#
# Runs (about 45 s in all on this machine):
#   - one --sweep per substrate, Lambda = 1e-4..1e4, 10 points per decade,
#     --tol 1e-4 (relative error of c, A, B below 1e-4: far below what a plot
#     shows; the error bars are in the CSV);
#   - --profile at Lambda = 0.05, 0.5, 5, 50, 200 (--tol 1e-4);
#   - --torque-curves on the thick sweep (Akima interpolation, no new solves);
#   - --constants --format json --tol 1e-4 (about 20 s) for K_third,
#     Lambda_c0, thin_rolling_ratio and thin_K_seventh.
# It then fits a closed form of the torque-free Omega(lambda) (thick) to the
# sweep's own rows and writes it to DATADIR/omega-fit.txt (see below).
#
# Figures (FIGDIR):
#   c-thick.png        c(Lambda), zero crossing, c_dry and -48^(-1/3) Lambda^(2/3)
#   profiles-thick.png p(x) with the dry Hertz pressure; h(x) on a second panel
#   AB-thick.png       A, B with the large-Lambda asymptotes and the small-Lambda
#                      slopes 4/5 and 2/5
#   omega-thick.png    torque-free Omega(lambda), both asymptotes, closed form
#   torque-thick.png   Omega(lambda) at T = 0, +-0.05, +-0.15, +-0.2, +-0.3
#   thin.png           thin coating: c(Lambda) and torque-free Omega(lambda)
#   layer-family.png   the elastic layer (nu = 0.3) at D = 1e-3 .. 1e3: torque-
#                      free Omega/lambda and h_min against Lambda, with the
#                      half-space and each D's mapped Winkler limit

set -e

if test $# -ne 4; then
  echo "usage: $0 EHL_SPECTRAL GNUPLOT DATADIR FIGDIR" >&2
  exit 2
fi
EHL=$1
GP=$2
D=$3
F=$4
mkdir -p "$D" "$F"
TOL=1e-4
SWEEP=1e-4:1e4:81
TORQUES=0,+-0.05,+-0.15,+-0.2,+-0.3
PROFILES="0.05 0.5 5 50 200"
start=$(date +%s)

say() { echo "figures: $*" >&2; }

# ---------------------------------------------------------------- data
for s in thick thin; do
  if test -s "$D/sweep-$s.csv" && head -2 "$D/sweep-$s.csv" | \
       grep -q "substrate=$s lo=0.0001 hi=10000 points=81 n=0 tol=0.0001 "; then
    say "sweep-$s.csv: kept (delete it to solve again)"
  else
    say "sweep $s $SWEEP --tol $TOL"
    "$EHL" --sweep $SWEEP --substrate $s --tol $TOL \
      --output "$D/sweep-$s.csv" 2>/dev/null
  fi
done

for L in $PROFILES; do
  say "profile Lambda = $L"
  "$EHL" --lambda $L --tol $TOL --format json \
    --profile "$D/profile-$L.csv" >"$D/profile-$L.json"
done

say "torque curves $TORQUES"
"$EHL" --torque-curves $TORQUES --table "$D/sweep-thick.csv" \
  >"$D/torque-curves-thick.csv"
# One file per torque (the rows of one curve are in order along it).
for T in 0 0.05 -0.05 0.15 -0.15 0.2 -0.2 0.3 -0.3; do
  awk -F, -v T=$T '$1 == T && $1 != "T" && $1 !~ /^#/ { print $4, $6 }' \
    "$D/torque-curves-thick.csv" >"$D/curve-T$T.dat"
done

FAMILY=1e-3,1e-2,1e-1,1,10,100,1e3
if ! test -s "$D/layer-family.csv"; then
  say "layer family $FAMILY, Lambda = 1e-4..1e4 --tol $TOL"
  "$EHL" --layer-family $FAMILY --lambda-range 1e-4:1e4:17 --poisson 0.3 \
    --tol $TOL --output "$D/layer-family.csv" >/dev/null
fi
# one file per model and D: Lambda, Omega/lambda, h_min
awk -F, '/^(layer|winkler|half-space),/ && $4 == "success" {
    f = dir "/family-" $1 "-" sprintf("%g", $2) ".dat"; print $3, $5, $7 > f }' \
  dir="$D" "$D/layer-family.csv"

if ! test -s "$D/constants.json"; then
  say "constants --tol $TOL"
  "$EHL" --constants --format json --tol $TOL >"$D/constants.json"
fi
const() {
  sed -n "s/^ *\"$1\": {\"value\": \([^,]*\),.*/\1/p" "$D/constants.json"
}
K3=$(const K_third)
LC0=$(const Lambda_c0)
TLC0=$(const thin_Lambda_c0)
RR=$(const thin_rolling_ratio)
K7=$(const thin_K_seventh)

# Torque-free rows straight from the sweep: Omega = (Lambda/2)(1 - 3A/B)
# (T = 0, both substrates), lambda = Lambda - Omega.
for s in thick thin; do
  awk -F, '/^[0-9]/ && $3 == 1 {
      L = $2; A = $7; B = $9; O = 0.5 * L * (1 - 3 * A / B);
      printf "%.12g %.12g %.12g %.12g %.12g %.12g\n", L, $5, A, B, L - O, O }' \
    "$D/sweep-$s.csv" >"$D/table-$s.dat"
done

# ---------------------------------------------------------------- fit
# Closed form of the torque-free Omega(lambda), thick substrate.  With
# r = 3A/B, Omega/lambda = (1 - r)/(1 + r) = 1/(1 + 2 s), s = r/(1 - r), and
#
#   s(lambda) = a lambda^p (1 + (lambda/lambda_c)^w)^((2/3 - p)/w),
#   a = lambda_c^(2/3 - p) / (2 K_third),
#
#   Omega = lambda / (1 + 2 s(lambda)),
#
# which is exact in both limits for any p < 2/3, w > 0, lambda_c > 0:
# Omega/lambda -> 1 as lambda -> 0 (like 1 - 2 a lambda^p) and
# Omega -> K_third lambda^(1/3) as lambda -> inf (K_third from --constants).
# p, w and lambda_c are fitted to the sweep's rows by nonlinear least squares
# in ln Omega (gnuplot's fit, Levenberg-Marquardt); the maximum relative error
# over the rows is reported.
"$GP" >"$D/omega-fit.log" 2>&1 <<EOF
K = $K3
p = 0.4; w = 1; lc = 0.5
s(x) = (exp(lc)**(2.0/3 - p)/(2*K)) * x**p * (1 + (x/exp(lc))**w)**((2.0/3 - p)/w)
g(x) = x/(1 + 2*s(x))
fit log(g(x)) "$D/table-thick.dat" using 5:(log(\$6)) via p, w, lc
stats "$D/table-thick.dat" using (abs(g(\$5)/\$6 - 1)) nooutput
set print "$D/omega-fit.txt"
print "# closed form of the torque-free Omega(lambda), thick substrate, fitted to ", STATS_records, " sweep rows"
print "# Omega = lambda/(1 + 2 s), s = a lambda^p (1 + (lambda/lambda_c)^w)^((2/3 - p)/w), a = lambda_c^(2/3 - p)/(2 K_third)"
print sprintf("K_third %.6f", K)
print sprintf("p %.6f", p)
print sprintf("w %.6f", w)
print sprintf("lambda_c %.6f", exp(lc))
print sprintf("a %.6f", exp(lc)**(2.0/3 - p)/(2*K))
print sprintf("max_rel_error %.3g", STATS_max)
EOF
FP=$(awk '$1 == "p" { print $2 }' "$D/omega-fit.txt")
FW=$(awk '$1 == "w" { print $2 }' "$D/omega-fit.txt")
FC=$(awk '$1 == "lambda_c" { print $2 }' "$D/omega-fit.txt")
FE=$(awk '$1 == "max_rel_error" { print $2 }' "$D/omega-fit.txt")
cat "$D/omega-fit.txt"

# ---------------------------------------------------------------- plots
"$GP" <<EOF
set terminal pngcairo size 900,650 enhanced font "sans,12"
set datafile separator ","
set key box opaque
set grid
cdry = 0.5 + log(2)
k48 = 48.0**(1.0/6)

# (a) c(Lambda), thick
set output "$F/c-thick.png"
set title "Indentation c({/Symbol L}), thick substrate (ehl-spectral --sweep, tol $TOL)"
set logscale x
set format x "10^{%T}"
set xrange [1e-3:1e3]
set yrange [-30:3]
set xlabel "{/Symbol L}"
set ylabel "c"
set key left bottom
set arrow 1 from $LC0, graph 0 to $LC0, graph 1 nohead dt 3 lc "gray40"
set label 1 sprintf("c = 0 at {/Symbol L} = %.4f", $LC0) at $LC0*1.3, 1.5
plot "$D/sweep-thick.csv" using 2:5 with linespoints pt 7 ps 0.6 lw 2 title "c (this program)", \
     cdry with lines dt 2 lw 2 title "c_{dry} = 1/2 + ln 2", \
     -48**(-1.0/3)*x**(2.0/3) with lines dt 4 lw 2 title "-48^{-1/3} {/Symbol L}^{2/3}", \
     0 with lines lc "black" lw 1 notitle
unset arrow 1
unset label 1

# (c) A and B, thick
set output "$F/AB-thick.png"
set title "A({/Symbol L}), B({/Symbol L}), thick substrate"
set logscale xy
set format y "10^{%T}"
set xrange [1e-4:1e4]
set yrange [*:*]
set ylabel "A, B"
set key left top
A0 = real(system("awk 'NR == 1 { print \$3 }' $D/table-thick.dat"))
B0 = real(system("awk 'NR == 1 { print \$4 }' $D/table-thick.dat"))
plot "$D/sweep-thick.csv" using 2:7 with linespoints pt 7 ps 0.6 lw 2 title "A", \
     "$D/sweep-thick.csv" using 2:9 with linespoints pt 5 ps 0.6 lw 2 title "B", \
     k48/3*pi*x**(2.0/3) with lines dt 2 lw 2 lc 1 title "48^{1/6}/3 {/Symbol p L}^{2/3}", \
     k48*pi*x**(2.0/3) with lines dt 2 lw 2 lc 2 title "48^{1/6} {/Symbol p L}^{2/3}", \
     (x < 1 ? A0*(x/1e-4)**0.8 : 1/0) with lines dt 3 lw 2 lc 1 title "slope 4/5 (small {/Symbol L})", \
     (x < 1 ? B0*(x/1e-4)**0.4 : 1/0) with lines dt 3 lw 2 lc 2 title "slope 2/5 (small {/Symbol L})"

# (d) torque-free Omega(lambda), thick
set output "$F/omega-thick.png"
set title "Torque-free rotation {/Symbol W}({/Symbol l}), thick substrate"
set xrange [*:*]
set xlabel "sliding speed {/Symbol l} = {/Symbol L} - {/Symbol W}"
set ylabel "{/Symbol W}"
set format x "10^{%T}"
set key left top
cf(x) = x/(1 + 2*($FC**(2.0/3 - $FP)/(2*$K3))*x**$FP*(1 + (x/$FC)**$FW)**((2.0/3 - $FP)/$FW))
set datafile separator whitespace
plot "$D/table-thick.dat" using 5:6 with points pt 7 ps 0.8 title "{/Symbol W} at the sweep's {/Symbol L}", \
     "$D/curve-T0.dat" using 1:2 with lines lw 1 lc 1 title "Akima interpolation (--torque-curves 0)", \
     x with lines dt 2 lw 2 title "{/Symbol W} = {/Symbol l}", \
     $K3*x**(1.0/3) with lines dt 4 lw 2 title sprintf("K_{third} {/Symbol l}^{1/3}, K_{third} = %.5f", $K3), \
     cf(x) with lines lw 2 lc "black" dt 1 title sprintf("closed form (max rel. error %.2g)", $FE)

# (e) Omega(lambda) at several torques, thick: the whole range (log lambda)
# and a zoom near lambda = 0 with the back-spin branches (lambda < 0 for
# T > 0, Omega < 0 for T < 0).  Same colour for +T and -T; -T dashed.
set terminal pngcairo size 900,1100 enhanced font "sans,12"
set output "$F/torque-thick.png"
set multiplot layout 2,1
set datafile separator whitespace
set title "{/Symbol W}({/Symbol l}) at applied torques T, thick substrate (--torque-curves)"
set logscale x
unset logscale y
set format x "10^{%T}"
set format y "%g"
set xrange [1e-4:1e4]
set yrange [-4:17]
set key left top
set xlabel "sliding speed {/Symbol l} = {/Symbol L} - {/Symbol W}"
set ylabel "{/Symbol W}"
set xzeroaxis lt -1
C(T) = "$D/curve-T".T.".dat"
plot C("0") using 1:2 with lines lw 2 lc "black" title "T = 0", \
     for [i=1:4] C(word("0.05 0.15 0.2 0.3", i)) using 1:2 with lines lw 2 lc i title "T = ".word("0.05 0.15 0.2 0.3", i), \
     for [i=1:4] C(word("-0.05 -0.15 -0.2 -0.3", i)) using 1:2 with lines lw 2 dt 2 lc i title "T = ".word("-0.05 -0.15 -0.2 -0.3", i)
set title "Near {/Symbol l} = 0: reversed translation ({/Symbol l} < 0, T > 0) and back-spin ({/Symbol W} < 0, T < 0)"
unset logscale x
set format x "%g"
set xrange [-0.06:0.1]
set yrange [-0.06:0.2]
set yzeroaxis lt -1
set key right bottom
replot
unset multiplot
unset xzeroaxis
unset yzeroaxis
set datafile separator ","

# (f) thin coating: c(Lambda) and torque-free Omega(lambda)
set output "$F/thin.png"
set datafile separator whitespace
set multiplot layout 2,1
set title "Thin coating: indentation c({/Symbol L})"
set logscale x
set format x "10^{%T}"
set xrange [1e-3:1e3]
set yrange [-15:2]
set xlabel "{/Symbol L}"
set ylabel "c"
set key left bottom
set arrow 1 from $TLC0, graph 0 to $TLC0, graph 1 nohead dt 3 lc "gray40"
set label 1 sprintf("c = 0 at {/Symbol L} = %.4f", $TLC0) at $TLC0*1.3, 1
plot "$D/table-thin.dat" using 1:2 with linespoints pt 7 ps 0.6 lw 2 title "c (this program)", \
     1 with lines dt 2 lw 2 title "c_{dry} = 1", \
     -(pi/128)**(2.0/7)*x**(4.0/7) with lines dt 4 lw 2 title "-({/Symbol p}/128)^{2/7} {/Symbol L}^{4/7}", \
     0 with lines lc "black" lw 1 notitle
unset arrow 1
unset label 1
set title "Thin coating: torque-free rotation {/Symbol W}({/Symbol l})"
set logscale xy
set xrange [*:*]
set yrange [*:*]
set format y "10^{%T}"
set xlabel "sliding speed {/Symbol l} = {/Symbol L} - {/Symbol W}"
set ylabel "{/Symbol W}"
set key left top
k7 = 7/(3*pi**(10.0/7))
plot "$D/table-thin.dat" using 5:6 with linespoints pt 7 ps 0.6 lw 2 title "{/Symbol W} (this program)", \
     $RR*x with lines dt 2 lw 2 title sprintf("%.4f {/Symbol l} (thin\\\\_rolling\\\\_ratio)", $RR), \
     k7*x**(1.0/7) with lines dt 4 lw 2 title "7/(3{/Symbol p}^{10/7}) {/Symbol l}^{1/7}"
unset multiplot
EOF

# (b) profiles: after the rest (own terminal size, two panels)
"$GP" <<EOF
set terminal pngcairo size 900,1000 enhanced font "sans,12"
set output "$F/profiles-thick.png"
set datafile separator ","
set key box opaque
set grid
set multiplot layout 2,1
set xrange [-5:5]
set title "Pressure p(x), thick substrate (--profile, tol $TOL)"
set xlabel "x"
set ylabel "p"
set yrange [0:1.6]
set key right top
plot for [L in "$PROFILES"] "$D/profile-".L.".csv" using 1:2 with lines lw 2 title "{/Symbol L} = ".L, \
     (abs(x) < 1 ? sqrt(1 - x*x) : 1/0) with lines dt 2 lw 2 lc "black" title "dry Hertz sqrt(1 - x^2)"
set title "Film thickness h(x)"
set ylabel "h"
set logscale y
set yrange [1e-2:100]
set format y "10^{%T}"
set key right top
plot for [L in "$PROFILES"] "$D/profile-".L.".csv" using 1:3 with lines lw 2 title "{/Symbol L} = ".L
unset multiplot
EOF

# (g) the layer family: its own terminal size, two panels
"$GP" <<EOF
set terminal pngcairo size 900,1000 enhanced font "sans,12"
set output "$F/layer-family.png"
set key box opaque
set grid
set multiplot layout 2,1
set logscale x
set format x "10^{%T}"
set xlabel "{/Symbol L}"
set title "Elastic layer on a rigid base ({/Symbol n} = 0.3, bonded): torque-free rotation"
set ylabel "{/Symbol W}/{/Symbol l}"
set yrange [0:1]
set key right top
DS = "0.001 0.01 0.1 1 10 100 1000"
plot for [i=1:words(DS)] "$D/family-layer-".word(DS, i).".dat" using 1:2 with linespoints pt 7 ps 0.5 lw 2 lc i title "D = ".word(DS, i), \
     for [i=1:3] "$D/family-winkler-".word(DS, i).".dat" using 1:2 with lines dt 2 lw 2 lc i notitle, \
     "$D/family-half-space-inf.dat" using 1:2 with lines lw 3 lc "black" title "half-space (D = {/Symbol \245})"
set title "Minimum film h_{min} (dashed: the coating's limit mapped, D = 1e-3 .. 1e-1)"
set ylabel "h_{min}"
set logscale y
set format y "10^{%T}"
set yrange [*:*]
set key left top
plot for [i=1:words(DS)] "$D/family-layer-".word(DS, i).".dat" using 1:3 with linespoints pt 7 ps 0.5 lw 2 lc i title "D = ".word(DS, i), \
     for [i=1:3] "$D/family-winkler-".word(DS, i).".dat" using 1:3 with lines dt 2 lw 2 lc i notitle, \
     "$D/family-half-space-inf.dat" using 1:3 with lines lw 3 lc "black" title "half-space"
unset multiplot
EOF

say "wrote $F/c-thick.png profiles-thick.png AB-thick.png omega-thick.png torque-thick.png thin.png layer-family.png ($(($(date +%s) - start)) s)"
