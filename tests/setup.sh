#!/bin/sh
# setup.sh — install the Debian packages the build and the tests need (run as root).
set -e
# One package a line, so that a new need is a one-line change.
PACKAGES="
build-essential
cmake
pkg-config
libgmp-dev
libedit-dev
libboost-dev
libboost-system-dev
libfmt-dev
catch2
libasmjit-dev
tmux
graphviz
chromium
python3
python3-pytest
mono-mcs
mono-runtime
clang
libclang-rt-14-dev
"
missing=""
for p in $PACKAGES; do
  dpkg -s "$p" >/dev/null 2>&1 || missing="$missing $p"
done
if [ -n "$missing" ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq || true
  apt-get install -y -qq $missing
fi
