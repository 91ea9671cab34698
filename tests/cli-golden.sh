#!/bin/sh
# cli-golden.sh -- ehl-spectral's JSON for a few commands against saved
# references (tests/golden/NAME.json, made with NAME.args by the build
# before the restructuring of issue 16): every key of the reference (keys
# added since are allowed: the output contract adds, never renames), the
# same strings, and every number within 1e-9 of its reference relative
# (plus 1e-12 absolute, for error bars of order 1e-10).  A restructuring
# must leave them bit for bit; the tolerance admits the last bits a change
# of BLAS kernel or of the continuation's path moves (the solutions are
# converged to 1e-10 in the residual, their numbers to about 1e-14), and
# nothing a change of the method or of a bar would.  Not compared: the
# version, the wall time and the work counts (iterations, continuation
# steps, convolutions: how the numbers were reached, not what they are).
# The residuals of the converged state (residual, load_error, flux_error:
# 1e-10 and below, set by the Newton path's last step, not by the
# solution) are bounded instead: at most 10 times the reference's (plus
# 1e-12), so that a worse convergence still fails.
# The error fields (error_estimate, error_budget) were taken again from the
# build that added the rounding floors of positions and moments and the
# graded grid's reading of steady Richardson ratios and the cap 2 of the
# extrema and places (bars changed by
# design); every value is still the reference build's.
#
# EHL_SPECTRAL          the program (default ./apps/ehl-spectral)

# shellcheck disable=SC2086  # $line is split on purpose

. "${top_srcdir:-$(dirname "$0")/..}/tests/cli-lib.sh"
cli_setup cli-golden
golden=${top_srcdir:-$(dirname "$0")/..}/tests/golden

# flat FILE: the JSON as "path<TAB>value" lines, one per leaf (strings
# with their quotes; array members by index)
flat() {
  awk '
    function emit(v) { print path() "\t" v }
    function path(   i, s) { s = ""; for (i = 1; i <= depth; i++) s = s "/" key[i]; return s }
    { buf = buf $0 "\n" }
    END {
      s = buf; depth = 0
      while (length(s) > 0) {
        if (match(s, /^[ \t\r\n]+/)) { s = substr(s, RLENGTH + 1); continue }
        c = substr(s, 1, 1)
        if (c == "{" || c == "[") {
          depth++; arr[depth] = (c == "["); idx[depth] = 0
          key[depth] = arr[depth] ? 0 : ""; expect_key[depth] = !arr[depth]
          s = substr(s, 2); continue
        }
        if (c == "}" || c == "]") { depth--; s = substr(s, 2); continue }
        if (c == ",") {
          if (arr[depth]) { idx[depth]++; key[depth] = idx[depth] } else expect_key[depth] = 1
          s = substr(s, 2); continue
        }
        if (c == ":") { s = substr(s, 2); continue }
        if (match(s, /^"([^"\\]|\\.)*"/)) {
          tok = substr(s, 1, RLENGTH); s = substr(s, RLENGTH + 1)
          if (!arr[depth] && expect_key[depth]) { key[depth] = tok; expect_key[depth] = 0 }
          else emit(tok)
          continue
        }
        if (match(s, /^[-+0-9.eE]+|^true|^false|^null/)) {
          emit(substr(s, 1, RLENGTH)); s = substr(s, RLENGTH + 1); continue
        }
        print "BAD\t" substr(s, 1, 20); exit 1
      }
    }
  ' "$1"
}

for args in "$golden"/*.args; do
  name=$(basename "$args" .args)
  line=$(cat "$args")
  (cd "$tmp" && "$prog" $line -f json) >"$tmp/$name.json" 2>"$tmp/$name.err"
  rc=$?
  flat "$golden/$name.json" >"$tmp/$name.ref"
  flat "$tmp/$name.json" >"$tmp/$name.new"
  # every leaf of the reference, in the new output: a key the program added
  # since is no change (the output contract adds keys, never renames)
  verdict=$(awk -F '\t' '
    function abs(v) { return v < 0 ? -v : v }
    NR == FNR { got[$1] = $2; next }
    $1 ~ /"(version|wall_s|newton_iterations|krylov_iterations|continuation_steps|convolutions|total_convolutions|brent_iterations)"$/ { next }
    $1 ~ /"(residual|load_error|flux_error)"$/ && $2 ~ /^[-+0-9.eE]+$/ {
      n++
      if (!($1 in got)) { print "missing " $1; bad = 1; exit }
      if (!(got[$1] ~ /^[-+0-9.eE]+$/) || abs(got[$1]) > 10 * abs($2) + 1e-12) {
        print $1 ": " got[$1] " against at most 10 x " $2; bad = 1; exit
      }
      next
    }
    {
      n++
      if (!($1 in got)) { print "missing " $1; bad = 1; exit }
      a = $2; b = got[$1]
      if (a ~ /^[-+0-9.eE]+$/ && b ~ /^[-+0-9.eE]+$/) {
        d = abs(a - b); lim = 1e-9 * abs(a) + 1e-12
        if (d > lim) { print $1 ": " b " against " a; bad = 1; exit }
        if (d > worst) worst = d
      } else if (a != b) { print $1 ": " b " against " a; bad = 1; exit }
    }
    END { if (!bad) printf "ok %d values, largest difference %.1e", n, worst }
  ' "$tmp/$name.new" "$tmp/$name.ref")
  case $verdict in
    ok*) [ "$rc" -eq 0 ]; s=$? ;;
    *) s=1 ;;
  esac
  ok $s "$name ($line): exit $rc, every value of the saved reference, numbers within 1e-9 relative + 1e-12, residuals within 10x (${verdict#ok })"
done
echo "1..$count"
