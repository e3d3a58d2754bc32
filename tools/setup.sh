#!/usr/bin/env bash
# Installs the Debian 12 packages Quartet needs that are missing; silent when all are there.
# Idempotent: it asks dpkg first and calls apt-get only for what is absent.
set -euo pipefail
packages=(
  build-essential cmake pkg-config git
  libembree-dev libtbb-dev libglfw3-dev libimgui-dev libosmesa6-dev libglm-dev
  libtinygltf-dev libstb-dev libtinyexr-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev
  xvfb xauth xdotool imagemagick
  python3 python3-matplotlib clang-format
)
missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0
echo "setup: installing ${missing[*]}"
if [[ $(id -u) -ne 0 ]]; then sudo=sudo; else sudo=; fi
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "setup: done"
