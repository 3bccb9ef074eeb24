# The locale database as a graph. Frames are poses in header.frame_id (the building frame).
std_msgs/Header header
string name                    # the building's
LocaleNode[] nodes
LocaleEdge[] edges
