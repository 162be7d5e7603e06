#!/usr/bin/env bash
# Fetches the tests' footage and photos into tests/data/debian/ from five Debian 12 packages
# (opencv-doc, python3-imageio, python3-skimage, kphotoalbum, python3-mecavideo: 136 MB of .debs,
# 14 MB kept), each file checked against its sha256 below. Does nothing where they are all there.
# Origins and licences: tests/data/NOTICE.md.
set -euo pipefail
cd "$(dirname "$0")/.."
dest=tests/data/debian

# package | path in the package | file under $dest | sha256 (a .gz is unpacked)
files="
opencv-doc|usr/share/doc/opencv-doc/examples/data/vtest.avi|video/vtest.avi|45cddc9490be69345cbdab64ca583be65987e864ca408038e648db99e10516cf
opencv-doc|usr/share/doc/opencv-doc/examples/data/tree.avi|video/tree.avi|4666099d0f704e310047b2f0a5ec9f936cb76a7271de9a2e70a0c57f82ac82dc
opencv-doc|usr/share/doc/opencv-doc/opencv4/html/box.mp4.gz|video/box.mp4|62b744b99403f899707c43398a3822441add6160379ab6dd6c12bde9e3075f8d
opencv-doc|usr/share/doc/opencv-doc/examples/data/fruits.jpg|stills/fruits.jpg|9c031d80a1c52da5eca790db896baffec6a7e52bf786cdb7bbfca5c7f880e6a1
opencv-doc|usr/share/doc/opencv-doc/examples/data/home.jpg|stills/home.jpg|23b8cf46a1965d0ec33459b875aed43187802834db49e0daa9fa2cc842e9d8d2
opencv-doc|usr/share/doc/opencv-doc/examples/data/baboon.jpg|stills/baboon.jpg|1a1dd18d78eec44420af3b0b7f08ee3d41c982916cae3ce203d7ff35d754cc0f
opencv-doc|usr/share/doc/opencv-doc/examples/data/building.jpg|stills/building.jpg|742a1baad62ac82e91e718e77eedf7e85c2eddc4badfb8c87c6cbc86c45a8b07
opencv-doc|usr/share/doc/opencv-doc/examples/data/squirrel_cls.jpg|stills/squirrel_cls.jpg|20bb6e8ae96918a36c9886b6d48e54eedeb3948591e1485c206bc1dc60c8dc8b
opencv-doc|usr/share/doc/opencv-doc/examples/data/rubberwhale1.png|stills/rubberwhale1.png|eb312435369dac9efcc92f7e098edbd9ed8d7e6dfede8b3b4d8e3702cd80b796
python3-imageio|usr/lib/python3/dist-packages/imageio/resources/images/realshort.mp4|video/realshort.mp4|a8b35c2c2130453b9ea1172ad4af68ac027bc2483ef0545769684722127bfe18
python3-skimage|usr/lib/python3/dist-packages/skimage/data/astronaut.png|stills/astronaut.png|88431cd9653ccd539741b555fb0a46b61558b301d4110412b5bc28b5e3ea6cb5
kphotoalbum|usr/share/kphotoalbum/demo/movie.avi|video/kphotoalbum_movie.avi|4f5fb4ee2319d3bcb9f0fb46f73cb02e5b271e204e078302e50cb30b4e36960b
python3-mecavideo|usr/share/pymecavideo/data/video/balle1-vp9.avi|video/balle1-vp9.avi|7d1e3de70031f8cdae5bb9727b0d1023b3126c89b5dec1c622175bb27610f35a
"

fail() {
  echo "fetch_test_data: $*" >&2
  exit 1
}

# The packages that hold a file that is missing or not the one recorded.
needed=()
while IFS='|' read -r package _ file sum; do
  [ -n "$package" ] || continue
  if ! echo "$sum  $dest/$file" | sha256sum --check --status 2>/dev/null; then
    [[ " ${needed[*]} " == *" $package "* ]] || needed+=("$package")
  fi
done <<<"$files"
[ ${#needed[@]} -gt 0 ] || exit 0

echo "fetch_test_data: downloading ${needed[*]} (Debian) for $dest/"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# As root apt downloads as the user _apt, who cannot write to a private temporary folder.
apt_options=()
[ "$(id -u)" -ne 0 ] || apt_options=(-o APT::Sandbox::User=root)
if ! (cd "$tmp" && apt-get download -q=2 "${apt_options[@]}" "${needed[@]}" >/dev/null 2>"$tmp/apt.err"); then
  [ "$(id -u)" -eq 0 ] || fail "apt-get download ${needed[*]} failed: $(tail -n 1 "$tmp/apt.err") (run apt-get update as root)"
  apt-get update -qq
  (cd "$tmp" && apt-get download -q=2 "${apt_options[@]}" "${needed[@]}" >/dev/null 2>"$tmp/apt.err") ||
    fail "apt-get download ${needed[*]} failed: $(tail -n 1 "$tmp/apt.err")"
fi

# Each package unpacked once (opencv-doc's is most of the time), only the files named.
for package in "${needed[@]}"; do
  members=()
  while IFS='|' read -r p inside _; do
    [ "$p" != "$package" ] || members+=("./$inside")
  done <<<"$files"
  dpkg-deb --fsys-tarfile "$tmp/${package}"_*.deb | tar -x -C "$tmp" "${members[@]}" ||
    fail "$package: does not hold ${members[*]}"
done

while IFS='|' read -r package inside file sum; do
  [[ -n "$package" && " ${needed[*]} " == *" $package "* ]] || continue
  mkdir -p "$(dirname "$dest/$file")"
  # Written beside the file and moved over it, so that an interrupted run leaves no part of one.
  if [[ "$inside" == *.gz ]]; then gunzip -c "$tmp/$inside" >"$dest/$file.part"; else cp "$tmp/$inside" "$dest/$file.part"; fi
  echo "$sum  $dest/$file.part" | sha256sum --check --status || {
    rm -f "$dest/$file.part"
    fail "$dest/$file: its sha256 is not the one recorded in scripts/fetch_test_data.sh ($package $inside)"
  }
  mv "$dest/$file.part" "$dest/$file"
done <<<"$files"
