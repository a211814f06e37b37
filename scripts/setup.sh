#!/usr/bin/env bash
# Installs every Debian package snake_ddqn needs, then builds it (Release) in the git-ignored catkin
# workspace .catkin_ws/ inside the repository. Idempotent; works on a fresh Debian 12 machine.
#   scripts/setup.sh            install + build
#   SNAKE_DDQN_SKIP_APT=1 ...   build only (packages known to be there)
#   SNAKE_DDQN_PACKAGES_ONLY=1 ...  install only, build nothing (CI, before its two workspaces build side by side)
#   SNAKE_DDQN_SANITIZE=1 ...   build the sanitizer variant in .catkin_ws_asan/
#   SNAKE_DDQN_INSTALL=1 ...    build and install (catkin_make install) in .catkin_ws/, the install space in
#                               .catkin_ws/install/ (the tests' build, so CI compiles the package once)
#   SNAKE_DDQN_TARGETS="a b"    build only these make targets (scripts/run.sh builds just what the main job
#                               runs: the nodes, snake_probe, the messages); default: everything
set -euo pipefail

REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

# Debian packages: ROS 1 (it lives in /usr on Debian), Bullet, libtorch, Eigen, yaml-cpp, gtest, matplotlib,
# PyYAML (scripts/plot_sweep.py reads terrains.yaml), Xvfb and ImageMagick (scripts/rviz_screenshot.sh), SSH,
# rsync and paramiko (roslaunch's SSH) for scripts/run.sh --machines and its test.
PACKAGES=(
  build-essential cmake g++ pkg-config
  catkin python3-catkin-pkg python3-rospkg python3-empy
  ros-core-dev libroscpp-dev rosbash rospack-tools python3-roslaunch python3-rosparam python3-rostest
  python3-rostopic python3-rosnode python3-rospy rviz ros-robot-state-publisher
  python3-std-msgs python3-geometry-msgs python3-visualization-msgs
  librostest-dev ros-message-generation ros-message-runtime
  ros-std-msgs ros-geometry-msgs ros-visualization-msgs ros-tf2-msgs libtf2-ros-dev
  ros-sensor-msgs libsensor-msgs-dev python3-sensor-msgs libimage-transport-dev libstd-srvs-dev python3-std-srvs libros-rosgraph-msgs-dev python3-tf2-msgs
  libactionlib-dev python3-actionlib libactionlib-msgs-dev python3-actionlib-msgs libmove-base-msgs-dev
  python3-move-base-msgs libnav-msgs-dev python3-nav-msgs libtrajectory-msgs-dev python3-trajectory-msgs
  libbullet-dev libtorch-dev libeigen3-dev libyaml-cpp-dev libgtest-dev
  python3-matplotlib python3-numpy python3-yaml
  xvfb imagemagick python3-pil
  openssh-client openssh-server rsync python3-paramiko
)

if [[ "${SNAKE_DDQN_SKIP_APT:-0}" != "1" ]]; then
  missing=()
  for pkg in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
  done
  if ((${#missing[@]})); then
    echo "[setup] installing ${#missing[@]} Debian packages: ${missing[*]}"
    SUDO=""
    [[ $(id -u) -ne 0 ]] && SUDO="sudo"
    export DEBIAN_FRONTEND=noninteractive
    $SUDO apt-get update -q
    $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
  else
    echo "[setup] all ${#PACKAGES[@]} Debian packages present"
  fi
fi

[[ "${SNAKE_DDQN_PACKAGES_ONLY:-0}" == "1" ]] && exit 0

# catkin's Python modules live in Debian's python3, not in a pyenv interpreter that may be first on PATH.
export PATH="/usr/bin:$PATH"

WS_NAME=".catkin_ws"
EXTRA_CMAKE=()
if [[ "${SNAKE_DDQN_SANITIZE:-0}" == "1" ]]; then
  WS_NAME=".catkin_ws_asan"
  EXTRA_CMAKE+=(-DSNAKE_DDQN_SANITIZE=ON)
fi
TARGET="all"
if [[ "${SNAKE_DDQN_INSTALL:-0}" == "1" ]]; then
  TARGET="install"
fi
WS="$REPO/$WS_NAME"
# The package in the workspace is a directory of links to the repository's top-level entries, not one link
# to the repository itself: that would put the workspace inside its own package, and every rosrun (which
# walks the package with find -L) would print "File system loop detected".
PKG="$WS/src/snake_ddqn"
mkdir -p "$WS/src"
[[ -L "$PKG" ]] && rm "$PKG"  # the earlier layout: one link to the repository
mkdir -p "$PKG"
find "$PKG" -mindepth 1 -maxdepth 1 -type l ! -exec test -e {} \; -delete  # entries gone from the repository
for entry in "$REPO"/*; do
  ln -sfn "$entry" "$PKG/$(basename "$entry")"
done

cd "$WS"
JOBS="${SNAKE_DDQN_JOBS:-$(nproc)}"
echo "[setup] building in $WS (Release, $JOBS jobs)"
TARGETS=("$TARGET")
if [[ -n "${SNAKE_DDQN_TARGETS:-}" && "$TARGET" != "install" ]]; then read -r -a TARGETS <<<"$SNAKE_DDQN_TARGETS"; fi
catkin_make -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCATKIN_ENABLE_TESTING=ON \
  "${EXTRA_CMAKE[@]}" -j"$JOBS" "${TARGETS[@]}"
echo "[setup] done: source $WS/devel/setup.bash"
