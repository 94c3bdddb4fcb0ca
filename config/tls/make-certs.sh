#!/usr/bin/env bash
# Makes what config/distributed-tls.toml needs: a certificate authority, a certificate for
# each host signed by it, and the vehicle's list of Zenoh users with fresh passwords.
#
#   config/tls/make-certs.sh [DIR] [VEHICLE_ADDRESS]
#
# DIR defaults to config/tls/certs (ignored by git: keys never go in the repository).
# VEHICLE_ADDRESS is the address topside connects to (default 127.0.0.1); the vehicle's
# certificate names it, and topside checks that name. On a real vehicle, run this on a safe
# machine, copy ca.pem, vehicle.pem, vehicle.key and users.txt to the vehicle computer and
# ca.pem, topside.pem, topside.key and topside.password to topside. Then, on topside:
#   TOPSIDE_ZENOH_PASSWORD=$(cat DIR/topside.password) aquachat run config/distributed-tls.toml --host topside ...
set -euo pipefail
dir=${1:-"$(dirname "$0")/certs"}
address=${2:-127.0.0.1}
mkdir -p "$dir"
cd "$dir"
umask 077

key() { openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out "$1" 2>/dev/null; }

key ca.key
openssl req -x509 -new -key ca.key -sha256 -days 825 -subj "/CN=AquaChat deployment CA" \
  -addext "basicConstraints=critical,CA:TRUE" -addext "keyUsage=critical,keyCertSign,cRLSign" \
  -out ca.pem

case "$address" in
  *[!0-9.]*) vehicle_name="DNS:$address" ;;
  *) vehicle_name="IP:$address" ;;
esac
for host in vehicle topside; do
  if [ "$host" = vehicle ]; then san="$vehicle_name,DNS:vehicle"; else san="DNS:topside"; fi
  key "$host.key"
  openssl req -new -key "$host.key" -subj "/CN=$host" -out "$host.csr"
  printf 'subjectAltName=%s\nextendedKeyUsage=serverAuth,clientAuth\nbasicConstraints=critical,CA:FALSE\nkeyUsage=critical,digitalSignature\n' "$san" >"$host.ext"
  openssl x509 -req -in "$host.csr" -CA ca.pem -CAkey ca.key -CAcreateserial -sha256 -days 825 \
    -extfile "$host.ext" -out "$host.pem" 2>/dev/null
  rm "$host.csr" "$host.ext"
done
rm -f ca.srl

# Zenoh user/password: topside may command the vehicle; observer may only watch.
password() { openssl rand -hex 16; }
topside=$(password)
observer=$(password)
printf '%s' "$topside" >topside.password
printf '%s' "$observer" >observer.password
printf 'topside:%s\nobserver:%s\n' "$topside" "$observer" >users.txt
echo "certificates and users in $dir"
