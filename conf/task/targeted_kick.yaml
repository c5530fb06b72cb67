# The targeted kick (dissertation chapter 7): the kick scene (conf/task/kick.yaml) plus a target per episode (eq. 7.1).
defaults:
  - kick                # every key as task=kick, except:
  - _self_
name: targeted_kick     # the task
target_box: [0.0, 15.0, 0.0, 10.0]  # m, [x_min, x_max, y_min, y_max] targets are drawn in, relative to the robot (eq. 7.1)
target: null            # m, [x, y] a fixed target (null: drawn in target_box each episode)
