#!/usr/bin/env bash
# Installs every Debian 12 package sketchfold needs to build, test and render headless.
# Safe to run twice: apt-get skips what is already installed.
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache pkg-config git
  qt6-base-dev qt6-base-dev-tools libqt6opengl6-dev libqt6svg6-dev qt6-qpa-plugins
  libeigen3-dev libcgal-dev libopenmesh-dev libceres-dev libsuitesparse-dev
  libvtk9-dev nlohmann-json3-dev
  xvfb xauth libgl1-mesa-dri
  libpolyclipping-dev  # Clipper: the cutting patterns' allowances (polygon offsetting and union)
  poppler-utils  # pdftoppm, pdfinfo: the tests rasterize the PDF patterns and read their pages
  python3-ezdxf  # the tests read patterns.dxf back with a DXF library we did not write
  python3        # the corpus generator and its benchmark (tests/corpus)
)

if [ "$(id -u)" -ne 0 ]; then
  echo "setup-debian.sh: run as root (it installs Debian packages)" >&2
  exit 1
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup-debian.sh: all ${#packages[@]} packages already installed"
  exit 0
fi

export DEBIAN_FRONTEND=noninteractive
apt-get update -q
# libvtk9-qt-dev is Qt5-only; never pull it in (Qt5 and Qt6 in one process crash).
apt-get install -y -q --no-install-recommends "${missing[@]}"
