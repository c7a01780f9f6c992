# Installs the Debian 12 packages skinlab needs, only those missing; sourced by scripts/run and
# scripts/test. Uses sudo only when not root.
skinlab_packages=(
  build-essential cmake pkg-config
  libglm-dev libtinygltf-dev nlohmann-json3-dev libstb-dev
  libgtest-dev libbenchmark-dev
  libosmesa6-dev libegl-dev libegl-mesa0 libglfw3-dev python3-glad
  libimgui-dev xvfb xauth xdotool libeigen3-dev
  libdraco-dev libmeshoptimizer-dev libwebp-dev
)

skinlab_install_deps() {
  skinlab_install_packages "${skinlab_packages[@]}"
}

# Installs those of the given Debian packages that are missing (scripts/fuzz adds clang's).
skinlab_install_packages() {
  local missing=()
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  echo "skinlab: installing ${missing[*]}" >&2
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get update -q >&2 || return 1
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}" >&2
}
