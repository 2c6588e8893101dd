#!/usr/bin/env bash
# Issues a rig's DDS Security credentials (OMG DDS Security 1.1, Cyclone's
# builtin plugins): a CA, a certificate and key per role, the governance
# (no unauthenticated participant; discovery, liveliness and every topic's
# data encrypted; read and write access controlled) and per-role
# permissions, both signed by the CA, and per role a Cyclone configuration
# (the loopback one plus its Security element).
#   launch/credentials.sh --out DIR [--roles "dynamics sensor ..."] [--metadata none|sign|encrypt]
#                         [--data encrypt|sign]
# --metadata: the protection of the topics' submessages (headers, sequence
# numbers, heartbeats) besides their encrypted data. none (the default):
# every payload is still encrypted and authenticated (AES-GCM), and a
# replayed payload is inert (each sample names its campaign, episode and
# step); encrypt costs about a sixth of the secured lockstep rate more and
# guards the headers too (docs/results/dds-security-cost.md).
# --data: the topics' payloads encrypted and authenticated (encrypt, the
# default: AES-GCM) or authenticated only (sign: AES-GMAC, readable by
# whoever sees the packets; a participant without credentials still
# matches nothing and is sent nothing).
# Then launch with HYDESTOC_CREDENTIALS=DIR (launch/common.sh gives each
# process its role's configuration). A new member: rerun with --out of a new
# folder, or add its role to --roles; every role of a rig must come from one
# CA, i.e. one run of this script.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
usage_on_help "$@"
out=""
all_roles="dynamics sensor wind arbiter $(guidance_sources) clock ctl recorder replay"
roles="$all_roles"
metadata=NONE
data=ENCRYPT
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out="$2"; shift 2 ;;
    --roles) roles="$2"; shift 2 ;;
    --metadata)
      case "${2:-}" in
        none | sign | encrypt) metadata="${2^^}" ;;
        *) die "--metadata: expected none, sign or encrypt, got '${2:-}'" ;;
      esac
      shift 2 ;;
    --data)
      case "${2:-}" in
        sign | encrypt) data="${2^^}" ;;
        *) die "--data: expected encrypt or sign, got '${2:-}'" ;;
      esac
      shift 2 ;;
    *) die "unknown argument '$1' (expected --out DIR [--roles LIST] [--metadata none|sign|encrypt] [--data encrypt|sign])" ;;
  esac
done
need_new_out "$out"
command -v openssl > /dev/null || die "openssl is missing (apt-get install openssl)"
plugins=/usr/lib/x86_64-linux-gnu/libddsc0debian
for p in auth ac crypto; do
  [ -f "$plugins/libdds_security_$p.so" ] || die "no $plugins/libdds_security_$p.so (Debian's libddsc0debian)"
done

# What each role may write; every role reads every topic (a member reads
# what its stage needs; the recorder reads all). Members announce themselves
# (hello), report their steps (step_done) and their own execution times
# (execution_times, for a paced clock's account).
member="hydestoc_hello hydestoc_step_done hydestoc_execution_times"
publishes() {
  case "$1" in
    dynamics) echo "$member hydestoc_vehicle_state hydestoc_episode_result" ;;
    sensor) echo "$member hydestoc_measurement" ;;
    wind) echo "$member hydestoc_wind_force" ;;
    arbiter) echo "$member hydestoc_actuator_command" ;;
    clock) echo "hydestoc_roster hydestoc_episode_start hydestoc_tick hydestoc_control_ack" ;;
    ctl) echo "hydestoc_control" ;;
    recorder) echo "" ;;
    replay) echo "$member hydestoc_vehicle_state hydestoc_measurement hydestoc_wind_force hydestoc_guidance_command hydestoc_actuator_command" ;;
    *) is_guidance_source "$1" || die "--roles: unknown role '$1' ($all_roles)"
      echo "$member hydestoc_guidance_command" ;;
  esac
}
for r in $roles; do publishes "$r" > /dev/null; done

work="$out.tmp-$$"
trap 'rm -rf "$work"' EXIT
mkdir -p "$work"
quiet() { "$@" > /dev/null 2>> "$work/openssl.log" || { cat "$work/openssl.log" >&2; die "failed: $*"; }; }
key() { quiet openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:prime256v1 -out "$1"; }

key "$work/ca_key.pem"
quiet openssl req -x509 -new -key "$work/ca_key.pem" -out "$work/ca_cert.pem" -days 3650 \
  -subj "/O=hydestoc/CN=hydestoc rig CA"
sign() { quiet openssl smime -sign -in "$1" -text -out "$2" -signer "$work/ca_cert.pem" -inkey "$work/ca_key.pem"; }

cat > "$work/governance.xml" <<XML
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>230</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>$metadata</metadata_protection_kind>
          <data_protection_kind>$data</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
XML
sign "$work/governance.xml" "$work/governance.p7s"

# Where the files will be once $work is renamed: the Cyclone files name them.
final="$(cd "$(dirname "$out")" && pwd)/$(basename "$out")"
topics_xml() {
  local t
  for t in "$@"; do printf '<topic>%s</topic>' "$t"; done
}
for r in $roles; do
  key "$work/$r.key.pem"
  quiet openssl req -new -key "$work/$r.key.pem" -out "$work/$r.csr" -subj "/O=hydestoc/CN=$r"
  quiet openssl x509 -req -in "$work/$r.csr" -CA "$work/ca_cert.pem" -CAkey "$work/ca_key.pem" \
    -CAcreateserial -out "$work/$r.cert.pem" -days 3650
  rm -f "$work/$r.csr"
  # shellcheck disable=SC2046  # one word per topic
  writes=$(topics_xml $(publishes "$r"))
  publish=""
  [ -n "$writes" ] && publish="<publish><topics>$writes</topics></publish>"
  cat > "$work/$r.permissions.xml" <<XML
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="$r">
      <subject_name>CN=$r,O=hydestoc</subject_name>
      <validity><not_before>2020-01-01T00:00:00</not_before><not_after>2100-01-01T00:00:00</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>230</max></id_range></domains>
        $publish
        <subscribe><topics><topic>*</topic></topics></subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
XML
  sign "$work/$r.permissions.xml" "$work/$r.permissions.p7s"
  # The loopback configuration with the Security element added.
  sed "s|</Domain>|$(tr -d '\n' <<XML
    <Security>
      <Authentication>
        <Library path="$plugins/libdds_security_auth.so" initFunction="init_authentication" finalizeFunction="finalize_authentication"/>
        <IdentityCertificate>file:$final/$r.cert.pem</IdentityCertificate>
        <IdentityCA>file:$final/ca_cert.pem</IdentityCA>
        <PrivateKey>file:$final/$r.key.pem</PrivateKey>
      </Authentication>
      <AccessControl>
        <Library path="$plugins/libdds_security_ac.so" initFunction="init_access_control" finalizeFunction="finalize_access_control"/>
        <PermissionsCA>file:$final/ca_cert.pem</PermissionsCA>
        <Governance>file:$final/governance.p7s</Governance>
        <Permissions>file:$final/$r.permissions.p7s</Permissions>
      </AccessControl>
      <Cryptographic>
        <Library path="$plugins/libdds_security_crypto.so" initFunction="init_crypto" finalizeFunction="finalize_crypto"/>
      </Cryptographic>
    </Security>
  </Domain>
XML
)|" "$root/config/cyclonedds-loopback.xml" > "$work/$r.xml"
done
rm -f "$work/openssl.log" "$work/ca_cert.srl"
chmod 600 "$work"/*key.pem
mv "$work" "$out"
trap - EXIT
echo "$out"
