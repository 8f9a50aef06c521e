"""Rear impact on a rigid seat without head restraint (Yoganandan et al. 2000; paper, "Rear-impact").

Set-up as in the paper: the occupant rotated +11.5 deg about Y (about the H-point), a rigid
seat pan and seat back (fitted to the flesh surfaces as in the frontal sled, the back ending
at the shoulders: no head restraint), a three-point belt (the paper's webbing), and the feet
resting on a floor plate (contact only, otherwise unconstrained). 500 ms of settling under
gravity with global damping, then the belt is tightened and the seat is accelerated forward
(+X); as in the frontal sled the buck does not move, its acceleration enters as the uniform
inertial load gravity - a(t) (exact for a translating buck). Outputs in the buck frame.

Pulse: ``tasks/pulses/rear_seat_16kmh.csv`` -- an ASSUMPTION (see ``pulses.DEFAULTS``): the
measured pulse is not available; a half-sine of delta-v 16 km/h and peak 4 g (180 ms), the lower
condition (16 and 25 km/h, 3 to 5 g) of the related rigid-seat female PMHS rear sled series.
Replace it with the measured pulse.

Cervical posture variants (paper, Appendix B): ``posture="rearward"`` moves the head CG 20 mm
rearward and T1 10 mm forward, ``"forward"`` the head 20 mm forward and T1 10 mm rearward
(buck X, after the 11.5 deg rotation); ``head_offset_x_m``/``t1_offset_x_m`` set any amounts.
They are solved numerically before settling (:func:`adjust_cervical_posture`), with three
unknowns: one flexion angle shared by the joints below the rib cage, T10-T11 ... L5-S1 (a lean
of the whole thorax that moves T1; the joints within the cage would tear the rib-sternum
welds),
one shared by the lower cervical joints C7-T1 ... C4-C5 and one by the upper cervical joints
C3-C4 ... C0-C1; the equations are the T1 X offset, the head CG X offset, and an unchanged
head pitch (the head's Frankfort plane keeps its angle, as a repositioned PMHS would look
ahead). The seat is fitted to the reference posture; for a variant only the seat back's
offset is re-fitted (2 mm gap to the adjusted back), so T1 really moves relative to the
seat back (the paper notes that this distance drives the T1 response). ASSUMPTION: with ``stress_free_posture`` (default) the adjusted posture becomes the
joints' neutral posture (the joint-law curves are shifted by the angle change), as a
repositioned and re-meshed FE model would be; otherwise the joint laws pull it back.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import mujoco
import numpy as np

from . import belts, loadcase
from .common import (TaskError, file_hash, head_chest_contact, place_root,
                     release_overlapping_head_chest, rotation_vector, rotation_y, scale_joint_laws, site_name,
                     occupant_surface)
from .pulses import Pulse, pulse_option

from .seats import quat_y, seat_back_plane, seat_pan_plane

CHANNEL_SITES = ("head_cg", "t1", "sacrum")
POSTURES = {"reference": (0.0, 0.0), "rearward": (-0.020, 0.010), "forward": (0.020, -0.010)}  # (head, T1) X, m
# flexion (about +Y) hinges of each group, by joint name prefix and suffix
# T1 moves by a lean of the thorax about the joints below the rib cage (the rib-sternum welds
# stay satisfied); the cervical groups set the head
THORACOLUMBAR = ("T_J_T10-T11_", "T_J_T11-T12_", "T_J_T12-L1_", "T_J_L1-L2_", "T_J_L2-L3_", "T_J_L3-L4_",
                 "T_J_L4-L5_", "P_J_L5-S1_")
LOWER_CERVICAL = ("C7_T1_", "C6_C7_", "C5_C6_", "C4_C5_")
UPPER_CERVICAL = ("C3_C4_", "C2_C3_", "C1_C2_", "C0_C1_")


@dataclass
class Config:
    """Options of the rear-impact seat (SI unless the name says otherwise)."""

    model: str | Path | None = None
    pulse: str | Path | Pulse | None = None  # CSV of the seat acceleration (default: tasks/pulses/rear_seat_16kmh.csv)
    pulse_scale: float = 1.0
    duration_ms: float = 300.0  # the pulse (180 ms) and the head's peak excursion after it
    settle_ms: float = 500.0
    timestep: float = 1e-4
    occupant_rotation_deg: float = 11.5  # about +Y, about the H-point (paper)
    posture: str = "reference"  # "reference", "rearward", "forward" (Appendix B)
    head_offset_x_m: float | None = None  # overrides the posture's head CG offset (buck X, m)
    t1_offset_x_m: float | None = None  # overrides the posture's T1 offset (buck X, m)
    stress_free_posture: bool = True  # the adjusted posture is the joints' neutral posture
    belt_angle_deg: float = 27.0
    seat_friction: float = 0.7
    back_friction: float = 0.05
    floor_friction: float = 0.5
    webbing: belts.Webbing = field(default_factory=belts.Webbing)
    belt_slack: float = 0.0
    tongue_friction: float | None = None  # None: separate shoulder and lap belts; mu: one webbing through the tongue
    settle_damping: float = 20.0
    cache_dir: str | Path | None = None
    joint_stiffness_scale: float = 1.0

    def offsets(self) -> tuple[float, float]:
        if self.posture not in POSTURES:
            raise TaskError(f"posture must be one of {', '.join(POSTURES)}, got {self.posture!r}")
        head, t1 = POSTURES[self.posture]
        return (head if self.head_offset_x_m is None else self.head_offset_x_m,
                t1 if self.t1_offset_x_m is None else self.t1_offset_x_m)


def flexion_joints(model: mujoco.MjModel, prefixes) -> list[int]:
    """The hinges about the Y axis (flexion-extension) of the named intervertebral joints."""
    out = []
    for p in prefixes:
        js = [j for j in range(model.njnt) if model.joint(j).name.startswith(p)
              and model.jnt_type[j] == mujoco.mjtJoint.mjJNT_HINGE and abs(model.jnt_axis[j][1]) > 0.99]
        if len(js) != 1:
            raise TaskError(f"expected one flexion hinge for joint {p!r}, found {len(js)}")
        out.append(js[0])
    return out


def adjust_cervical_posture(model: mujoco.MjModel, qpos: np.ndarray, head_site: int, t1_site: int,
                            head_body: int, head_dx: float, t1_dx: float, tol: float = 1e-5,
                            pelvis_body: int | None = None):
    """Flex the thoracolumbar and cervical joints so that the head CG moves ``head_dx`` and
    T1 ``t1_dx`` along world X with the head pitch unchanged (Newton, finite differences), the
    pelvis (``pelvis_body``, on the seat) where it was: the occupant is moved back onto it, so the
    result does not depend on which body is the tree's root.

    Returns (new qpos, {joint id: angle change}, achieved (head dx, t1 dx, pitch change))."""
    groups = [flexion_joints(model, g) for g in (THORACOLUMBAR, LOWER_CERVICAL, UPPER_CERVICAL)]
    data = mujoco.MjData(model)
    data.qpos[:] = qpos
    mujoco.mj_kinematics(model, data)
    held = pelvis_body if pelvis_body is not None else model.body_rootid[head_body]
    x_held, R_held = data.xpos[held].copy(), data.xmat[held].reshape(3, 3).copy()

    def pose(p):
        q = qpos.copy()
        for angle, js in zip(p, groups):
            for j in js:
                q[model.jnt_qposadr[j]] += angle
        data.qpos[:] = q
        mujoco.mj_kinematics(model, data)
        x, R = data.xpos[held].copy(), data.xmat[held].reshape(3, 3)
        place_root(model, q, x, R_held @ R.T, x_held - x)  # the pelvis back where it sat
        data.qpos[:] = q
        mujoco.mj_kinematics(model, data)
        return q, data.site_xpos[head_site].copy(), data.site_xpos[t1_site].copy(), data.xmat[head_body].reshape(3, 3).copy()

    _, h0, t0, R0 = pose(np.zeros(3))

    def residual(p):
        _, h, t, R = pose(p)
        pitch = rotation_vector(R @ R0.T)[1]
        return np.array([h[0] - h0[0] - head_dx, t[0] - t0[0] - t1_dx, pitch])

    p = np.zeros(3)
    r = residual(p)
    for _ in range(20):
        if np.abs(r).max() < tol:
            break
        J = np.column_stack([(residual(p + e) - r) / 1e-6 for e in np.eye(3) * 1e-6])
        p = p - np.linalg.solve(J, r)
        r = residual(p)
    if np.abs(r).max() > 1e-4:
        raise TaskError(f"cervical posture adjustment did not converge (residual {r})")
    q, h, t, R = pose(p)
    changes = {j: float(angle) for angle, js in zip(p, groups) for j in js}
    return q, changes, (float(h[0] - h0[0]), float(t[0] - t0[0]), float(rotation_vector(R @ R0.T)[1]))


class Scene(loadcase.TranslatingBuckScene):
    """The rear-impact seat around an occupant: built, postured, settled (cached)."""

    task_name = "rear_seat"
    channel_sites = CHANNEL_SITES

    def __init__(self, cfg: Config):
        cfg.offsets()  # validate the posture early
        self.pulse = pulse_option(cfg.pulse, "rear_seat_16kmh").scaled(cfg.pulse_scale)
        super().__init__(cfg)

    def build(self) -> None:
        cfg, spec = self.cfg, self.spec
        head_chest_contact(spec)
        self.sites = {c: site_name(spec, c) for c in CHANNEL_SITES + ("h_point", "left_patella", "right_patella",
                                                                       "left_asis", "right_asis", "jugular_notch",
                                                                       "left_acromion", "right_acromion")}
        probe = spec.compile()
        data = mujoco.MjData(probe)
        mujoco.mj_forward(probe, data)
        h_point = data.site_xpos[probe.site(self.sites["h_point"]).id].copy()
        qpos = probe.qpos0.copy()
        place_root(probe, qpos, h_point, rotation_y(cfg.occupant_rotation_deg), np.zeros(3))
        head_dx, t1_dx = cfg.offsets()
        data.qpos[:] = qpos
        mujoco.mj_forward(probe, data)
        ref_verts = occupant_surface(probe, data)[0]  # the seat is fitted to these
        head_site, t1_site = probe.site(self.sites["head_cg"]).id, probe.site(self.sites["t1"]).id
        head_body = probe.site_bodyid[head_site]
        self.posture_changes, self.posture_achieved = {}, (0.0, 0.0, 0.0)
        if head_dx or t1_dx:
            qpos, self.posture_changes, self.posture_achieved = adjust_cervical_posture(
                probe, qpos, head_site, t1_site, head_body, head_dx, t1_dx,
                pelvis_body=int(probe.site_bodyid[probe.site(self.sites["h_point"]).id]))
        data.qpos[:] = qpos
        mujoco.mj_forward(probe, data)
        verts, owners = occupant_surface(probe, data)
        site = lambda c: data.site_xpos[probe.site(self.sites[c]).id].copy()
        self.initial_sites = {c: site(c) for c in self.sites}

        # seat pan and back (the back ends at the shoulders: no head restraint)
        world = spec.worldbody
        front = min(site("left_patella")[0], site("right_patella")[0]) - 0.12
        rear = h_point[0] - 0.25
        pan_tilt, pan_offset, n_pan = seat_pan_plane(ref_verts, rear, front)
        pan_offset = min(pan_offset, float((verts[(verts[:, 0] >= rear) & (verts[:, 0] <= front)] @ n_pan).min()) - 0.002)
        mid = 0.5 * (front + rear)
        pan_z = lambda x: (pan_offset + np.sin(pan_tilt) * x) / np.cos(pan_tilt)
        z_seat = pan_z(h_point[0])
        z_top = max(site("left_acromion")[2], site("right_acromion")[2])
        back_angle, d_back, n_back = seat_back_plane(ref_verts, z_seat, z_top)
        torso = verts[(verts[:, 2] > z_seat) & (verts[:, 2] < z_top)]
        d_back = float((torso @ n_back).min()) - 0.002  # the adjusted back, 2 mm gap
        look = dict(contype=0, conaffinity=1, condim=3, rgba=[0.55, 0.57, 0.6, 1])
        world.add_geom(name="seat_pan", type=mujoco.mjtGeom.mjGEOM_BOX,
                       size=[(front - rear) / 2 / np.cos(pan_tilt), 0.3, 0.01],
                       pos=np.array([mid, 0, pan_z(mid)]) - n_pan * 0.01, quat=quat_y(-pan_tilt),
                       friction=[cfg.seat_friction, 0.005, 0.0001], **look)
        up_back = np.array([-np.sin(back_angle), 0, np.cos(back_angle)])
        height = (z_top - z_seat) / np.cos(back_angle)
        base = n_back * (d_back - 0.01)
        base = base + up_back * ((z_seat - base[2]) / up_back[2])
        world.add_geom(name="seat_back", type=mujoco.mjtGeom.mjGEOM_BOX, size=[0.01, 0.3, height / 2],
                       pos=base + up_back * height / 2, quat=quat_y(-back_angle),
                       friction=[cfg.back_friction, 0.005, 0.0001], **look)
        self.seat_back_top = base + up_back * height

        # floor plate under the feet: 2 mm below the lowest lower-leg flesh point ahead of the knees
        legs = np.isin(owners, [b for b in range(probe.nbody) if probe.body(b).name.endswith("Tibia")])
        feet = verts[legs & (verts[:, 0] > front)]
        if not len(feet):
            raise TaskError("no lower-leg flesh found ahead of the seat for the floor plate")
        z_floor = feet[:, 2].min() - 0.002
        x0, x1 = feet[:, 0].min() - 0.1, feet[:, 0].max() + 0.15
        world.add_geom(name="floor_plate", type=mujoco.mjtGeom.mjGEOM_BOX, size=[(x1 - x0) / 2, 0.4, 0.01],
                       pos=[(x0 + x1) / 2, 0, z_floor - 0.01], friction=[cfg.floor_friction, 0.005, 0.0001], **look)

        # three-point belt as in the frontal sled
        belts.add_three_point_belt(spec, probe, data, verts, owners, site, cfg.belt_angle_deg)

        self.model = m = spec.compile()
        self.data = mujoco.MjData(m)
        scale_joint_laws(m, cfg.joint_stiffness_scale)
        if cfg.stress_free_posture and self.posture_changes:
            shift_joint_laws(m, {probe.joint(j).name: dq for j, dq in self.posture_changes.items()})
        self.data.qpos[:] = qpos
        release_overlapping_head_chest(m, self.data)
        self.bind_restraints(m)
        self.bind_tongue(m, cfg.tongue_friction)
        self.bind_landmarks(m)

    def settle_key(self) -> dict:
        cfg = self.cfg
        return {"task": self.task_name, "model": file_hash(self.model_file), "rot": cfg.occupant_rotation_deg,
                "settle_ms": cfg.settle_ms, "dt": cfg.timestep, "c": cfg.settle_damping,
                "k": cfg.joint_stiffness_scale, "seat_mu": cfg.seat_friction, "back_mu": cfg.back_friction,
                "floor_mu": cfg.floor_friction, "belt_angle": cfg.belt_angle_deg, "offsets": cfg.offsets(),
                "stress_free": cfg.stress_free_posture, "version": 1}

    def after_settling(self, m, d) -> None:
        self.belt_params = belts.tighten(m, d, self.belt_ids, self.cfg.webbing, self.cfg.belt_slack)



def shift_joint_laws(model: mujoco.MjModel, changes: dict[str, float], infinite: float = 1e5) -> list[int]:
    """Make a new posture the joints' neutral one: the joint-law tendons (fixed tendons of one
    joint, ``<joint>_law<k>``) have their dead-band bounds moved by coef * angle change."""
    shifted = []
    for t in range(model.ntendon):
        if model.tendon_num[t] != 1 or model.wrap_type[model.tendon_adr[t]] != mujoco.mjtWrap.mjWRAP_JOINT:
            continue
        j = model.wrap_objid[model.tendon_adr[t]]
        name = model.joint(j).name
        if name in changes and model.tendon(t).name.startswith(name + "_law"):
            coef = model.wrap_prm[model.tendon_adr[t]]
            ls = model.tendon_lengthspring[t]
            for k in range(2):
                if abs(ls[k]) < infinite:
                    ls[k] += coef * changes[name]
            shifted.append(t)
    return shifted


load = loadcase.make_loader("rear_seat", Config, Scene, "rear-impact")
