# One locale of the topological graph: a door (the region around a doorway) or a room.
string id                      # unique, e.g. door_d312
string name                    # for people, e.g. "EB 312 door"
string type                    # "door" or "room"
float64 frame_x                # the locale frame in the graph's frame: origin at the doorway midpoint (m)
float64 frame_y
float64 frame_yaw              # rad; the frame's y axis points into the room
string entered_through         # a room: the door whose frame it uses; empty for a door
string[] patterns              # its training map sets (paths relative to the database's directory)
float64 rejection_distance     # learned: farther than this from every pattern is not this locale (0: untrained)
float64[] route_x              # learned: the route a training run drove to map it (locale frame, m), start first;
float64[] route_y              #   a robot maps the locale again along it. Empty: none known
