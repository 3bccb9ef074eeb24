# rosdep rules for Debian 12 (bookworm) where those of ros/rosdistro do not resolve there. Add this file
# to rosdep's sources before `rosdep install` (the README's "Dependencies through rosdep"):
#   echo "yaml file://$PWD/rosdep.yaml debian" | sudo tee /etc/ros/rosdep/sources.list.d/10-locale.list
#   rosdep update
# scripts/rosdep_keys.py reads it after the upstream rules.
libfftw3:  # upstream: [libfftw3-3, libfftw3-dev]; bookworm has no libfftw3-3 (its runtime is libfftw3-double3)
  debian:
    bookworm: [libfftw3-dev]
