#!/usr/bin/env bash
# Makes the DDS Security files of one gaitdds deployment (docs/security.md):
#
#   deploy/security/make-identities.sh OUT_DIR [options]
#
# OUT_DIR gets
#   identity_ca.pem, identity_ca.key         the CA that signs the services' identities
#   permissions_ca.pem, permissions_ca.key   the CA that signs governance and permissions
#   governance.p7s                           governance.xml, signed (the same on every host)
#   ROLE/identity.pem, ROLE/identity.key     one ECDSA P-256 identity per role
#   ROLE/permissions.p7s                     what ROLE may publish and subscribe, signed
# for the roles sensor_bridge, estimator, classifier, recorder, live_view and
# listener (read-only, for other applications). The *_ca.key files are the deployment's
# secrets: keep them off the devices (docs/security.md, "A real deployment").
#
# Existing keys and certificates are kept: re-running it only adds what is
# missing (e.g. a new role), unless --force is given. Keys are written with
# mode 0600; OUT_DIR must not be readable by others.
#
# Options:
#   --days N           validity of new certificates and permissions (default 365)
#   --roles "A B ..."  the roles to make (default: all six)
#   --protection KIND  governance protection (docs/security.md measures them):
#                      'payload-origin' (default: discovery, liveliness and
#                      every topic's data encrypted, every submessage
#                      signed with one MAC per reader, so that no reader can
#                      sign as the writer), 'payload-sign' (one MAC for all
#                      readers), 'payload' (submessages encrypted too) or
#                      'rtps' (also every whole RTPS message encrypted)
#   --force            make new CAs, keys and certificates, replacing the old ones
#   --expired          (tests only) certificates that expired yesterday
set -euo pipefail
SECURITY_DIR=$(cd "$(dirname "$0")" && pwd)

usage() {
  sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//' >&2
  exit 2
}
die() {
  echo "make-identities: $*" >&2
  exit 2
}

[[ $# -ge 1 && $1 != -* ]] || usage
out=$1
shift
days=365
roles=(sensor_bridge estimator classifier recorder live_view listener)
protection=payload-origin
force=false
expired=false
while [[ $# -gt 0 ]]; do
  case $1 in
    --days) days=${2:?--days needs a number}; shift 2 ;;
    --roles) read -ra roles <<< "${2:?--roles needs a list}"; shift 2 ;;
    --protection) protection=${2:?--protection needs a kind (see --help)}; shift 2 ;;
    --force) force=true; shift ;;
    --expired) expired=true; shift ;;
    -h | --help) usage ;;
    *) die "unknown option '$1' (--help lists them)" ;;
  esac
done
[[ $days =~ ^[0-9]+$ && $days -ge 1 ]] || die "--days must be a whole number of days >= 1, got '$days'"
for role in "${roles[@]}"; do
  [[ -f $SECURITY_DIR/permissions/$role.xml ]] || die "--roles: no permissions template for '$role' in $SECURITY_DIR/permissions"
done
metadata_kind=ENCRYPT
case $protection in
  payload) rtps_kind=NONE ;;
  payload-sign) rtps_kind=NONE metadata_kind=SIGN ;;
  payload-origin) rtps_kind=NONE metadata_kind=SIGN_WITH_ORIGIN_AUTHENTICATION ;;
  rtps) rtps_kind=ENCRYPT ;;
  *) die "--protection must be payload-sign, payload-origin, payload or rtps, got '$protection'" ;;
esac
command -v openssl > /dev/null || die "openssl not found (apt-get install openssl)"

umask 077
mkdir -p "$out"
out=$(cd "$out" && pwd)
if [[ $(stat -c %A "$out") =~ ^d......r ]]; then  # "drwxr-xr-x": others may read
  die "$out is readable by every user of this computer: chmod o-rwx it first (the keys would be too)"
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Identity certificates are issued with `openssl ca`, which also takes
# explicit dates (for the expired certificates of the refusal tests).
cat > "$work/ca.cnf" <<EOF
[ ca ]
default_ca = identity_ca
[ identity_ca ]
database = $work/index.txt
new_certs_dir = $work
serial = $work/serial
default_md = sha256
policy = any_name
unique_subject = no
x509_extensions = identity
[ any_name ]
organizationName = optional
commonName = supplied
[ identity ]
basicConstraints = CA:false
keyUsage = critical,digitalSignature,keyAgreement
EOF
: > "$work/index.txt"
openssl rand -hex 16 > "$work/serial"
validity_args() {
  if $expired; then
    echo "-startdate $(date -u -d '3 days ago' +%Y%m%d%H%M%SZ) -enddate $(date -u -d '1 day ago' +%Y%m%d%H%M%SZ)"
  else
    echo "-days $days"
  fi
}

new_key() {  # FILE
  openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out "$1" 2> /dev/null
  chmod 600 "$1"
}

# digitalSignature: the permissions CA signs the governance and permissions
# documents itself, and S/MIME verification requires it of the signer.
make_ca() {  # NAME SUBJECT
  local name=$1 subject=$2
  if [[ -f $out/$name.pem && -f $out/$name.key ]] && ! $force; then
    return
  fi
  new_key "$out/$name.key"
  openssl req -x509 -new -key "$out/$name.key" -sha256 -days "$((days * 2))" -subj "$subject" \
    -addext "basicConstraints=critical,CA:true" -addext "keyUsage=critical,keyCertSign,cRLSign,digitalSignature" \
    -out "$out/$name.pem"
  echo "make-identities: $out/$name.pem ($subject)"
}

sign_document() {  # XML OUT.p7s
  openssl smime -sign -in "$1" -text -out "$2" -signer "$out/permissions_ca.pem" -inkey "$out/permissions_ca.key"
}

subject_of() {  # ROLE → the identity's subject, as the permissions name it (RFC 2253 order)
  echo "CN=gaitdds $1,O=gaitdds"
}

make_identity() {  # ROLE
  local role=$1 dir=$out/$1
  mkdir -p "$dir"
  if [[ ! -f $dir/identity.pem || ! -f $dir/identity.key ]] || $force; then
    new_key "$dir/identity.key"
    openssl req -new -key "$dir/identity.key" -subj "/O=gaitdds/CN=gaitdds $role" -out "$work/$role.csr"
    # shellcheck disable=SC2046  # validity_args are two or four words
    openssl ca -batch -notext -config "$work/ca.cnf" -cert "$out/identity_ca.pem" -keyfile "$out/identity_ca.key" \
      -in "$work/$role.csr" $(validity_args) -out "$dir/identity.pem" 2> "$work/ca.log" ||
      die "openssl ca could not issue the $role certificate: $(tail -n 1 "$work/ca.log")"
    echo "make-identities: $dir/identity.pem (valid until $(openssl x509 -in "$dir/identity.pem" -noout -enddate | cut -d= -f2))"
  fi
  if [[ ! -f $dir/permissions.p7s ]] || $force; then
    local not_before not_after
    if $expired; then
      not_before=$(date -u -d '3 days ago' +%FT%T)
      not_after=$(date -u -d '1 day ago' +%FT%T)
    else
      not_before=$(date -u +%FT%T)
      not_after=$(date -u -d "$days days" +%FT%T)
    fi
    sed -e "s|@SUBJECT@|$(subject_of "$role")|" -e "s|@NOT_BEFORE@|$not_before|" -e "s|@NOT_AFTER@|$not_after|" \
      "$SECURITY_DIR/permissions/$role.xml" > "$dir/permissions.xml"
    sign_document "$dir/permissions.xml" "$dir/permissions.p7s"
  fi
}

make_ca identity_ca "/O=gaitdds/CN=gaitdds identity CA"
make_ca permissions_ca "/O=gaitdds/CN=gaitdds permissions CA"
if [[ ! -f $out/governance.p7s ]] || $force; then
  sed -e "s|@RTPS_PROTECTION@|$rtps_kind|" -e "s|@METADATA_PROTECTION@|$metadata_kind|" -e "s|@DATA_PROTECTION@|ENCRYPT|" \
    "$SECURITY_DIR/governance.xml" > "$out/governance.xml"
  sign_document "$out/governance.xml" "$out/governance.p7s"
  echo "make-identities: $out/governance.p7s ($protection protection)"
fi
for role in "${roles[@]}"; do
  make_identity "$role"
done
