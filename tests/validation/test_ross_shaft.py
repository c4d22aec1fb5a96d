"""Propeller shaft whirl frequencies against ROSS, an independent rotordynamics program.

ROSS (ross-rotordynamics 2.3, Timbó et al., "ROSS - Rotordynamic Open Source Software",
J. Open Source Softw. 5(48) 2120, 2020) assembles its own 6-DOF-per-node Timoshenko shaft
elements (Genta's formulation, Cowper shear coefficient) and solves the gyroscopic eigenproblem
by ARPACK (its state matrix and solver are used here). Same shaft: the two sections of config
``propeller_shaft`` in 0.05 m elements, both ends on the universal-joint stiffness to ground in
both lateral directions. Tolerance 1 % on the first four whirl frequencies at 0 and 3000 rpm
(issue 6); both must split the pairs at speed.
"""

import warnings
from pathlib import Path

import numpy as np
import pytest
import yaml

from axlewhine.case.propeller_shaft import tube_sections
from axlewhine.shafts.propeller import assemble_propeller_shaft
from axlewhine.shafts.whirl import whirl_modes

try:  # test-only dependency: import errors of any kind (plotly 7 breaks ross 2.3) mean skip
    with warnings.catch_warnings():  # ross's ccp dependency warns that REFPROP is absent
        warnings.simplefilter("ignore", UserWarning)
        import ross
except Exception as exc:  # noqa: BLE001
    pytest.skip(f"ross-rotordynamics not importable ({type(exc).__name__}: {exc}); install "
                "ross-rotordynamics 2.3 with plotly < 7", allow_module_level=True)

CONFIG = Path(__file__).resolve().parents[2] / "config" / "config.yaml"
ELEMENT_LENGTH = 0.05


def shaft_config():
    return yaml.safe_load(CONFIG.read_text())["propeller_shaft"]


def ross_rotor(sections, k):
    steel = {}
    elements = []
    for s in sections:
        key = (s["density"], s["youngs_modulus"], s["poisson_ratio"])
        steel.setdefault(key, ross.Material(name=f"steel{len(steel)}", rho=s["density"],
                                            E=s["youngs_modulus"], Poisson=s["poisson_ratio"]))
        n_el = int(np.ceil(s["length"] / ELEMENT_LENGTH - 1e-9))
        od = 2 * s["outer_radius"]
        elements += [ross.ShaftElement(L=s["length"] / n_el, idl=od - 2 * s["wall_thickness"],
                                       odl=od, material=steel[key]) for _ in range(n_el)]
    bearings = [ross.BearingElement(n=0, kxx=k, kyy=k, cxx=0.0),
                ross.BearingElement(n=len(elements), kxx=k, kyy=k, cxx=0.0)]
    return ross.Rotor(elements, bearing_elements=bearings)


def ross_whirl_hz(rotor, rpm, n_modes):
    """Lowest lateral damped frequencies [Hz] from ROSS's own state matrix and ARPACK solve.

    ``Rotor._eigen`` is the eigen-solution that ``Rotor.run_modal`` wraps (ross 2.3); the public
    call also JIT-compiles orbit plotting code for ~30 s, which this check does not need.
    Lateral modes: most of the displacement in x, y, alpha, beta (ROSS node DOF order x, y, z,
    alpha, beta, theta), which drops the axial and torsional roots.
    """
    values, vectors = rotor._eigen(rpm * np.pi / 30, num_modes=4 * n_modes, sparse=True)
    shapes = np.abs(vectors[:rotor.ndof]) ** 2
    lateral_dof = np.isin(np.arange(rotor.ndof) % 6, [0, 1, 3, 4])
    lateral = shapes[lateral_dof].sum(axis=0) > 0.5 * shapes.sum(axis=0)
    keep = lateral & (values.imag > 0)
    return np.sort(values.imag[keep])[:n_modes] / (2 * np.pi)


@pytest.mark.slow  # ~10-20 s: ross import and its first ARPACK call
@pytest.mark.parametrize("rpm", [0.0, 3000.0])
def test_first_four_whirl_frequencies_match_ross(rpm):
    cfg = shaft_config()
    k = cfg["coupling_stiffness"]
    shaft = assemble_propeller_shaft(tube_sections(cfg["sections"]), max_element_length=ELEMENT_LENGTH,
                           joint_stiffness=k, far_end_stiffness=k)
    nodes = np.arange(shaft.n_nodes)
    ours = whirl_modes(shaft.M, shaft.K, shaft.G, rpm * np.pi / 30, 4 * nodes, 4 * nodes + 1,
                       n_modes=4)
    theirs = ross_whirl_hz(ross_rotor(cfg["sections"], k), rpm, 4)
    np.testing.assert_allclose(ours.frequencies_hz, theirs, rtol=1e-2)
    assert 100.0 < theirs[0] < 2000.0  # a bending mode, not a rigid or torsional root
    if rpm > 0:  # gyroscopic split: backward below forward in each pair, in both programs
        np.testing.assert_array_equal(ours.whirl, [-1, 1, -1, 1])
        assert np.all(theirs[1::2] - theirs[0::2] > 0.1)
