"""The MuJoCo backend's per-step contact rows compiled with numba (``MujocoBackend._ode_contacts``
is the same arithmetic in numpy, the readable reference; tests check that both agree).

ODE's dWorldStep solves J v' = c - CFM f for every row; MuJoCo's soft rows solve J a' = aref - R f
with a' = (v' - v) / h, so a row gets R = CFM / h and aref = (c - J v) / h.
"""

from __future__ import annotations

import math

from numba import njit


@njit(cache=True, fastmath=False)
def ode_rows(nefc, first, efc_type, efc_id, efc_vel, efc_pos, efc_aref, efc_R, efc_D, con_geom, con_friction,
             con_mu, surface, pairs, layer, inv_dt, elliptic):
    """Rewrite the contact rows ``first..nefc-1`` of type ``elliptic`` in place (their normal row,
    then their tangents, per contact); ``pairs[s1, s2]`` = (ERP, CFM, slip, bounce, minimum bounce
    speed) of surfaces s1, s2; a contact's cone mu keeps MuJoCo's elliptic cone continuous."""
    prev = -1
    for i in range(first, nefc):
        if efc_type[i] != elliptic:
            continue
        cid = efc_id[i]
        p = pairs[surface[con_geom[cid, 0]], surface[con_geom[cid, 1]]]
        v = efc_vel[i]
        if cid != prev:  # the contact's normal row
            prev = cid
            depth = -efc_pos[i] - layer
            c = p[0] * depth * inv_dt if depth > 0.0 else 0.0
            if -v > p[4] and -p[3] * v > c:
                c = -p[3] * v
            r = p[1] * inv_dt
            con_mu[cid] = con_friction[cid, 0] * math.sqrt(p[2] / p[1])
        else:  # a tangent: target speed 0, force-dependent slip as its CFM
            c = 0.0
            r = p[2] * inv_dt
        efc_aref[i] = (c - v) * inv_dt
        efc_R[i] = r
        efc_D[i] = 1.0 / r
