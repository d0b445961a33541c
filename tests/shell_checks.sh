# What the shell tests share (sourced, not run): a scratch folder removed on exit, and
# fail, which prints one FAIL line and counts it. A test ends with
# `exit $((failures > 0))`.
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}
