#!/usr/bin/env bash
# Makes ParaView's pvbatch usable as a real client of upanel's VTK output (the render tests open a
# run's .pvd and .vtm with it). Idempotent: what is already there is left alone.
#
# Debian 12's paraview package is installed without its recommends; its Python modules
# (python3-paraview) are NOT installed, because that package conflicts with python3-vtk9, which
# other tools on the machine may need. Instead the .deb is downloaded and unpacked into a folder that
# pvbatch is pointed at through PYTHONPATH. The folder is, in this order:
#   $1, else $UPANEL_PARAVIEW_PYTHON_DIR, else /usr/local/lib/upanel/paraview-python as root,
#   else ${XDG_CACHE_HOME:-$HOME/.cache}/upanel/paraview-python.
# The render tests look in the same places (tests/render/paraview_client_test.cc).
# Prints the PYTHONPATH to use on its last line. As a non-root user without paraview installed
# it prints the apt-get command and exits 1.
set -euo pipefail

if [ $# -ge 1 ]; then
  dest=$1
elif [ -n "${UPANEL_PARAVIEW_PYTHON_DIR:-}" ]; then
  dest=$UPANEL_PARAVIEW_PYTHON_DIR
elif [ "$(id -u)" -eq 0 ]; then
  dest=/usr/local/lib/upanel/paraview-python
else
  dest=${XDG_CACHE_HOME:-$HOME/.cache}/upanel/paraview-python
fi

installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"; }

# 1. ParaView itself (pvbatch), without recommends (those would pull python3-paraview).
if ! installed paraview; then
  cmd="apt-get install -y --no-install-recommends paraview"
  if [ "$(id -u)" -ne 0 ]; then
    echo "setup_paraview: paraview is not installed; run as root:  apt-get update && $cmd" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  $cmd
fi

# 2. python3-paraview of exactly the installed paraview version, unpacked (not installed).
version=$(dpkg-query -W -f='${Version}' paraview)
stamp="$dest/.python3-paraview-$version"
if [ ! -f "$stamp" ]; then
  work=$(mktemp -d)
  chmod 755 "$work"  # apt downloads as the _apt user
  trap 'rm -rf "$work"' EXIT
  (cd "$work" && apt-get download -q "python3-paraview=$version")
  rm -rf "$dest.partial"
  mkdir -p "$dest.partial"
  dpkg-deb -x "$work"/python3-paraview_*.deb "$dest.partial"
  touch "$dest.partial/.python3-paraview-$version"
  rm -rf "$dest"
  mv "$dest.partial" "$dest"
fi

pythonpath="$dest/usr/lib/python3/dist-packages"
if [ ! -d "$pythonpath/paraview" ]; then
  echo "setup_paraview: $pythonpath/paraview missing after unpacking python3-paraview" >&2
  exit 1
fi
echo "setup_paraview: pvbatch $(command -v pvbatch), modules in $pythonpath"
echo "PYTHONPATH=$pythonpath"
