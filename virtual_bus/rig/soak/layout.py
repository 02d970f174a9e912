"""The gateway soak's output folder: the file names the harness writes and the verdict reads."""

CAPTURE = "capture.mcap"  # the base name of the gateway's capture files (rotated: capture-0001.mcap, ...)
GATEWAY_STATS = "stats.json"  # the gateway's --stats
PLANT_STATS = "plant_stats.json"  # the plant's --stats
