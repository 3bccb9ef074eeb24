#!/usr/bin/env bash
# Installs every Debian package the workspace needs to build, test and demo.
# Idempotent: packages already present are skipped, so `make` stays fast once set up.
set -euo pipefail

PACKAGES=(
  # build tools and ROS 1 from Debian (not /opt/ros)
  build-essential cmake catkin python3-catkin-pkg python3-empy
  ros-core-dev ros-core-python-dev ros-message-generation ros-message-runtime
  libroscpp-dev python3-rospy python3-rostest librostest-dev python3-rosunit
  python3-roslaunch python3-rosbag librosbag-dev
  libstd-msgs-dev libstd-srvs-dev python3-std-srvs ros-std-msgs
  libgeometry-msgs-dev python3-geometry-msgs
  libsensor-msgs-dev python3-sensor-msgs
  libnav-msgs-dev python3-nav-msgs
  libvisualization-msgs-dev python3-visualization-msgs python3-roslib
  libactionlib-msgs-dev python3-actionlib-msgs ros-actionlib-msgs python3-actionlib
  libtf2-dev libtf2-ros-dev libtf2-geometry-msgs-dev libtf2-msgs-dev
  python3-tf2-ros python3-tf2-geometry-msgs
  pluginlib-dev libcv-bridge-dev libimage-transport-dev libdiagnostic-updater-dev python3-diagnostic-updater
  libdynamic-reconfigure-config-init-mutex-dev python3-dynamic-reconfigure
  rviz librviz-dev
  # MRPT 2.5 (and nanoflann, its k-d tree, which MRPT's math headers bring and the localizer uses), OpenCV, Eigen
  libmrpt-maps-dev libmrpt-obs-dev libmrpt-slam-dev libmrpt-kinematics-dev
  libmrpt-ros1bridge-dev libmrpt-random-dev libmrpt-config-dev libmrpt-img-dev libnanoflann-dev
  libopencv-dev libeigen3-dev libyaml-cpp-dev libfftw3-dev
  # tests
  libgtest-dev googletest
  # Python side (from apt: a pip numpy 2 breaks Debian's cv_bridge)
  python3-numpy python3-yaml python3-pil python3-opencv python3-dev pybind11-dev
  python3-sklearn python3-matplotlib python3-scipy
  # headless rviz checks
  xvfb xauth x11-apps imagemagick libgl1-mesa-dri xterm
)

# make fuzz: clang and libFuzzer as well.
if [ "${1:-}" = "--fuzz" ]; then PACKAGES=(clang-14 libfuzzer-14-dev); fi

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install_deps: installing ${#missing[@]} missing packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
