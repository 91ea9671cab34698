#!/bin/sh
# cli-golden.sh -- ehl-spectral's JSON for a few commands against saved
# references (tests/golden/NAME.json, made with NAME.args by the build
# before the restructuring of issue 16): the same keys in the same order,
# the same strings, and every number within 1e-9 of its reference relative
# (plus 1e-12 absolute, for error bars of order 1e-10).  A restructuring
# must leave them bit for bit; the tolerance admits the last bits a change
# of BLAS kernel or of the continuation's path moves (the solutions are
# converged to 1e-10 in the residual, their numbers to about 1e-14), and
# nothing a change of the method or of a bar would.  Not compared: the
# version, the wall time and the work counts (iterations, continuation
# steps, convolutions: how the numbers were reached, not what they are).
#
# EHL_SPECTRAL          the program (default ./apps/ehl-spectral)

# shellcheck disable=SC2086  # $line is split on purpose

. "${top_srcdir:-$(dirname "$0")/..}/tests/cli-lib.sh"
cli_setup cli-golden
golden=${top_srcdir:-$(dirname "$0")/..}/tests/golden

# tokens FILE: one token per line, numbers marked N, the rest as they are;
# the values of wall_s and version dropped
tokens() {
  sed -E -e 's/"(wall_s|newton_iterations|krylov_iterations|continuation_steps|convolutions|total_convolutions|brent_iterations)": *[-0-9.eE+]*/"\1": X/g' \
      -e 's/"version": *"[^"]*"/"version": X/' "$1" |
    awk '{
      s = $0
      while (length(s) > 0) {
        if (match(s, /^-?[0-9]+(\.[0-9]+)?([eE][-+]?[0-9]+)?/)) {
          print "N " substr(s, 1, RLENGTH); s = substr(s, RLENGTH + 1)
        } else if (match(s, /^"[^"]*"/)) {
          print "S " substr(s, 1, RLENGTH); s = substr(s, RLENGTH + 1)
        } else if (match(s, /^[ \t]+/)) {
          s = substr(s, RLENGTH + 1)
        } else {
          print "P " substr(s, 1, 1); s = substr(s, 2)
        }
      }
    }'
}

for args in "$golden"/*.args; do
  name=$(basename "$args" .args)
  line=$(cat "$args")
  (cd "$tmp" && "$prog" $line -f json) >"$tmp/$name.json" 2>"$tmp/$name.err"
  rc=$?
  tokens "$golden/$name.json" >"$tmp/$name.ref"
  tokens "$tmp/$name.json" >"$tmp/$name.new"
  verdict=$(paste -d '\t' "$tmp/$name.ref" "$tmp/$name.new" | awk -F '\t' '
    function abs(v) { return v < 0 ? -v : v }
    {
      split($1, a, " "); split($2, b, " ")
      if (a[1] != b[1] || (a[1] != "N" && $1 != $2)) {
        print "token " NR ": " $1 " against " $2; bad = 1; exit
      }
      if (a[1] == "N") {
        d = abs(a[2] - b[2]); lim = 1e-9 * abs(a[2]) + 1e-12
        if (d > lim) { print "number " NR ": " b[2] " against " a[2]; bad = 1; exit }
        if (d > worst) worst = d
      }
      n++
    }
    END {
      if (!bad) printf "ok %d tokens, largest difference %.1e", n, worst
    }')
  lines_ref=$(wc -l <"$tmp/$name.ref")
  lines_new=$(wc -l <"$tmp/$name.new")
  case $verdict in
    ok*) [ "$rc" -eq 0 ] && [ "$lines_ref" -eq "$lines_new" ]; s=$? ;;
    *) s=1 ;;
  esac
  ok $s "$name ($line): exit $rc, the saved reference's keys and strings, numbers within 1e-9 relative + 1e-12 (${verdict#ok }; $lines_new of $lines_ref tokens)"
done
echo "1..$count"
