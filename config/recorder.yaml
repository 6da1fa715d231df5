# Defaults of twbr-recorder (twbr_ros.nodes.recorder); `twbr-recorder --help` lists them.
recorder:
  ros__parameters:
    output: ""                  # bag directory ("" = bags/rosbag2_<date-time>)
    topics: [""]                # record only these ([""] = every topic)
    regex: ""                   # ...or topics matching this regular expression
    exclude: [""]               # never these
    compression: zstd           # zstd | lz4 | none (MCAP chunk compression)
    chunk_size: 262144          # [bytes] per chunk: what a SIGKILL can lose at most
    split_size: 0               # [bytes] start a new .mcap after this size (0 = never)
    split_duration: 0.0         # [s] start a new .mcap after this log time (0 = never)
    discovery_period: 0.2       # [s] how often new topics are looked for
    queue_depth: 1000           # subscription depth per topic
