#!/usr/bin/env bash
# Installs DDS Security identities made by deploy/security/make-identities.sh
# for the systemd units (deploy/README.md#systemd), so that each service's
# user can read its own key and nobody else can:
#
#   deploy/systemd/install-identities.sh SRC_DIR ROLE... [--dest DIR]
#
#   DIR (default /etc/gaitdds/identities)   root:gaitdds 0750
#   DIR/{identity_ca,permissions_ca}.pem, DIR/governance.p7s   root:gaitdds 0640
#   DIR/ROLE/ (identity.pem, identity.key, permissions.p7s)     gaitdds-ROLE 0700 / 0600
#
# Only the named roles are copied (e.g. sensor_bridge on the bridge computer),
# and never the CA keys. The users come from gaitdds.sysusers.
set -euo pipefail
die() {
  echo "install-identities: $*" >&2
  exit 2
}
[[ $# -ge 2 ]] || die "usage: install-identities.sh SRC_DIR ROLE... [--dest DIR]"
src=$1
shift
dest=/etc/gaitdds/identities
roles=()
while [[ $# -gt 0 ]]; do
  case $1 in
    --dest) dest=${2:?--dest needs a folder}; shift 2 ;;
    sensor_bridge | estimator | classifier | recorder | live_view) roles+=("$1"); shift ;;
    *) die "'$1' is not a service role (sensor_bridge, estimator, classifier, recorder, live_view)" ;;
  esac
done
getent group gaitdds > /dev/null || die "no group gaitdds: run systemd-sysusers deploy/systemd/gaitdds.sysusers first"
for file in identity_ca.pem permissions_ca.pem governance.p7s; do
  [[ -f $src/$file ]] || die "$src/$file: not found (make it with deploy/security/make-identities.sh)"
done
install -d -m 750 -o root -g gaitdds "$dest"
install -m 640 -o root -g gaitdds "$src/identity_ca.pem" "$src/permissions_ca.pem" "$src/governance.p7s" "$dest/"
for role in "${roles[@]}"; do
  user=gaitdds-$role
  getent passwd "$user" > /dev/null || die "no user $user: run systemd-sysusers deploy/systemd/gaitdds.sysusers first"
  for file in identity.pem identity.key permissions.p7s; do
    [[ -f $src/$role/$file ]] || die "$src/$role/$file: not found"
  done
  install -d -m 700 -o "$user" -g gaitdds "$dest/$role"
  install -m 600 -o "$user" -g gaitdds "$src/$role/identity.pem" "$src/$role/identity.key" \
    "$src/$role/permissions.p7s" "$dest/$role/"
  echo "install-identities: $dest/$role for $user"
done
