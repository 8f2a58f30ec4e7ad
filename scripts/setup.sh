#!/usr/bin/env bash
# Installs what errand needs from Debian 12's packages and builds it into build/.
# Run as root (or with sudo) on a fresh machine; later runs only rebuild.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  cmake g++ ninja-build pkg-config
  libgtest-dev libgmock-dev libbenchmark-dev
  libboost-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libspdlog-dev libfmt-dev libexpected-dev
  libcpp-httplib-dev libpng-dev wordnet-base cyclonedds-dev cyclonedds-tools
  clang libclang-rt-14-dev chromium
  libpocketsphinx-dev pocketsphinx-en-us libespeak-ng-dev espeak-ng libasound2-dev
  # Speaker adaptation (scripts/voice/adapt_voice.sh): resampling, features, Baum-Welch, MLLR.
  sox sphinxbase-utils sphinxtrain pocketsphinx python3
)
sudo_cmd=""
[ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "errand setup: installing ${missing[*]}"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq "${missing[@]}"
fi

# The web studio's front end (TypeScript) builds with packages from the npm registry, installed
# here once from web/package-lock.json; the build itself downloads nothing.
if ! command -v npm >/dev/null 2>&1; then
  DEBIAN_FRONTEND=noninteractive ${sudo_cmd:-} apt-get install -y -qq nodejs npm
fi
if [ ! -d web/node_modules ] || [ web/package-lock.json -nt web/node_modules ]; then
  npm ci --prefix web --no-audit --no-fund --loglevel=error
fi

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build -j"$(nproc)"
