"""The environment ids, registered with Gymnasium when ``nao_lab`` is imported.

Entry points are strings (``nao_lab.gym_entry``), so registering imports nothing of the
simulator. ``NaoLab/Nao-v0`` truncates after 10 s at the league's 50 Hz; a task's id after its
task's ``timeout`` (``max_cycles=`` says otherwise). ``gymnasium.make(id)`` gives the faithful
preset; ``gymnasium.make(id, sim="pybullet_fast")`` (a preset name of ``conf/``) or a settings
object chooses another, as do ``referee=`` and ``server=``.
"""

import gymnasium as gym

from nao_lab.robot import facts as F

ENV_ID = "NaoLab/Nao-v0"
ENV_IDS = {  # id -> (entry point, kwargs)
    ENV_ID: ("nao_lab.gym_entry:nao", {"max_cycles": round(10.0 / F.CYCLE)}),
    "NaoLab/GetUp-v0": ("nao_lab.gym_entry:getup", {}),
    "NaoLab/Kick-v0": ("nao_lab.gym_entry:kick", {}),
    "NaoLab/TargetedKick-v0": ("nao_lab.gym_entry:targeted_kick", {}),
    # the league's 2026 robots in their world (sim="league": on a real rcssservermj)
    "NaoLab/T1-v0": ("nao_lab.gym_entry:league", {"robot": "T1", "max_cycles": round(10.0 / F.CYCLE)}),
    "NaoLab/K1-v0": ("nao_lab.gym_entry:league", {"robot": "K1", "max_cycles": round(10.0 / F.CYCLE)}),
}


def register_envs() -> None:
    for env_id, (entry, kwargs) in ENV_IDS.items():
        if env_id not in gym.registry:
            # the environment truncates itself (max_cycles), so its recorders see the end on time
            gym.register(id=env_id, entry_point=entry, kwargs=dict(kwargs))
