# Written by scripts/rosdep_keys.py from ros/rosdistro 8468e88ccd523427f9131e39d2af0938f1c298b2: every rosdep key of the workspace's
# package.xml files, system keys with their Debian 12 (bookworm) packages, ROS keys apart.
ros: [actionlib, actionlib_msgs, catkin, cv_bridge, diagnostic_msgs, diagnostic_updater,
  dynamic_reconfigure, geometry_msgs, image_transport, message_generation, message_runtime,
  nav_msgs, pluginlib, rosbag, roscpp, rosgraph_msgs, roslaunch, roslib, rospy, rostest,
  rviz, sensor_msgs, std_msgs, std_srvs, tf2, tf2_msgs, tf2_ros, visualization_msgs]
rosdistro_commit: 8468e88ccd523427f9131e39d2af0938f1c298b2
system:
  eigen: [libeigen3-dev]
  gtest: [libgtest-dev]
  libfftw3: [libfftw3-dev]
  libopencv-dev: [libopencv-dev]
  mrpt: [libmrpt-dev]
  pkg-config: [pkg-config]
  pybind11-dev: [pybind11-dev]
  python3-matplotlib: [python3-matplotlib]
  python3-numpy: [python3-numpy]
  python3-opencv: [python3-opencv]
  python3-pil: [python3-pil]
  python3-rospkg: [python3-rospkg]
  python3-sklearn: [python3-sklearn]
  python3-yaml: [python3-yaml]
  xterm: [xterm]
  yaml-cpp: [libyaml-cpp-dev]
