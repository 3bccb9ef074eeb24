"""The delivery planner's ROS-free parts: planar poses, the corridor tracker and doorway detector that
read the sonar ring, and the route's doors along the corridor. The node (scripts/delivery_planner) only
converts messages and calls these."""
