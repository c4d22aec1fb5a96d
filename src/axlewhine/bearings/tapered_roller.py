"""Tapered roller bearing load-deflection and 5x5 stiffness (Lim & Singh type, sliced rollers).

Lim & Singh (1990, J. Sound Vib. 139(2)) rigid-ring model with one contact angle per row (the cup
angle alpha), rollers at psi_j = cage + 2 pi j / Z, and every roller cut into slices along its
cup contact line so that tilt and crowning give each slice its own approach.

DOF order (project convention, the bearing axis is local y): q = (x, y, z, th_x, th_z) of the
inner ring relative to the cup, at the load centre. eq 4.1 of the source writes the same matrix
with the axis as z; the rotation about the axis carries no stiffness and is left out.

Kinematics: a slice at mid-line distance u (canonical mounting, thrust_sense s = +1) touches the
cup at radius r = r_o - u sin(alpha) and axial position y = s (e + u cos(alpha)) from the load
centre (e = load_centre_offset); its contact normal is n = (cos a cos psi, s sin a, cos a sin psi).
The approach of the slice is linear in q,

    delta = a . q - g,   a = (cos a cos psi, s sin a, cos a sin psi, m sin psi, -m cos psi),
    m = s (e cos a - r_o sin a + u),

with the gap g = crown(u) + c_ax sin(alpha) (c_ax the bearing's axial internal clearance,
negative = preload). ``thrust_sense`` s = +1 means the cup takes the inner-ring thrust along +y.
The force the inner ring puts on the bearing is F = sum q_s a and the tangent stiffness
K = sum (dq_s/d delta) a a^T: symmetric by construction, the analytic Jacobian.

Flexible-ring model: the rings bend under the roller loads (:mod:`axlewhine.bearings.
flexible_ring`), w = C Q with C the Z x Z ring compliance between rollers, and every slice of
roller j approaches by delta - w_j. For each q the ring deflection is solved (convex energy,
Newton) and condensed out of the stiffness, K = K_qq - K_qw K_ww^-1 K_wq.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:  # pandas is imported by cage_sweep alone: the shaft-bearing jobs start without it
    import pandas as pd

from axlewhine.bearings.energy_newton import minimise_energy
from axlewhine.bearings.flexible_ring import ring_compliance_matrix
from axlewhine.bearings.geometry import TaperedRollerBearing
from axlewhine.bearings.roller_contact import (
    hertz_line_contact,
    roller_stiffness,
    slice_load,
    subsurface_von_mises,
    von_mises_peak,
)

#: Bearing models selectable by the ``bearings.model`` config string.
MODELS = ("rigid_ring", "flexible_ring")
#: Names of the five bearing DOFs, in order.
DOF_NAMES = ("x", "y", "z", "th_x", "th_z")


@dataclass(frozen=True, eq=False)
class MountedBearing:
    """A bearing with its contact model, mounting sense and clearance, ready to evaluate.

    Attributes
    ----------
    bearing : TaperedRollerBearing
        Geometry.
    model : str
        ``"rigid_ring"`` or ``"flexible_ring"``.
    thrust_sense : int
        +1 if the cup takes inner-ring thrust along +y, -1 along -y.
    axial_clearance : float
        Axial internal clearance of this bearing [m]; negative = preload.
    slice_stiffness : float
        Contact constant per slice [N m^(-10/9)].
    ring_stiffness : ndarray, shape (Z, Z), or None
        Inverse of the ring compliance matrix between the rollers [N/m] (flexible-ring model);
        None for rigid rings.
    """

    bearing: TaperedRollerBearing
    model: str
    thrust_sense: int
    axial_clearance: float
    slice_stiffness: float
    ring_stiffness: np.ndarray | None
    _arm: np.ndarray = field(repr=False)
    _gap: np.ndarray = field(repr=False)

    @property
    def largest_gap(self) -> float:
        """Largest slice gap (crown plus clearance) at zero displacement [m]."""
        return float(self._gap.max())

    @property
    def length_scale(self) -> float:
        """Cup raceway radius, the length that makes moments comparable to forces [m]."""
        return self.bearing.cup_raceway_radius


def mount_bearing(bearing: TaperedRollerBearing, model: str, thrust_sense: int,
                  axial_clearance: float, housing_youngs_modulus: float,
                  housing_poisson_ratio: float) -> MountedBearing:
    """Prepare a bearing for evaluation with the chosen contact model.

    Parameters
    ----------
    bearing : TaperedRollerBearing
        Geometry and material.
    model : str
        ``"rigid_ring"`` (Palmgren contacts, rigid rings) or ``"flexible_ring"`` (ring bending
        on the seats in series, see :mod:`axlewhine.bearings.flexible_ring`).
    thrust_sense : int
        +1 or -1, the direction of inner-ring thrust the cup carries.
    axial_clearance : float
        Axial internal clearance [m] (negative = preload).
    housing_youngs_modulus : float
        Housing modulus behind the cup [Pa] (flexible-ring model).
    housing_poisson_ratio : float
        Housing Poisson ratio [-] (flexible-ring model).

    Returns
    -------
    MountedBearing
    """
    if model not in MODELS:
        raise ValueError(f"bearings.model = {model!r}: expected one of {MODELS}")
    if thrust_sense not in (1, -1):
        raise ValueError(f"thrust_sense = {thrust_sense!r}: expected +1 or -1")
    if not np.isfinite(axial_clearance) or abs(axial_clearance) > 1e-3:
        raise ValueError(f"axial_clearance = {axial_clearance!r} m: expected |c| <= 1 mm")
    b = bearing
    u = b.slice_positions()
    alpha = b.cup_angle
    arm = thrust_sense * (b.load_centre_offset * np.cos(alpha) - b.cup_raceway_radius
                          * np.sin(alpha) + u)
    k_slice = roller_stiffness(b.roller_length, b.youngs_modulus, b.poisson_ratio) / b.slices
    ring = None
    if model == "flexible_ring":
        ring = np.linalg.inv(ring_compliance_matrix(b, housing_youngs_modulus,
                                                    housing_poisson_ratio))
    return MountedBearing(bearing=b, model=model, thrust_sense=int(thrust_sense),
                          axial_clearance=float(axial_clearance), slice_stiffness=k_slice,
                          ring_stiffness=ring, _arm=arm,
                          _gap=b.crown() + axial_clearance * np.sin(alpha))


def roller_angles(bearing: TaperedRollerBearing, cage_angle: float) -> np.ndarray:
    """Angular positions psi_j of the rollers for a cage angle [rad]."""
    return cage_angle + 2.0 * np.pi * np.arange(bearing.rollers) / bearing.rollers


def _directions(mb: MountedBearing, cage_angle: float) -> np.ndarray:
    """Slice direction vectors a, shape (5, Z, S)."""
    psi = roller_angles(mb.bearing, cage_angle)[:, None]
    c, s = np.cos(psi), np.sin(psi)
    ca, sa = np.cos(mb.bearing.cup_angle), np.sin(mb.bearing.cup_angle)
    shape = (mb.bearing.rollers, mb.bearing.slices)
    arm = mb._arm[None, :]
    return np.stack([np.broadcast_to(ca * c, shape), np.full(shape, mb.thrust_sense * sa),
                     np.broadcast_to(ca * s, shape), arm * s, -arm * c])


def _approach(mb: MountedBearing, q: np.ndarray, cage_angle: float):
    """Slice directions a (5, Z, S) and slice approaches delta = a . q - g (Z, S) [m]."""
    a = _directions(mb, cage_angle)
    return a, np.tensordot(np.asarray(q, dtype=float), a, axes=1) - mb._gap[None, :]


def _ring_deflection(mb: MountedBearing, delta: np.ndarray) -> np.ndarray:
    """Ring deflection w under each roller: minimum of contact + ring energy at fixed q.

    With slice approaches delta - w_j, the ring equilibrium C^-1 w = Q(w) is the minimum of the
    convex energy sum E_c(delta - w) + w^T C^-1 w / 2, found by Newton from w = 0.
    """
    kr, k = mb.ring_stiffness, mb.slice_stiffness

    def evaluate(w):
        load, tangent, energy = slice_load(delta - w[:, None], k)
        return (energy.sum() + 0.5 * w @ kr @ w, kr @ w - load.sum(axis=1),
                kr + np.diag(tangent.sum(axis=1)))

    scale = max(slice_load(delta, k)[0].sum(axis=1).max(), 1e-6)
    n = mb.bearing.rollers
    return minimise_energy(evaluate, np.zeros(n), np.full(n, scale), 1e-12, 50,
                           "flexible-ring deflection").x


def _slices(mb: MountedBearing, q: np.ndarray, cage_angle: float):
    """Slice directions, loads and tangents, the stored energy and the ring deflection."""
    a, delta = _approach(mb, q, cage_angle)
    if mb.ring_stiffness is None:
        load, tangent, energy = slice_load(delta, mb.slice_stiffness)
        return a, load, tangent, float(energy.sum()), None
    w = _ring_deflection(mb, delta)
    load, tangent, energy = slice_load(delta - w[:, None], mb.slice_stiffness)
    return a, load, tangent, float(energy.sum() + 0.5 * w @ mb.ring_stiffness @ w), w


@dataclass(frozen=True)
class BearingResponse:
    """Bearing force, stiffness and stored energy at one displacement.

    Attributes
    ----------
    force : ndarray, shape (5,)
        Load the inner ring puts on the bearing (Fx, Fy, Fz, Mx, Mz) [N, N m].
    stiffness : ndarray, shape (5, 5)
        Analytic tangent stiffness dF/dq [N/m, N/rad, N m/rad].
    energy : float
        Stored elastic energy [J].
    """

    force: np.ndarray
    stiffness: np.ndarray
    energy: float


def bearing_response(mb: MountedBearing, q: np.ndarray, cage_angle: float = 0.0) -> BearingResponse:
    """Force and analytic stiffness of the bearing at inner-ring displacement q.

    Parameters
    ----------
    mb : MountedBearing
        Bearing.
    q : ndarray, shape (5,)
        Inner-ring displacement (x, y, z, th_x, th_z) [m, rad].
    cage_angle : float
        Cage angle [rad].

    Returns
    -------
    BearingResponse
    """
    a, load, tangent, energy, ring = _slices(mb, q, cage_angle)
    force = np.einsum("izs,zs->i", a, load)
    stiffness = np.einsum("izs,jzs,zs->ij", a, a, tangent)
    if ring is not None:
        # condense the ring deflections: K = K_qq - K_qw (K_ww)^-1 K_wq
        coupling = np.einsum("izs,zs->iz", a, tangent)
        k_ww = mb.ring_stiffness + np.diag(tangent.sum(axis=1))
        stiffness -= coupling @ np.linalg.solve(k_ww, coupling.T)
    return BearingResponse(force=force, stiffness=stiffness, energy=energy)


def central_difference_stiffness(mb: MountedBearing, q0: np.ndarray, cage_angle: float = 0.0,
                                 step: float | None = None) -> np.ndarray:
    """5x5 stiffness by second-order central differences (eq 4.3), one DOF at a time.

    Parameters
    ----------
    mb : MountedBearing
        Bearing.
    q0 : ndarray, shape (5,)
        Operating displacement [m, rad].
    cage_angle : float
        Cage angle [rad].
    step : float, optional
        Translation perturbation [m]; rotations use step / cup raceway radius [rad]. By default
        a tenth of the smallest positive slice approach, within [1e-11, 1e-8] m: the slice law's
        tangent grows as delta^(1/9) from contact onset, so a difference straddling the onset of
        a barely touching slice is inaccurate.

    Returns
    -------
    ndarray, shape (5, 5)
        K[:, j] = (F(q0 + h e_j) - F(q0 - h e_j)) / (2 h) [N/m, N/rad, N m/rad].
    """
    q0 = np.asarray(q0, dtype=float)
    if step is None:
        _, delta = _approach(mb, q0, cage_angle)
        touching = delta[delta > 0.0]
        step = float(np.clip(0.1 * touching.min(), 1e-11, 1e-8)) if touching.size else 1e-8
    if not step > 0.0:
        raise ValueError(f"step = {step!r} m: expected > 0")
    steps = np.array([step] * 3 + [step / mb.length_scale] * 2)
    k = np.empty((5, 5))
    for j, h in enumerate(steps):
        dq = np.zeros(5)
        dq[j] = h
        k[:, j] = (bearing_response(mb, q0 + dq, cage_angle).force
                   - bearing_response(mb, q0 - dq, cage_angle).force) / (2.0 * h)
    return k


@dataclass(frozen=True)
class BearingEquilibrium:
    """Inner-ring equilibrium of one bearing under a given load.

    Attributes
    ----------
    displacement : ndarray, shape (5,)
        q0 [m, rad].
    force : ndarray, shape (5,)
        Bearing force at q0, equal to the applied load [N, N m].
    stiffness : ndarray, shape (5, 5)
        Analytic 5x5 stiffness at q0.
    iterations : int
        Newton iterations [-].
    """

    displacement: np.ndarray
    force: np.ndarray
    stiffness: np.ndarray
    iterations: int


def solve_bearing_equilibrium(mb: MountedBearing, load: np.ndarray, cage_angle: float = 0.0,
                              tol: float = 1e-11, max_iter: int = 60) -> BearingEquilibrium:
    """Inner-ring displacement at which the bearing carries the load (Newton, line search).

    Parameters
    ----------
    mb : MountedBearing
        Bearing.
    load : ndarray, shape (5,)
        Load on the inner ring (Fx, Fy, Fz, Mx, Mz) [N, N m]; a single tapered bearing needs an
        axial component along its thrust sense.
    cage_angle : float
        Cage angle [rad].
    tol : float
        Residual tolerance relative to the load magnitude [-].
    max_iter : int
        Maximum Newton iterations [-].

    Returns
    -------
    BearingEquilibrium

    Raises
    ------
    ValueError
        If the load has no axial component along the thrust sense (no single-bearing equilibrium).
    RuntimeError
        If Newton does not converge.
    """
    load = np.asarray(load, dtype=float)
    if load.shape != (5,):
        raise ValueError(f"load shape {load.shape}: expected (5,) = (Fx, Fy, Fz, Mx, Mz)")
    b = mb.bearing
    axial = mb.thrust_sense * load[1]
    if b.cup_angle == 0.0 or axial <= 0.0:
        raise ValueError(f"load Fy = {load[1]!r} N, cup angle {b.cup_angle!r} rad: a single "
                         f"tapered bearing needs thrust along its sense {mb.thrust_sense:+d}")
    sin_a = np.sin(b.cup_angle)
    k_roller = mb.slice_stiffness * b.slices
    approach = (np.hypot(axial, np.linalg.norm(load[[0, 2]])) / (b.rollers * k_roller * sin_a)) ** 0.9
    x0 = np.zeros(5)
    x0[1] = mb.thrust_sense * (approach + mb.largest_gap) / sin_a
    scale = np.linalg.norm(load[:3]) + np.linalg.norm(load[3:]) / mb.length_scale
    residual_scale = scale * np.array([1.0, 1.0, 1.0, mb.length_scale, mb.length_scale])

    def evaluate(q):
        r = bearing_response(mb, q, cage_angle)
        return r.energy - load @ q, r.force - load, r.stiffness

    res = minimise_energy(evaluate, x0, residual_scale, tol, max_iter,
                          f"bearing equilibrium under load {load.tolist()}")
    return BearingEquilibrium(displacement=res.x, force=res.gradient + load,
                              stiffness=res.hessian, iterations=res.iterations)


@dataclass(frozen=True)
class RollerStress:
    """Roller loads and the Hertz stresses of the most loaded roller.

    Attributes
    ----------
    roller_loads : ndarray, shape (Z,)
        Normal load of each roller [N].
    loaded_rollers : int
        Number of rollers carrying load [-].
    max_pressure : float
        Peak Hertz pressure over all slices and both contacts [Pa].
    max_von_mises : float
        Peak subsurface von Mises stress [Pa].
    """

    roller_loads: np.ndarray
    loaded_rollers: int
    max_pressure: float
    max_von_mises: float


def _slice_contacts(mb: MountedBearing, q: np.ndarray, cage_angle: float
                    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Load per length of every roller slice (Z, n_s) [N/m] and the effective normal-section
    radii of the cone (inner) and cup (outer) contacts per slice (n_s,) [m]."""
    b = mb.bearing
    _, load, _, _, _ = _slices(mb, q, cage_angle)
    u = b.slice_positions()
    gamma, alpha, alpha_i = b.roller_half_angle, b.cup_angle, b.cone_angle
    roller = (b.roller_mean_radius - u * np.tan(gamma)) / np.cos(gamma)
    cup = (b.cup_raceway_radius - u * np.sin(alpha)) / np.cos(alpha)
    cone = (b.cone_raceway_radius - u * np.sin(alpha_i)) / np.cos(alpha_i)
    return (load / (b.roller_length / b.slices), 1.0 / (1.0 / roller + 1.0 / cone),
            1.0 / (1.0 / roller - 1.0 / cup))


@dataclass(frozen=True)
class RollerStressField:
    """Subsurface von Mises field of the most loaded roller's cone contact (it governs).

    Attributes
    ----------
    roller : int
        Index of the most loaded roller [-].
    positions : ndarray, shape (n_s,)
        Slice centres along the contact line from the roller middle [m].
    depths : ndarray, shape (n_z,)
        Depths below the raceway surface [m].
    von_mises : ndarray, shape (n_s, n_z)
        sigma_vM on each slice's symmetry axis [Pa].
    peak_pressure, half_width : ndarray, shape (n_s,)
        Hertz p0 [Pa] and half-width b [m] of each slice.
    """

    roller: int
    positions: np.ndarray
    depths: np.ndarray
    von_mises: np.ndarray
    peak_pressure: np.ndarray
    half_width: np.ndarray


def roller_stress_field(mb: MountedBearing, q: np.ndarray, depths: np.ndarray,
                        cage_angle: float = 0.0) -> RollerStressField:
    """Von Mises field under the most loaded roller along the roller and in depth (Fig 4.7).

    Parameters
    ----------
    mb : MountedBearing
        Bearing.
    q : ndarray, shape (5,)
        Inner-ring displacement [m, rad].
    depths : ndarray, shape (n_z,)
        Depths below the cone raceway [m].
    cage_angle : float
        Cage angle [rad].

    Returns
    -------
    RollerStressField
    """
    b = mb.bearing
    per_length, inner, _ = _slice_contacts(mb, q, cage_angle)
    j = int(np.argmax(per_length.sum(axis=1)))
    p0, half = hertz_line_contact(per_length[j], inner, b.youngs_modulus, b.poisson_ratio)
    depths = np.asarray(depths, dtype=float)
    return RollerStressField(j, b.slice_positions(), depths,
                             subsurface_von_mises(p0, half, depths, b.poisson_ratio), p0, half)


def roller_stress(mb: MountedBearing, q: np.ndarray, cage_angle: float = 0.0) -> RollerStress:
    """Roller loads and peak Hertz line-contact stresses at displacement q.

    Each slice is a Hertz line contact with load per length q_s / w against the cone (convex)
    and the cup (concave), with normal-section radii r/cos(angle) of the roller cone and of both
    raceways at the slice; the cone contact has the smaller radius and governs.

    Parameters
    ----------
    mb : MountedBearing
        Bearing.
    q : ndarray, shape (5,)
        Inner-ring displacement [m, rad].
    cage_angle : float
        Cage angle [rad].

    Returns
    -------
    RollerStress
    """
    b = mb.bearing
    per_length, inner, outer = _slice_contacts(mb, q, cage_angle)
    load = per_length * (b.roller_length / b.slices)
    p_inner, _ = hertz_line_contact(per_length, inner[None, :], b.youngs_modulus, b.poisson_ratio)
    p_outer, _ = hertz_line_contact(per_length, outer[None, :], b.youngs_modulus, b.poisson_ratio)
    p_max = float(max(p_inner.max(), p_outer.max()))
    roller_loads = load.sum(axis=1)
    ratio, _ = von_mises_peak(b.poisson_ratio)
    return RollerStress(roller_loads=roller_loads,
                        loaded_rollers=int(np.count_nonzero(roller_loads > 0.0)),
                        max_pressure=p_max, max_von_mises=ratio * p_max)


def cage_positions(bearing: TaperedRollerBearing, periods: int, steps_per_period: int) -> np.ndarray:
    """Cage angles over whole roller-pass periods (2 pi / Z each), endpoint excluded [rad]."""
    if periods < 1 or steps_per_period < 1:
        raise ValueError(f"periods = {periods}, steps_per_period = {steps_per_period}: "
                         "expected both >= 1")
    n = periods * steps_per_period
    return np.arange(n) / steps_per_period * 2.0 * np.pi / bearing.rollers


def state_row(mb: MountedBearing, q: np.ndarray, cage_angle: float) -> dict[str, float]:
    """One table row: diagonal stiffness, loaded rollers and peak stresses at a state.

    Parameters
    ----------
    mb : MountedBearing
        Bearing.
    q : ndarray, shape (5,)
        Inner-ring displacement [m, rad].
    cage_angle : float
        Cage angle [rad].

    Returns
    -------
    dict
        ``k_x, k_y, k_z, k_th_x, k_th_z`` [N/m, N m/rad], ``loaded_rollers``,
        ``max_pressure`` and ``max_von_mises`` [Pa], ``max_roller_load`` [N].
    """
    k = bearing_response(mb, q, cage_angle).stiffness
    st = roller_stress(mb, q, cage_angle)
    row = {f"k_{n}": float(k[i, i]) for i, n in enumerate(DOF_NAMES)}
    row.update(loaded_rollers=st.loaded_rollers, max_roller_load=float(st.roller_loads.max()),
               max_pressure=st.max_pressure, max_von_mises=st.max_von_mises)
    return row


def cage_sweep(mb: MountedBearing, load: np.ndarray, periods: int = 2,
               steps_per_period: int = 21) -> pd.DataFrame:
    """Stiffness and contact state of one bearing under a fixed load as the cage turns.

    Parameters
    ----------
    mb : MountedBearing
        Bearing.
    load : ndarray, shape (5,)
        Load on the inner ring [N, N m].
    periods : int
        Roller-pass periods [-].
    steps_per_period : int
        Steps per period [-].

    Returns
    -------
    pandas.DataFrame
        One row per cage position: ``period_fraction`` [-], ``cage_angle`` [rad], and the
        columns of :func:`state_row`.
    """
    import pandas as pd

    rows = []
    for k, cage in enumerate(cage_positions(mb.bearing, periods, steps_per_period)):
        q = solve_bearing_equilibrium(mb, load, cage).displacement
        rows.append({"period_fraction": k / steps_per_period, "cage_angle": float(cage),
                     **state_row(mb, q, cage)})
    return pd.DataFrame(rows)
