"""The environment ids, registered with Gymnasium when ``nao_lab`` is imported.

Entry points are strings, so registering imports nothing of the simulator. Each id's time limit
is its task's episode length at the league's 50 Hz: 10 s for the bare robot and the get-up, the kick's
``timeout`` (15 s) for the kick environments. ``gymnasium.make(id)`` gives the faithful preset;
``gymnasium.make(id, sim="pybullet_fast")`` (a preset name of ``conf/``) or a settings object
chooses another, as do ``referee=`` and ``server=``.
"""

import gymnasium as gym

from nao_lab.robot import facts as F

ENV_ID = "NaoLab/Nao-v0"
KICK_TIMEOUT = 15.0  # s, conf/task/kick.yaml timeout (tests compare)
ENV_IDS = {
    ENV_ID: ("nao_lab.envs.nao_env:NaoEnv", 10.0),
    "NaoLab/GetUp-v0": ("nao_lab.envs.tasks:make_getup_env", 10.0),  # conf/task/getup.yaml timeout
    "NaoLab/Kick-v0": ("nao_lab.envs.tasks:make_kick_env", KICK_TIMEOUT),
    "NaoLab/TargetedKick-v0": ("nao_lab.envs.tasks:make_targeted_kick_env", KICK_TIMEOUT),
}


def register_envs() -> None:
    for env_id, (entry, seconds) in ENV_IDS.items():
        if env_id not in gym.registry:
            # the environment truncates itself (max_cycles), so its recorders see the end on time
            gym.register(id=env_id, entry_point=entry, kwargs={"max_cycles": round(seconds / F.CYCLE)})
