# Where the robot is, as a probability per locale (the graph's node order).
std_msgs/Header header
string[] locale_ids
float64[] probabilities        # sum to 1
string most_likely             # the locale id with the highest probability, or "unknown"
float64 most_likely_probability
bool unknown                   # the last recognition was rejected: a locale never seen in training
string source                  # what produced it: "prediction", "recognition" or "reset"
