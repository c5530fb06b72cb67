"""nao-lab: low-level skills of the RoboCup 3D league's simulated NAO. Importing it registers
the Gymnasium environments (``NaoLab/Nao-v0``, ``NaoLab/Kick-v0``, ``NaoLab/TargetedKick-v0``)."""

from nao_lab.envs.registration import register_envs

register_envs()
