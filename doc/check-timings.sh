#!/bin/sh
# doc/check-timings.sh -- the wall times that README.md quotes, measured
# again (make bench runs it; never a test: machines differ).
#
#   doc/check-timings.sh PROGRAM README
#
# Each row: the README's phrase (it must still be there: the table follows
# the text), the quoted seconds, the command, and the node count the
# phrase quotes (or nothing).  Prints the measured time beside the quoted
# one and flags a drift beyond 2x either way, and a node count that
# changed; exits 1 if a phrase is gone from the README (the quote changed:
# update the table) or a node count differs.

prog=$1
readme=$2
[ -x "$prog" ] && [ -r "$readme" ] || { echo "usage: $0 PROGRAM README"; exit 2; }
tmp=$(mktemp -d) || exit 2
trap 'rm -rf "$tmp"' EXIT
status=0
printf '%-58s %8s %9s  %s\n' "README quote" "quoted" "measured" "drift"
while IFS='|' read -r phrase quoted args nodes; do
  [ -z "$phrase" ] && continue
  if ! tr '\n' ' ' <"$readme" | tr -s ' ' | grep -q -F -- "$phrase"; then
    printf '%-58s %8s %9s  %s\n' "$phrase" "$quoted" "-" "GONE from the README"
    status=1
    continue
  fi
  start=$(date +%s.%N)
  # shellcheck disable=SC2086 # args is a word list on purpose
  (cd "$tmp" && "$prog" $args >/dev/null 2>&1)
  end=$(date +%s.%N)
  awk -v p="$phrase" -v q="$quoted" -v s="$start" -v e="$end" 'BEGIN {
    m = e - s; r = m / q
    printf "%-58.58s %7.2fs %8.2fs  %s\n", p, q, m,
      (r > 2 || r < 0.5) ? sprintf("DRIFT %.1fx", r) : sprintf("%.2fx", r) }'
  if [ -n "$nodes" ]; then
    # shellcheck disable=SC2086
    got=$(cd "$tmp" && "$prog" $args --format json 2>/dev/null |
          sed -n 's/.*"nodes": *\([0-9]*\).*/\1/p' | head -1)
    if [ "$got" = "$nodes" ]; then
      echo "    nodes: $got, as quoted"
    else
      echo "    nodes: $got, the README says $nodes: CHANGED"
      status=1
    fi
  fi
done <<'TABLE'
16 Lambda from 1e-2 to 10 take about 1 s on this 2-core machine with `--threads 2`|1|--sweep 1e-2:10:16 --output s.csv --threads 2
1.5 s with 1|1.5|--sweep 1e-2:10:16 --output t.csv --threads 1
`--lambda 1e-6 --grid clustered` takes about 2.5 s|2.5|--lambda 1e-6 --grid clustered
meets it in about 0.2 s|0.2|--lambda 1e-6
(11 points, about 2 s)|2|--boundary-layer --lambda-range 1e-12:1e-2:11
solves on 1037 nodes in about 0.4 s|0.4|--lambda 1e-6 --n 131072 --grid clustered|1037
on 1045 nodes in about 2 s|2|--lambda 1e-8 --n 524288 --grid clustered|1045
TABLE
exit $status
