# Sourced by test scripts: the two ways a test may decline to run.
#
#   skip_without_data MESSAGE   the real recordings of ../shared/data are not
#                               there (a user's fresh machine): skip (77).
#   skip_without_tool MESSAGE   a tool, package or privilege the test needs is
#                               missing. On a developer's machine that skips
#                               (77); under CI=true it fails the run (1),
#                               because the install script must provide it.
#
# Both print "SKIP: MESSAGE", which the suite's summary of skipped tests shows.

skip_without_data() {
  echo "SKIP: $*"
  exit 77
}

skip_without_tool() {
  if [[ ${CI:-} == true ]]; then
    echo "FAIL: $* — CI must have every tool a test needs (scripts/install-deps.sh installs them)"
    exit 1
  fi
  echo "SKIP: $*"
  exit 77
}
