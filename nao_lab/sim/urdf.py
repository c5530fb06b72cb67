"""Write a ``RobotModel`` as URDF text for pybullet.

Each link's frame sits at the anchor of the hinge that carries it, parallel to the torso
frame in the zero pose (the server's bodies are all unrotated), so a joint origin is the
difference of two anchors and a link's inertial/collision origin is its centre minus its
anchor. Bodies the server builds without a collider get no <collision> element.
"""

from __future__ import annotations

from xml.sax.saxutils import quoteattr

from nao_lab.robot.model import Body, RobotModel


def _xyz(v) -> str:
    return f"{v[0]:.9g} {v[1]:.9g} {v[2]:.9g}"


def _geometry(b: Body) -> str:
    if b.shape == "box":
        return f'<box size="{_xyz(b.size)}"/>'
    if b.shape == "sphere":
        return f'<sphere radius="{b.size[0]:.9g}"/>'
    return f'<capsule radius="{b.size[0]:.9g}" length="{b.size[1]:.9g}"/>'


def _link(b: Body, frame) -> str:
    off = tuple(c - f for c, f in zip(b.centre, frame))
    ix, iy, iz = b.inertia
    parts = [
        f"<link name={quoteattr(b.name)}>",
        f'  <inertial><origin xyz="{_xyz(off)}"/><mass value="{b.mass:.9g}"/>'
        f'<inertia ixx="{ix:.9g}" iyy="{iy:.9g}" izz="{iz:.9g}" ixy="0" ixz="0" iyz="0"/></inertial>',
    ]
    if b.collider:
        parts.append(f'  <collision><origin xyz="{_xyz(off)}"/><geometry>{_geometry(b)}</geometry></collision>')
    parts.append("</link>")
    return "\n".join(parts)


def robot_urdf(robot: RobotModel) -> str:
    """URDF of ``robot``; the base link is the torso, its frame at the torso centre."""
    frame = {"torso": (0.0, 0.0, 0.0)}
    for j in robot.joints:
        frame[j.child] = j.anchor
    out = [f'<?xml version="1.0"?>\n<robot name="nao{robot.type_id}">']
    out += [_link(b, frame[b.name]) for b in robot.bodies]
    for j in robot.joints:
        origin = tuple(a - p for a, p in zip(j.anchor, frame[j.parent]))
        out.append(
            f"<joint name={quoteattr(j.name)} type=\"revolute\"><parent link={quoteattr(j.parent)}/>"
            f"<child link={quoteattr(j.child)}/><origin xyz=\"{_xyz(origin)}\"/><axis xyz=\"{_xyz(j.axis)}\"/>"
            # velocity is no cap (fidelity_notes: capping there worsens ground penetration);
            # the speed clamp lives in the actuation.
            f'<limit lower="{j.lower:.9g}" upper="{j.upper:.9g}" effort="{j.max_torque:.9g}" velocity="1000"/>'
            f'<dynamics damping="0" friction="0"/></joint>'
        )
    out.append("</robot>")
    return "\n".join(out)
