# One bumper or tactile sensor. header.frame_id is the bumper's frame, whose origin is the
# contact point (there is no common bumper message in ROS 1's standard messages).
Header header
bool contact                    # true while the bumper is pressed
