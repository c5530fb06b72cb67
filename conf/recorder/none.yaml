# No recording (the default): the step loop builds no record at all.
defaults:
  - /schema/recorder/none@_here_
name: none              # the recorder
