# Rerun recordings (nao_lab/recorders/rerun.py): episodes drawn from the robot's model, time series, fouls, fitness curves.
defaults:
  - /schema/recorder/rerun@_here_
name: rerun             # the recorder
mode: save              # save: an .rrd in the run directory | spawn: a local viewer now | connect: a running viewer at url
file: recording.rrd     # save: the file, relative to the run directory (open it with: rerun <file>)
url: rerun+http://127.0.0.1:9876/proxy  # connect: the viewer's gRPC address (a remote one: rerun --serve-web on that host)
every: 5                # CMA-ES: record the generation's best candidate every this many generations (and the result)
joints: true            # record each joint's angle and target as time series (44 series; false: lighter files)
flush_timeout: 20.0     # s the recording's last data may take to reach the viewer (connect) before it is dropped with a warning
