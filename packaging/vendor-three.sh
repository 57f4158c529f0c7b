#!/usr/bin/env bash
# Re-fetches the three.js files that `robofmu view` embeds in its pages (src/view/vendor/)
# from the npm registry, at the pinned version, and checks the tarball's sha256.
set -euo pipefail
cd "$(dirname "$0")/.."
version=0.170.0
sha256=4a608a355dcaba72e0e5383cdc814303f5b6060b43c238cdf6932dceb699238d
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
(cd "$tmp" && npm pack --silent "three@$version" >/dev/null)
echo "$sha256  $tmp/three-$version.tgz" | sha256sum -c --quiet
tar xzf "$tmp/three-$version.tgz" -C "$tmp"
out=src/view/vendor
mkdir -p "$out"
cp "$tmp/package/build/three.module.min.js" "$out/"
cp "$tmp/package/examples/jsm/controls/OrbitControls.js" "$out/"
cp "$tmp/package/examples/jsm/loaders/STLLoader.js" "$out/"
cp "$tmp/package/LICENSE" "$out/LICENSE"
echo "three@$version -> $out"
