# cli-lib.sh -- shared setup of the tests/cli-*.sh scripts (sourced).
#
#   . "${top_srcdir:-$(dirname "$0")/..}/tests/cli-lib.sh"
#   cli_setup NAME      $prog: the program, absolute; $tmp: a scratch
#                       directory NAME.XXXXXX in the build directory,
#                       removed on exit (distcheck: never in the source)
#   ok STATUS TEXT      one TAP line; STATUS 0 passes
#
# EHL_SPECTRAL          the program (default ./apps/ehl-spectral)

cli_setup() {
  prog=${EHL_SPECTRAL:-./apps/ehl-spectral}
  case $prog in
    */*) case $prog in /*) ;; *) prog=$(pwd)/$prog ;; esac ;;
  esac
  if ! command -v "$prog" >/dev/null 2>&1; then
    echo "Bail out! $prog is not an executable program"
    exit 1
  fi
  tmp=$(mktemp -d "$(pwd)/$1.XXXXXX") || {
    echo "Bail out! cannot create a scratch directory"; exit 1; }
  trap 'rm -rf "$tmp"' EXIT
  count=0
}

ok() {
  count=$((count + 1))
  if [ "$1" -eq 0 ]; then
    echo "ok $count - $2"
  else
    echo "not ok $count - $2"
  fi
}
