#!/bin/sh
# cli-repro.sh -- the same ehl-spectral command run twice gives bit-identical
# output (issue 7: no uninitialized reads, FFTW plans chosen
# deterministically by default): stdout byte for byte except the wall-time
# line (text) or the "wall_s" key (JSON), the same exit status, the same
# stderr, and the same --profile file bytes.  A failing solve (exit 3) must
# be reproducible too.  TAP output; each solve is small (a fraction of a
# second).
#
# EHL_SPECTRAL          the program (default ./apps/ehl-spectral)
# EHL_SPECTRAL_WRAPPER  optional command prefix, split on blanks (valgrind)

# shellcheck disable=SC2086  # the wrapper and $args are split on purpose

. "${top_srcdir:-$(dirname "$0")/..}/tests/cli-lib.sh"
cli_setup cli-repro


# run TAG ARG...: stdout in $tmp/TAG.out, stderr in .err, status in .rc.
run() {
  tag=$1
  shift
  (cd "$tmp" && exec $EHL_SPECTRAL_WRAPPER "$prog" "$@") \
    >"$tmp/$tag.out" 2>"$tmp/$tag.err"
  echo $? >"$tmp/$tag.rc"
}

# Drop the wall time: the text line "  wall time [s]  0.123" and the JSON
# line '  "wall_s": 0.123' (the only key on its line; it is the last key,
# so the line before it keeps its comma either way).
strip_wall() {
  sed -e '/^  wall time \[s\] /d' -e '/^  "wall_s": /d' "$1"
}

# same DESCRIPTION WANT_RC ARG...: run twice, compare.
same() {
  desc=$1 want=$2
  shift 2
  run a "$@"
  run b "$@"
  rc_a=$(cat "$tmp/a.rc") rc_b=$(cat "$tmp/b.rc")
  ok $([ "$rc_a" = "$want" ] && [ "$rc_b" = "$want" ]; echo $?) \
    "$desc: exit status $want both times (got $rc_a, $rc_b)"
  strip_wall "$tmp/a.out" >"$tmp/a.cmp"
  strip_wall "$tmp/b.out" >"$tmp/b.cmp"
  lines=$(awk 'END { print NR }' "$tmp/a.cmp")
  cmp -s "$tmp/a.cmp" "$tmp/b.cmp"
  st=$?
  ok $st "$desc: stdout identical byte for byte but the wall time ($lines lines compared)"
  if [ $st -ne 0 ]; then
    diff "$tmp/a.cmp" "$tmp/b.cmp" | head -n 10 | sed 's/^/# /'
  fi
  # the wall-time line must exist (else strip_wall compared too little)
  walls=$(($(wc -l <"$tmp/a.out") - lines))
  ok $([ "$walls" -eq 1 ]; echo $?) "$desc: exactly one wall-time line left out (got $walls)"
  cmp -s "$tmp/a.err" "$tmp/b.err"
  ok $? "$desc: stderr identical"
}

same "text, thick Lambda=0.5 n=2048" 0 --lambda 0.5 --n 2048
same "json, thick Lambda=0.5 n=2048" 0 --lambda 0.5 --n 2048 --format json
same "json, thick Lambda=0.3 T=-0.1 n=4096" 0 --lambda 0.3 --torque -0.1 --n 4096 --format json
same "json, thick Lambda=0.05 n=2048" 0 --lambda 0.05 --n 2048 --format json
same "text, thin Lambda=2 n=1024" 0 --lambda 2 --substrate thin --n 1024
same "json, thin Lambda=2 n=1024" 0 --lambda 2 --substrate thin --n 1024 --format json
same "json, automatic grid Lambda=0.5 tol=1e-4" 0 --lambda 0.5 --tol 1e-4 --format json
# a failure (the clustered grid of n = 512 on the default domain cannot
# resolve the boundary layers of Lambda = 1e-7; the graded one can): exit 3,
# reproducibly
same "json, failing solve Lambda=1e-7 n=512" 3 --lambda 1e-7 --n 512 --grid clustered --format json
same "text, failing solve Lambda=1e-7 n=512" 3 --lambda 1e-7 --n 512 --grid clustered
same "json, graded Lambda=1e-7 n=512" 0 --lambda 1e-7 --n 512 --format json

# --profile: the same file, byte for byte
for args in "--lambda 0.5 --n 2048" "--lambda 2 --substrate thin --n 1024"; do
  rm -f "$tmp/p1.csv" "$tmp/p2.csv"
  run p1 $args --profile p1.csv
  run p2 $args --profile p2.csv
  rc1=$(cat "$tmp/p1.rc") rc2=$(cat "$tmp/p2.rc")
  if [ "$rc1" = 0 ] && [ "$rc2" = 0 ] && [ -s "$tmp/p1.csv" ]; then
    cmp -s "$tmp/p1.csv" "$tmp/p2.csv"
    ok $? "--profile with $args: the two CSV files are identical ($(wc -l <"$tmp/p1.csv") lines)"
  else
    ok 1 "--profile with $args: both runs succeed and write a file (exit $rc1, $rc2)"
  fi
done

echo "1..$count"
