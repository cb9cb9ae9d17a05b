#!/bin/sh
# Installs the Debian 12 packages the build and the tests need (run as root).
set -eu
export DEBIAN_FRONTEND=noninteractive
apt-get update
apt-get install -y --no-install-recommends \
    cmake ninja-build g++ pkg-config \
    libcli11-dev libeigen3-dev nlohmann-json3-dev libgtest-dev libbenchmark-dev time \
    llvm-16-dev libzstd-dev clang-14 libclang-rt-14-dev clang-format-14 \
    libsqlite3-dev sqlite3 libcurl4-openssl-dev \
    libopenmpi-dev openmpi-bin \
    chromium fonts-dejavu-core
