"""Warp kernels of the GPU engine (imported only when MuJoCo Warp is installed)."""

import warp as wp


@wp.kernel
def restraint_ctrl(ten_length: wp.array2d(dtype=float), ten_velocity: wp.array2d(dtype=float),
                   tendon: wp.array(dtype=int), actuator: wp.array(dtype=int), rest: wp.array2d(dtype=float),
                   tension_only: wp.array(dtype=int), gain: wp.array2d(dtype=float),
                   end_force: wp.array2d(dtype=float), end_deflection: wp.array2d(dtype=float),
                   end_points: wp.array(dtype=int), lead: float, ctrl: wp.array2d(dtype=float)):
    """``tasks.belts.restraint_ctrl`` for every world: minus each restraint's elongation, or for a
    restraint with an end compliance (``end_points`` > 0 points of force and deflection) minus its
    series force over its gain (``tasks.belts.series_force``); from the tendon lengths
    extrapolated by ``lead`` seconds (a Warp step leaves the lengths its forward pass computed,
    one step old: lead = dt; after a forward pass: lead = 0)."""
    w, i = wp.tid()
    t = tendon[i]
    e = ten_length[w, t] + ten_velocity[w, t] * lead - rest[w, i]
    if tension_only[i] != 0:
        e = wp.max(e, 0.0)
    c = -e
    npt = end_points[i]
    k = gain[w, i]
    if npt > 1 and k > 0.0:
        force = float(0.0)
        if e > 0.0:
            last = npt - 1
            x_last = end_force[i, last] / k + end_deflection[i, last]
            force = end_force[i, last] + k * (e - x_last)  # beyond the last point: the end rigid
            done = int(0)
            for j in range(1, npt):
                x0 = end_force[i, j - 1] / k + end_deflection[i, j - 1]
                x1 = end_force[i, j] / k + end_deflection[i, j]
                if done == 0 and e <= x1:
                    force = end_force[i, j - 1] + (end_force[i, j] - end_force[i, j - 1]) * (e - x0) / (x1 - x0)
                    done = 1
        c = -force / k
    ctrl[w, actuator[i]] = c


@wp.kernel
def joint_laws(qpos: wp.array2d(dtype=float), joint: wp.array(dtype=int), qpos_adr: wp.array(dtype=int),
               dof_adr: wp.array(dtype=int), breaks: wp.array3d(dtype=float), slope: wp.array3d(dtype=float),
               offset: wp.array3d(dtype=float), metric: wp.array3d(dtype=float),
               qfrc_applied: wp.array2d(dtype=float), jnt_stiffness: wp.array2d(dtype=float),
               qpos_spring: wp.array2d(dtype=float)):
    """``law_tables.LawTables`` for every world and law joint, before a step: the law's force
    as ``qfrc_applied``, and a joint spring of the law's metric stiffness resting at the joint's
    coordinate now (no force; the discrete integrator's implicit term). Tables with one world
    are shared by all."""
    w, j = wp.tid()
    tw = w % breaks.shape[0]
    qa = qpos_adr[j]
    q = qpos[w, qa]
    seg = int(0)
    for b in range(breaks.shape[2]):
        if breaks[tw, j, b] <= q:
            seg = b + 1
    qfrc_applied[w, dof_adr[j]] = slope[tw, j, seg] * q + offset[tw, j, seg]
    jnt_stiffness[w, joint[j]] = metric[tw, j, seg]
    qpos_spring[w, qa] = q


@wp.kernel
def gravity_at_step(step: wp.array(dtype=int), table: wp.array2d(dtype=wp.vec3), gravity: wp.array(dtype=wp.vec3)):
    """Each world's gravity (the buck loading) for the step the counter points at: row
    ``step[0]`` of the (nstep, nworld) table, the last row past its end."""
    w = wp.tid()
    k = wp.min(step[0], table.shape[0] - 1)
    gravity[w] = table[k, w]


@wp.kernel
def count_step(step: wp.array(dtype=int)):
    """One more step taken (the device-side counter the gravity table is read at)."""
    step[0] = step[0] + 1
