#!/bin/sh
# cli-bad-input.sh -- every bad command line of ehl-spectral gets exit
# status 2, exactly one line "ehl-spectral: ..." on stderr naming the
# argument, nothing on stdout, and no file left behind; and the man page
# lists every option that --help prints.  TAP output.
#
# EHL_SPECTRAL          the program (default ./apps/ehl-spectral)
# EHL_SPECTRAL_WRAPPER  optional command prefix, split on blanks, e.g.
#                       "valgrind -q --error-exitcode=99 --leak-check=full"
# top_srcdir            source tree, for apps/ehl-spectral.1 (default: the
#                       directory above this script)

# shellcheck disable=SC2086  # the wrapper is split on purpose

srcdir_top=${top_srcdir:-$(dirname "$0")/..}
man_page=$srcdir_top/apps/ehl-spectral.1
. "$srcdir_top/tests/cli-lib.sh"
cli_setup cli-bad-input
work=$tmp/work             # the program runs here; must stay empty
regular=$tmp/regular       # a regular file: nothing can be created under it
: >"$regular"

# bad DESCRIPTION WANT ARG...: run the program with ARGs in an empty
# directory; expect status 2, one stderr line starting "ehl-spectral: " and
# containing WANT, empty stdout, and the directory still empty.
bad() {
  desc=$1 want=$2
  shift 2
  rm -rf "$work" && mkdir "$work"
  (cd "$work" && exec $EHL_SPECTRAL_WRAPPER "$prog" "$@") \
    >"$tmp/out" 2>"$tmp/err"
  rc=$?
  lines=$(awk 'END { print NR }' "$tmp/err")
  why=
  [ "$rc" -eq 2 ] || why="$why exit status $rc, not 2;"
  [ "$lines" -eq 1 ] || why="$why $lines lines on stderr, not 1;"
  grep -q '^ehl-spectral: ' "$tmp/err" || why="$why no 'ehl-spectral: ' prefix;"
  grep -F -q -e "$want" "$tmp/err" || why="$why message does not name '$want';"
  [ -s "$tmp/out" ] && why="$why output on stdout;"
  left=$(ls -A "$work")
  [ -z "$left" ] || why="$why left behind: $left;"
  [ -f "$regular" ] || why="$why $regular is no longer a regular file;"
  count=$((count + 1))
  if [ -z "$why" ]; then
    echo "ok $count - $desc: exit 2, one line naming $want"
  else
    echo "not ok $count - $desc:$why"
    sed 's/^/# stderr: /' "$tmp/err"
  fi
}

# --lambda: required, > 0, finite, the whole string a number.
for v in 0 -1 -0 nan inf -inf 1e400 1e-400 abc "" 1.0x " 1" "1 "; do
  bad "--lambda '$v'" --lambda --lambda "$v"
done
bad "--lambda without its argument" --lambda --lambda
bad "--lambda given twice" --lambda --lambda 1 --lambda 2
bad "missing --lambda" --lambda --torque 0.1
bad "no arguments at all" --lambda

# --substrate layer, --thickness, --poisson, --base, --layer-family (issue 18)
bad "--substrate layer without --thickness" --thickness --lambda 1 \
  --substrate layer
for v in 0 -1 nan inf 1e5 abc ""; do
  bad "--thickness '$v' (layer)" --thickness --lambda 1 --substrate layer \
    --thickness "$v"
done
bad "--poisson -0.2 (layer)" --poisson --lambda 1 --substrate layer \
  --thickness 1 --poisson -0.2
bad "--poisson 0.6 (layer)" --poisson --lambda 1 --substrate layer \
  --thickness 1 --poisson 0.6
bad "--base 'glued'" --base --lambda 1 --substrate layer --thickness 1 \
  --base glued
bad "--base without --substrate layer" --base --lambda 1 --base slip
bad "--substrate layer with --sliding, no --thickness" --thickness \
  --sliding 0.1 --substrate layer
bad "--substrate layer with --constants" "--substrate layer" --constants \
  --substrate layer
bad "--substrate layer with --boundary-layer" "--substrate layer" \
  --boundary-layer --lambda-range 1e-3:1e-2:3 --substrate layer
bad "--substrate layer in physical units, no --thickness" --thickness \
  --radius 0.01 --load 10 --shear-modulus 1e5 --poisson 0.3 --viscosity 1 \
  --speed 0.01 --substrate layer
bad "--substrate layer in physical units, --poisson -0.1" --poisson \
  --radius 0.01 --load 10 --shear-modulus 1e5 --poisson -0.1 --viscosity 1 \
  --speed 0.01 --substrate layer --thickness 1e-3
for v in 0 -1 1,,2 ,1 1e5 abc ""; do
  bad "--layer-family '$v'" --layer-family --layer-family "$v" \
    --lambda-range 0.01:1:3 --output f.csv
done
bad "--layer-family without --output" --output --layer-family 1 \
  --lambda-range 0.01:1:3
bad "--layer-family with --substrate thin" --layer-family --layer-family 1 \
  --lambda-range 0.01:1:3 --output f.csv --substrate thin

# --cavitation and --cavity-pressure (issue 19)
for v in -1 -0.5 nan inf 1e13 abc ""; do
  bad "--cavity-pressure '$v'" --cavity-pressure --lambda 1 \
    --cavitation reynolds --cavity-pressure "$v"
done
bad "--cavity-pressure without --cavitation reynolds" --cavity-pressure \
  --lambda 1 --cavity-pressure 0.1
bad "--cavity-pressure with --cavitation none" --cavity-pressure \
  --lambda 1 --cavitation none --cavity-pressure 0.1
bad "--cavitation 'jfo'" --cavitation --lambda 1 --cavitation jfo
bad "--cavitation on the uniform grid" --cavitation --lambda 1 \
  --cavitation reynolds --grid uniform
bad "--cavitation with --sliding on the uniform grid" --cavitation \
  --sliding 1 --cavitation reynolds --grid uniform
bad "--cavitation with --layer-family" --cavitation --layer-family 1 \
  --lambda-range 0.01:1:3 --output f.csv --cavitation reynolds
# physical units: P in Pa
si="--radius 0.01 --load 100 --shear-modulus 1e5 --poisson 0.3 --viscosity 1 --speed 1e-3"
for v in -1 nan inf abc ""; do
  bad "--cavity-pressure-si '$v'" --cavity-pressure-si $si \
    --cavitation reynolds --cavity-pressure-si "$v"
done
bad "--cavity-pressure-si 1e20 (1e12 p_Hertz at most)" --cavity-pressure-si \
  $si --cavitation reynolds --cavity-pressure-si 1e20
bad "--cavity-pressure-si without --cavitation reynolds" \
  --cavity-pressure-si $si --cavity-pressure-si 100
bad "--cavity-pressure in physical units" --cavity-pressure-si $si \
  --cavitation reynolds --cavity-pressure 0.1
bad "--cavity-pressure-si with --sliding" --cavity-pressure-si \
  --sliding 1 --cavitation reynolds --cavity-pressure-si 100
bad "--cavitation with --torque-curves (the table's outlet)" \
  "the table's outlet" --torque-curves 0 --table x.csv --cavitation reynolds

# --n: a whole number, 0 or 16..2^24; absurd sizes refused by name.
for v in 1 2 15 16777217 1099511627776 -5 3.5 "" 0x10 1e3 \
         99999999999999999999999; do
  bad "--n '$v'" --n --lambda 1 --n "$v"
done

# --tol in (0, 0.1], --torque finite.
for v in 0 -1 2 0.11 nan 1e-300; do
  bad "--tol '$v'" --tol --lambda 1 --tol "$v"
done
for v in nan inf 1e999 x; do
  bad "--torque '$v'" --torque --lambda 1 --torque "$v"
done
bad "--n with --tol (conflict)" --tol --lambda 1 --n 64 --tol 1e-3

# Words out of their sets.
bad "--substrate foo" --substrate --lambda 1 --substrate foo
bad "--substrate THICK" --substrate --lambda 1 --substrate THICK
bad "--format xml" --format --lambda 1 --format xml

# Options that do not exist or are not spelled out.
bad "unknown option --foo" "unrecognized option '--foo'" --lambda 1 --foo
bad "unknown short option -x" "unrecognized option '-x'" --lambda 1 -x
bad "abbreviation --lam" --lam --lam 1
bad "ambiguous --t" --t --lambda 1 --t 1
bad "--help=1" --help --help=1
bad "stray argument" "'0.5'" --lambda 1 0.5

# --profile paths that cannot be created, checked before the solve.
bad "--profile in a missing directory" --profile \
    --lambda 1 --profile "$work/nodir/out.csv"
bad "--profile under a regular file" --profile \
    --lambda 1 --profile "$regular/out.csv"
bad "--profile is a directory" --profile --lambda 1 --profile "$tmp"
bad "--profile empty" --profile --lambda 1 --profile ""
bad "--profile fine, --lambda bad: no file" --lambda \
    --profile "$work/out.csv" --lambda abc

# The man page lists every long option that --help prints.
help=$($EHL_SPECTRAL_WRAPPER "$prog" --help)
rc=$?
count=$((count + 1))
if [ "$rc" -eq 0 ]; then
  echo "ok $count - --help exits 0"
else
  echo "not ok $count - --help exits $rc"
fi
names=$(printf '%s\n' "$help" | grep -o -e '--[a-z][a-z-]*' | sort -u)
count=$((count + 1))
if [ -n "$names" ]; then
  echo "ok $count - --help lists options:" $names
else
  echo "not ok $count - --help lists no options"
fi
for name in $names; do
  count=$((count + 1))
  # troff writes a dash as \- ; accept either, and the whole name only
  # (--n must not be found inside --new).
  re=$(printf '%s' "$name" | sed 's/-/(\\\\-|-)/g')
  if [ -r "$man_page" ] &&
     grep -E -q -e "$re([^a-z-]|\$)" "$man_page"; then
    echo "ok $count - man page lists $name"
  else
    echo "not ok $count - man page $man_page does not list $name"
  fi
done

# The README names every long option that --help prints, and all three
# name every exit status (0, 2, 3, 4, 130).
readme=$srcdir_top/README.md
for name in $names; do
  grep -E -q -e "$name([^a-z-]|\$)" "$readme"
  ok $? "README lists $name"
done
for st in 0 2 3 4 130; do
  where=
  printf '%s\n' "$help" | grep -q -E "(^|[ ,;])$st " || where="$where --help"
  grep -q -E "^\.B $st\$" "$man_page" || where="$where man"
  grep -q -E "(^|[ ,;])$st " "$readme" || where="$where README"
  [ -z "$where" ]
  ok $? "exit status $st documented in --help, man page, README${where:+ (missing from:$where)}"
done

# Every key of a solve's JSON is named in the README (as `key`) and in
# the man page.
keys=$($EHL_SPECTRAL_WRAPPER "$prog" --lambda 1 --n 256 --format json 2>/dev/null |
       grep -o '"[A-Za-z_0-9]*":' | tr -d '":' | sort -u)
[ -n "$keys" ]
ok $? "a solve's JSON has keys: $(echo $keys)"
for k in $keys; do
  where=
  grep -q "\`$k\`" "$readme" || where="$where README"
  grep -q -E "(^|[^A-Za-z_])$k([^A-Za-z_]|\$)" "$man_page" || where="$where man"
  [ -z "$where" ]
  ok $? "JSON key $k documented in the README and the man page${where:+ (missing from:$where)}"
done

# Every file of the tree that the README links to exists (in the tarball
# too: make distcheck runs this from it).
for f in $(grep -o -E '\]\([^)#:]+\)' "$readme" | sed 's/^](//; s/)$//' |
           sort -u); do
  [ -e "$srcdir_top/$f" ]
  ok $? "the README's link $f exists"
done

# The man page formats without warnings.
count=$((count + 1))
if command -v groff >/dev/null 2>&1; then
  warnings=$(groff -man -Tutf8 -ww -z "$man_page" 2>&1)
  if [ -z "$warnings" ]; then
    echo "ok $count - groff -man -ww: no warnings"
  else
    echo "not ok $count - groff -man -ww warns"
    printf '%s\n' "$warnings" | sed 's/^/# /'
  fi
else
  echo "ok $count # SKIP groff not installed"
fi

echo "1..$count"
