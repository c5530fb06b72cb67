"""Write pycma's mean of a run (its "favourite": on a noisy problem a better estimate of the
optimum than the luckiest candidate) as XML in both formats.

    .venv/bin/python experiments/getup/favourite.py experiments/getup/run_getup_a [slots] [symmetric] [delta_max]
"""

from __future__ import annotations

import sys
from pathlib import Path

from nao_lab.behaviours import xml_io
from nao_lab.behaviours.slots import SlotBehaviour
from nao_lab.optimisers.cma_es import CmaRun
from nao_lab.optimisers.encoding import SlotEncoding
from nao_lab.robot import build_robot

run = Path(sys.argv[1])
slots = int(sys.argv[2]) if len(sys.argv) > 2 else 5
symmetric = (sys.argv[3] if len(sys.argv) > 3 else "true") == "true"
delta_max = float(sys.argv[4]) if len(sys.argv) > 4 else 0.5
robot = build_robot(0)
es = CmaRun.load_checkpoint(run)["es"]
enc = SlotEncoding(robot, slots, symmetric, None, 45.0, 0.06, delta_max)
b = enc.decode(es.result.xfavorite)
b = SlotBehaviour(b.slots, name="favourite", description="nao-lab CMA-ES get-up (pycma mean)")
xml_io.save(b, run / "favourite.xml", robot, "dissertation")
xml_io.save(b, run / "favourite_fcp.xml", robot, "fcp")
print(run / "favourite.xml", f"{b.duration:.3f} s of slots")
