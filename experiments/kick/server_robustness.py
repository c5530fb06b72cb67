"""A kick played on the league server itself over a grid of ball places: how it transfers.

The server (``../shared/simspark``, built by its ``build.sh`` into ``$ROOT``) is a measuring
instrument, not a dependency: this script drives it through that folder's ``agent.py`` (its
``kick_episode``: nao-lab's stance, ball placement and slot player, as its README says). Each XML
is kicked with the ball moved by -10, -5, 0, +5, +10 mm along and across (25 episodes; the server is
deterministic, so the start is varied rather than repeated), as the server's own long kick was
(``r0_kick_long.json``, "robustness"). Prints a line per episode and writes the grid and its
summary (mean dx, |dy|, falls) to ``--out``.

    ROOT=/path/to/simspark .venv/bin/python experiments/kick/server_robustness.py \\
        experiments/kick/best_kick.xml ../shared/reference/simspark_traces/r0_kick_long.xml \\
        --out experiments/kick/server/robustness.json      # about 1 minute a file
"""

from __future__ import annotations

import argparse
import itertools
import json
import os
import sys
import tempfile
from pathlib import Path

import numpy as np

SIMSPARK = Path(__file__).resolve().parents[2].parent / "shared" / "simspark"
STEPS_MM = (-10, -5, 0, 5, 10)


def grid(agent, xml: str, port: int) -> dict:
    server, link, rb = agent.start_session(port, port + 100)
    rows = []
    try:
        beh = agent.Behaviour.load(xml, rb.j, None)
        for ddx, ddy in itertools.product(STEPS_MM, STEPS_MM):
            off = agent.RFOOT_FROM_HEAD_ZBK + agent.PROJECT_BALL_OFFSET + np.array([ddx, ddy]) / 1000
            r = agent.kick_episode(rb, beh, "slots", ball_from_head=off)
            rows.append({"ddx_mm": ddx, "ddy_mm": ddy, "dx_m": round(r["dx"], 3), "dy_m": round(r["dy"], 3),
                         "fell": r["fell"], "ball_speed_max_mps": round(r["ball_speed_max"], 2)})
            print(f"  {Path(xml).name} ball {ddx:+d} {ddy:+d} mm: dx {r['dx']:.2f} m, dy {r['dy']:+.2f} m, "
                  f"{'falls' if r['fell'] else 'stands'}", flush=True)
    finally:
        link.close()
        server.stop()
    dx = [r["dx_m"] for r in rows]
    return {"file": xml, "rows": rows, "mean_dx_m": float(np.mean(dx)), "min_dx_m": min(dx), "max_dx_m": max(dx),
            "mean_abs_dy_m": float(np.mean([abs(r["dy_m"]) for r in rows])),
            "falls": sum(r["fell"] for r in rows), "episodes": len(rows)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("xml", nargs="+")
    ap.add_argument("--out", default=None, help="JSON of the grids")
    ap.add_argument("--port", type=int, default=3100)
    args = ap.parse_args()
    root = Path(os.environ.get("ROOT", Path(tempfile.gettempdir()) / "simspark"))
    if not (SIMSPARK / "agent.py").exists() or not (root / "install").exists():
        raise SystemExit(f"error: no built league server: build {SIMSPARK}/build.sh into ROOT (now {root}) first")
    sys.path.insert(0, str(SIMSPARK))
    import agent  # noqa: PLC0415  (the instrument's own library, found only here)

    out = {}
    for xml in args.xml:
        if not Path(xml).is_file():
            raise SystemExit(f"error: {xml}: no such file")
        g = grid(agent, xml, args.port)
        out[Path(xml).name] = g
        print(f"{Path(xml).name}: mean dx {g['mean_dx_m']:.2f} m ({g['min_dx_m']:.2f}-{g['max_dx_m']:.2f}), "
              f"mean |dy| {g['mean_abs_dy_m']:.2f} m, falls {g['falls']} of {g['episodes']}")
    if args.out:
        Path(args.out).write_text(json.dumps(out, indent=1))
        print(f"written to {args.out}")


if __name__ == "__main__":
    main()
