#!/usr/bin/env bash
# Installs the Debian packages hydestoc needs, only those missing (a no-op
# when all are there). Needs root (or sudo) only when something is missing.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
usage_on_help "$@"
[ $# -eq 0 ] || die "takes no arguments, got '$1' (--help: what it does)"

packages=(
  cmake g++ make pkg-config
  cyclonedds-dev cyclonedds-tools
  libeigen3-dev libsimbody-dev libceres-dev libspdlog-dev libgtest-dev
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libboost-math-dev libbenchmark-dev
  gnuplot-nox fonts-dejavu-core
  pybind11-dev python3-dev python3-numpy  # the Python module, for Debian's /usr/bin/python3
  dpkg-dev  # dpkg-shlibdeps: the .deb's dependencies (cpack -G DEB)
  openssl  # issues the DDS Security credentials (launch/credentials.sh)
  clang-14 libclang-rt-14-dev  # the fuzzers (tests/fuzz/run_fuzzers.sh: libFuzzer, ASan, UBSan)
  chromium  # headless, to check that the HTML reports render (launch/report.sh --check)
  libfastrtps-dev  # a Fast DDS reader stands in for a ROS 2 node (tests/dds/ros_names_test.sh)
  libsqlite3-dev sqlite3  # hydestoc-record writes rosbag2's sqlite3 layout (the test reads it back)
  libopenmpi-dev openmpi-bin  # mpirun -np N hydestoc-ga (tuning/ga/ga_farm.h)
  iproute2  # network namespaces of the isolated and two-host DDS tests
  graphviz  # docs/make_architecture.py draws docs/architecture.svg
  rt-tests stress-ng  # tests/bench/real_time_bench.sh: the machine's floor and its load
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "deps: installing ${missing[*]}" >&2
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
