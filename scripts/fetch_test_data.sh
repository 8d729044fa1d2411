#!/usr/bin/env bash
# Extracts the real image sequences the tracking tests use from Debian packages, without
# installing the packages or their dependencies:
#   visp-images-data: ViSP-images/mire-2/image.0001.pgm .. image.0060.pgm (a planar target, 384 x 288)
#   opencv-doc:       examples/data/vtest.avi (a static camera); graf1.png, graf3.png and H1to3p.xml
#                     (a wide-baseline pair of a planar graffiti and its ground-truth homography)
# Usage: scripts/fetch_test_data.sh [CACHE_DIR]   (default: build/testdata)
# Idempotent: files already extracted are not fetched again.
set -euo pipefail

cache_dir="${1:-build/testdata}"
mkdir -p "${cache_dir}"
cache_dir="$(cd "${cache_dir}" && pwd)"
mire_dir="${cache_dir}/mire-2"
vtest="${cache_dir}/vtest.avi"
n_mire=60

have_mire() {
  [[ -f "${mire_dir}/image.$(printf '%04d' "${n_mire}").pgm" ]]
}

work="$(mktemp -d)"
trap 'rm -rf "${work}"' EXIT

fetch_deb() {  # fetch_deb PACKAGE -> prints the path of the downloaded .deb
  local pkg="$1"
  local existing
  existing="$(ls "${cache_dir}/${pkg}"_*.deb 2>/dev/null | head -n 1 || true)"
  if [[ -n "${existing}" ]]; then
    echo "${existing}"
    return
  fi
  (cd "${work}" && apt-get download "${pkg}" >&2) || {
    echo "fetch_test_data: 'apt-get download ${pkg}' failed (no network or no apt source?)" >&2
    exit 1
  }
  ls "${work}/${pkg}"_*.deb | head -n 1
}

if ! have_mire; then
  deb="$(fetch_deb visp-images-data)"
  # The package keeps the images under usr/share/visp-images-data/ViSP-images/mire-2/.
  members=()
  for i in $(seq 1 "${n_mire}"); do
    members+=("./usr/share/visp-images-data/ViSP-images/mire-2/image.$(printf '%04d' "${i}").pgm")
  done
  mkdir -p "${work}/visp" "${mire_dir}"
  dpkg-deb --fsys-tarfile "${deb}" | tar -x -C "${work}/visp" "${members[@]}"
  for m in "${members[@]}"; do
    mv "${work}/visp/${m#./}" "${mire_dir}/$(basename "${m}").tmp"
    mv "${mire_dir}/$(basename "${m}").tmp" "${mire_dir}/$(basename "${m}")"
  done
  echo "fetch_test_data: ${n_mire} frames of mire-2 in ${mire_dir}"
fi

ocv_files=(vtest.avi graf1.png graf3.png H1to3p.xml)
missing=()
for f in "${ocv_files[@]}"; do
  [[ -f "${cache_dir}/${f}" ]] || missing+=("${f}")
done
if [[ ${#missing[@]} -gt 0 ]]; then
  deb="$(fetch_deb opencv-doc)"
  mkdir -p "${work}/ocv"
  members=()
  for f in "${missing[@]}"; do members+=("./usr/share/doc/opencv-doc/examples/data/${f}"); done
  dpkg-deb --fsys-tarfile "${deb}" | tar -x -C "${work}/ocv" "${members[@]}"
  for m in "${members[@]}"; do
    dst="${cache_dir}/$(basename "${m}")"
    mv "${work}/ocv/${m#./}" "${dst}.tmp" && mv "${dst}.tmp" "${dst}"
    echo "fetch_test_data: ${dst}"
  done
fi

echo "fetch_test_data: test data ready in ${cache_dir}"
