"""Synthetic camera images for the motion-vision rostests (the vision plugin live, bag_to_maps offline)."""

from sensor_msgs.msg import Image

# A side-looking test camera: images 256 x 16 pixels, focal length 246 pixels.
WIDTH, HEIGHT, FOCAL = 256, 16, 246.0


def stripes_image(stamp, columns, encoding="mono8", width=WIDTH):
    """A dark image with bright vertical stripes starting at `columns` (8 pixels wide)."""
    channels = 3 if encoding in ("rgb8", "bgr8") else (2 if encoding == "mono16" else 1)
    row = [40] * width
    for c in columns:
        for u in range(max(0, int(c)), min(width, int(c) + 8)):
            row[u] = 200
    msg = Image(height=HEIGHT, width=width, encoding=encoding, step=width * channels)
    msg.header.stamp, msg.header.frame_id = stamp, "camera_left_optical"
    msg.data = bytes([v for v in row for _ in range(channels)] * HEIGHT)
    return msg
