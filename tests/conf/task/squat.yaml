# @package _global_
# A task of the tests' (tests/tasks/squat_task.py): task=squat with hydra.searchpath=[file://<tests/conf>].
modules: [tests.tasks.squat_task]  # the module that defines the task (it registers itself when imported)
task:
  name: squat             # the task
  timeout: 1.0            # s of squatting
  fall_height: 0.3        # m: a head below this has fallen
  foul_penalty: 0.5       # fitness lost per foul
reward:
  name: squat_depth       # the head's mean height below standing, as a share of standing
