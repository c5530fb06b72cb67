"""The MuJoCo backend's per-cycle arithmetic compiled with numba: numpy's per-call overhead on
these small arrays cost more than MuJoCo's step. Each does exactly what its numpy reference in
``mujoco_backend`` does, in the same order (tests check that both agree).

Contact rows (``MujocoBackend._ode_contacts``; its readable numpy twin is in tests/sim/test_backends.py):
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


@njit(cache=True, fastmath=False)
def body_velocities(cvel, xipos, com, bodies, lin, ang):
    """Each body's world linear velocity at its centre of mass and its angular velocity, from
    MuJoCo's ``cvel`` (angular, linear at the tree's centre of mass ``com``): v + w x (x - com)."""
    for k in range(len(bodies)):
        b = bodies[k]
        w0, w1, w2 = cvel[b, 0], cvel[b, 1], cvel[b, 2]
        r0, r1, r2 = xipos[b, 0] - com[0], xipos[b, 1] - com[1], xipos[b, 2] - com[2]
        lin[k, 0] = cvel[b, 3] + w1 * r2 - w2 * r1
        lin[k, 1] = cvel[b, 4] + w2 * r0 - w0 * r2
        lin[k, 2] = cvel[b, 5] + w0 * r1 - w1 * r0
        ang[k, 0], ang[k, 1], ang[k, 2] = w0, w1, w2


@njit(cache=True, fastmath=False)
def body_drag(xfrc, bodies, lin, ang, kl, ka):
    """The server's drag on every body: force -kl v, torque -ka w (xfrc_applied rows)."""
    for k in range(len(bodies)):
        b = bodies[k]
        for i in range(3):
            xfrc[b, i] = -kl * lin[k, i]
            xfrc[b, 3 + i] = -ka * ang[k, i]


@njit(cache=True, fastmath=False)
def fastest(lin):
    """The fastest body's speed, m/s (inf if any velocity is not finite)."""
    top = 0.0
    for k in range(lin.shape[0]):
        s = lin[k, 0] ** 2 + lin[k, 1] ** 2 + lin[k, 2] ** 2
        if not math.isfinite(s):
            return math.inf
        top = max(top, s)
    return math.sqrt(top)
