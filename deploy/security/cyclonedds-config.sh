#!/usr/bin/env bash
# Prints the Eclipse Cyclone DDS configuration that lets a Cyclone DDS
# application join a secured gaitdds domain with one of the identities of
# make-identities.sh (usually the read-only listener), for CYCLONEDDS_URI:
#
#   deploy/security/cyclonedds-config.sh DIR [--role ROLE] [--interface NAME]
#                                            [--plugin-dir DIR] > cyclonedds.xml
#   CYCLONEDDS_URI=file://$PWD/cyclonedds.xml my_cyclone_app
#
#   --role ROLE        identity to use (default listener)
#   --interface NAME   network interface Cyclone uses (default: its own choice)
#   --plugin-dir DIR   folder of libdds_security_{auth,ac,crypto}.so (default:
#                      searched in Debian's libddsc0debian folder and the
#                      library folders)
# docs/security.md, "Letting another application read".
set -euo pipefail

usage() { sed -n '2,15p' "$0" | sed 's/^# \{0,1\}//'; }
die() {
  echo "cyclonedds-config.sh: $*" >&2
  exit 2
}

[[ ${1:-} == --help || ${1:-} == -h ]] && { usage; exit 0; }
[[ $# -ge 1 ]] || { usage >&2; exit 2; }
dir=$(cd "$1" 2> /dev/null && pwd) || die "$1: no such folder (make it with make-identities.sh)"
shift
role=listener
interface=
plugin_dir=
while [[ $# -gt 0 ]]; do
  case $1 in
    --role) role=${2:?--role needs a role}; shift 2 ;;
    --interface) interface=${2:?--interface needs a name}; shift 2 ;;
    --plugin-dir) plugin_dir=${2:?--plugin-dir needs a folder}; shift 2 ;;
    --help | -h) usage; exit 0 ;;
    *) die "unknown option $1 (see --help)" ;;
  esac
done

for file in identity_ca.pem permissions_ca.pem governance.p7s "$role/identity.pem" "$role/identity.key" \
  "$role/permissions.p7s"; do
  [[ -r $dir/$file ]] || die "$dir/$file: missing or unreadable (role '$role' of make-identities.sh)"
done

if [[ -z $plugin_dir ]]; then
  multiarch=$(gcc -print-multiarch 2> /dev/null || echo x86_64-linux-gnu)
  for candidate in "/usr/lib/$multiarch/libddsc0debian" "/usr/lib/$multiarch" /usr/lib /usr/local/lib; do
    if [[ -e $candidate/libdds_security_auth.so ]]; then
      plugin_dir=$candidate
      break
    fi
  done
  [[ -n $plugin_dir ]] || die "libdds_security_auth.so not found: install libddsc0debian or pass --plugin-dir"
fi
for plugin in auth ac crypto; do
  [[ -e $plugin_dir/libdds_security_$plugin.so ]] || die "$plugin_dir/libdds_security_$plugin.so: missing"
done

general=
[[ -z $interface ]] || general="<General><Interfaces><NetworkInterface name=\"$interface\"/></Interfaces></General>"
cat << EOF
<?xml version="1.0" encoding="UTF-8"?>
<!-- gaitdds identity '$role' of $dir for Cyclone DDS (deploy/security/cyclonedds-config.sh) -->
<CycloneDDS>
  <Domain id="any">
    $general
    <Security>
      <Authentication>
        <Library path="$plugin_dir/libdds_security_auth.so" initFunction="init_authentication"
                 finalizeFunction="finalize_authentication"/>
        <IdentityCA>file:$dir/identity_ca.pem</IdentityCA>
        <IdentityCertificate>file:$dir/$role/identity.pem</IdentityCertificate>
        <PrivateKey>file:$dir/$role/identity.key</PrivateKey>
      </Authentication>
      <AccessControl>
        <Library path="$plugin_dir/libdds_security_ac.so" initFunction="init_access_control"
                 finalizeFunction="finalize_access_control"/>
        <PermissionsCA>file:$dir/permissions_ca.pem</PermissionsCA>
        <Governance>file:$dir/governance.p7s</Governance>
        <Permissions>file:$dir/$role/permissions.p7s</Permissions>
      </AccessControl>
      <Cryptographic>
        <Library path="$plugin_dir/libdds_security_crypto.so" initFunction="init_crypto"
                 finalizeFunction="finalize_crypto"/>
      </Cryptographic>
    </Security>
  </Domain>
</CycloneDDS>
EOF
