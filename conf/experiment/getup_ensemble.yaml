# @package _global_
# Getup, stage two judged on two engines at once: the MuJoCo stage two (experiment=getup_mujoco_margin)
# with each noisy trial played on MuJoCo or pybullet, drawn from its seed (sim=ensemble), so that a
# candidate that stands only on one engine's contacts loses half its trials. The question it answers
# (issue 28): does a get-up searched so stand on the league's server (sim=simspark), and at what cost?
# behaviour.init_file=<the get-up to start from> and task.fall as it was made.
defaults:
  - getup_mujoco_margin   # everything as the MuJoCo stage two, except:
  - override /sim: ensemble
  - _self_
