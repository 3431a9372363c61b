#!/usr/bin/env bash
# Refreshes the web page's vendored browser libraries from Debian's packages
# (the npm registry is not used): Leaflet from libjs-leaflet, CodeMirror 5
# from libjs-codemirror. The copies are committed; run this only to update them.
set -euo pipefail
cd "$(dirname "$0")/.."
V=python/missionplan/web/static/vendor
sudo=""; [ "$(id -u)" -ne 0 ] && sudo="sudo"
for p in libjs-leaflet libjs-codemirror; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" ||
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "$p"
done
mkdir -p "$V/leaflet/images" "$V/codemirror/addon"
cp /usr/share/javascript/leaflet/leaflet.js /usr/share/javascript/leaflet/leaflet.css "$V/leaflet/"
cp /usr/share/javascript/leaflet/images/*.png "$V/leaflet/images/"
cp /usr/share/doc/libjs-leaflet/copyright "$V/leaflet/COPYRIGHT.debian"
cp /usr/share/javascript/codemirror/lib/codemirror.js /usr/share/javascript/codemirror/lib/codemirror.css "$V/codemirror/"
cp /usr/share/javascript/codemirror/addon/display/placeholder.js "$V/codemirror/addon/"
cp /usr/share/doc/libjs-codemirror/copyright "$V/codemirror/COPYRIGHT.debian"
echo "updated $V (check LICENSE files and README.md versions)"
