#!/usr/bin/env bash
# lcm-spy with Starfish's message types decoded, on Debian 12: the stock /usr/bin/lcm-spy passes
# -Xincgc, which OpenJDK 17 rejects (../shared/notes/lcm-on-debian12.md), so this starts its class.
# The types' jar is built on first use (lcm-gen -j, javac) into ${XDG_CACHE_HOME:-~/.cache}/starfish,
# and again whenever a lcmtypes/*.lcm changes: its name carries a hash of them. Neither the build
# nor CI needs a JDK; this script does, with liblcm-java and libjchart2d-java.
# Usage: scripts/lcm-spy.sh [--install] [LCM-SPY OPTIONS...], e.g. --lcm-url 'udpm://239.255.76.67:7675?ttl=0'
#   --install   install what is missing (as root); without it, say what to install and exit 2
# Every other argument goes to lcm-spy.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
types=${STARFISH_LCMTYPES:-$here/lcmtypes}
cache=${XDG_CACHE_HOME:-$HOME/.cache}/starfish
lcm_jar=/usr/share/java/lcm.jar
chart_jar=/usr/share/java/jchart2d.jar
install=false
args=()
for a in "$@"; do
  if [ "$a" = --install ]; then install=true; else args+=("$a"); fi
done

missing=()
[ -f "$lcm_jar" ] || missing+=(liblcm-java)
[ -f "$chart_jar" ] || missing+=(libjchart2d-java)
{ command -v java && command -v javac && command -v jar; } >/dev/null || missing+=(default-jdk-headless)
command -v lcm-gen >/dev/null || missing+=(liblcm-bin)
if [ ${#missing[@]} -gt 0 ]; then
  if $install && [ "$(id -u)" = 0 ]; then
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
  else
    echo "lcm-spy.sh: needs ${missing[*]}: apt-get install --no-install-recommends ${missing[*]} (as root), or run this as root with --install" >&2
    exit 2
  fi
fi

shopt -s nullglob
sources=("$types"/*.lcm)
if [ ${#sources[@]} -eq 0 ]; then
  echo "lcm-spy.sh: no message types (*.lcm) in $types (STARFISH_LCMTYPES)" >&2
  exit 2
fi
hash=$(cd "$types" && sha256sum ./*.lcm | sha256sum | cut -c1-16)
types_jar=$cache/starfish-types-$hash.jar
if [ ! -f "$types_jar" ]; then
  echo "lcm-spy.sh: building the message types' jar ($types_jar)" >&2
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
  lcm-gen -j --jpath "$work/java" "${sources[@]}"
  java_sources=("$work"/java/*/*.java)
  # lcm-gen exits 0 even when it wrote nothing.
  [ ${#java_sources[@]} -gt 0 ] || { echo "lcm-spy.sh: lcm-gen wrote no Java sources" >&2; exit 1; }
  mkdir -p "$work/classes" "$cache"
  javac -nowarn -cp "$lcm_jar" -d "$work/classes" "${java_sources[@]}"
  jar cf "$work/types.jar" -C "$work/classes" .
  rm -f "$cache"/starfish-types-*.jar  # built from older types
  mv "$work/types.jar" "$types_jar"
fi
# IPv4: LCM's multicast; lcm-spy finds the types by scanning the class path's jars.
exec java -Djava.net.preferIPv4Stack=true -Xmx256m -cp "$lcm_jar:$chart_jar:$types_jar" lcm.spy.Spy "${args[@]}"
