# What one sensor plugin of the HIMM mapper has done with its readings since the last reset.
string name                     # plugin name from the mapper's `plugins` list
string type                     # plugin class, e.g. locale_mapping/SonarPlugin
uint64 readings_used            # readings that updated the grid
uint64 rejected_nan             # range was NaN
uint64 rejected_negative        # finite range below zero
uint64 rejected_out_of_limits   # finite range outside [min_range, max_range]
uint64 rejected_unknown_frame   # header.frame_id not in the tf tree
uint64 rejected_stale           # stamp older than the mapper's max_reading_age
uint64 rejected_no_transform    # no transform to the locale frame at the stamp within tf_wait
uint64 rejected_bad_input       # messages that cannot be used: an image of the wrong encoding or size, no camera info
uint64 ignored_not_scanning     # arrived while scanning was off
uint64 rejected_duplicate       # readings of a message stamped like one of its frame's latest: delivered twice
uint64 out_of_order             # readings of a message older than its frame's latest (ranges still used at their
                                # own stamp's pose; a camera frame is then unusable and counted as bad input)
uint32 clock_jumps              # times ROS time went back (a bag played again): the waiting readings dropped,
                                # the cameras' image rows restarted, the duplicate check begun afresh
uint32 cells_sensed             # grid cells with a certainty value > 0
