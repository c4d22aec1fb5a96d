"""Dense Galerkin matrices of the Helmholtz boundary operators on P1, in one fused, cached pass.

Why: bempp-cl's numba assembler evaluates the single-layer (V), double-layer (K), adjoint
double-layer (K') and hypersingular [W] operators in four separate passes over all element
pairs, and its kernels take bempp's jitclass grid data, which numba cannot cache on disk, so
every process pays ~80-120 s of JIT compilation. This module computes the *regular* part (pairs
of elements sharing no vertex) of V, K and W in one pass, sharing r and e^{ikr} between them:

    V_ij = int int G phi_i phi_j,   K_ij = int int dG/dn_y phi_i phi_j,
    W_ij = int int G [curl phi_i . curl phi_j - k^2 (n_x . n_y) phi_i phi_j],

with G = e^{ikr} / (4 pi r) (bempp-cl's operator definitions, e^{-i w t}). With identical P1
trial and test spaces the adjoint double layer is K' = K^T (swap x and y), so it is not
assembled. For P1 the surface curls are constant per element, so W costs one extra product per
element pair. With the same space and rule on both sides each unordered element pair is
integrated once (issue 22): V and W are symmetric (V = A + A^T with A the pairs' blocks in one
order), and the pair's K block in the other order uses the same r and e^{ikr} with the normal of
the other element and d = x - y, added to K transposed. The singular part (pairs sharing a
vertex: coincident, edge and vertex adjacent) uses bempp-cl's Duffy quadrature rules with the
kernels evaluated here. All kernels are plain-array numba functions with ``cache=True``:
compiled once per machine (NUMBA_CACHE_DIR), then loaded.

Quadrature: bempp-cl's Gauss rule of order ``near_order`` (its default, 4: six points) for pairs
whose centroids are closer than ``near_factor`` element diameters, and of order ``far_order``
for the rest, where the integrand is smooth on the scale of one element. With
``far_order = near_order`` the result equals bempp-cl's to rounding (tested).
"""

from __future__ import annotations

from dataclasses import dataclass

import numba
import numpy as np
import scipy.sparse

#: Gauss rule orders (bempp-cl's triangle rules) for near and far element pairs, and the
#: centroid distance, in element diameters, below which a pair counts as near.
NEAR_ORDER = 4
FAR_ORDER = 2
NEAR_FACTOR = 3.0
#: Rows, as a fraction of the matrix size, of the buffer that holds the swapped element pairs'
#: double-layer blocks of one run of elements (see `regular_part`).
SWAP_ROWS_FRACTION = 0.125


@dataclass(frozen=True)
class HelmholtzMatrices:
    """Galerkin matrices of the Helmholtz operators on one P1 space (bempp-cl conventions).

    Attributes
    ----------
    single : numpy.ndarray
        V, shape (n, n), complex, in m (per unit density; bempp-cl units).
    double : numpy.ndarray
        K, shape (n, n), complex, dimensionless.
    hypersingular : numpy.ndarray
        W, shape (n, n), complex, in 1/m.
    mass : scipy.sparse.csr_matrix
        P1 mass matrix M, shape (n, n), in m^2.
    """

    single: np.ndarray
    double: np.ndarray
    hypersingular: np.ndarray
    mass: scipy.sparse.csr_matrix


def p1_geometry(vertices: np.ndarray, triangles: np.ndarray) -> dict:
    """Element corners, normals, areas and surface curls of a P1 space on a triangle mesh.

    The P1 DOFs are the vertices (global DOF i = vertex i), as in bempp-cl's P1 space.

    Parameters
    ----------
    vertices : numpy.ndarray
        Shape (n, 3), in m.
    triangles : numpy.ndarray
        Shape (m, 3), vertex indices, normals (b - a) x (c - a) outward.

    Returns
    -------
    dict
        ``corners`` (m, 3, 3) [m], ``normals`` (m, 3), ``areas`` (m,) [m^2], ``curls`` (m, 3, 3)
        (curl of local basis a at row a) [1/m], ``elements`` (m, 3), ``diameters`` (m,) [m].
    """
    elements = np.ascontiguousarray(triangles, dtype=np.int64)
    corners = np.ascontiguousarray(np.asarray(vertices, dtype=float)[elements])
    e1, e2 = corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]
    cross = np.cross(e1, e2)
    two_area = np.linalg.norm(cross, axis=1)
    normals = cross / two_area[:, None]
    # gradients of the barycentric basis: grad phi_a = n x (opposite edge) / (2 A), curl = n x grad
    opposite = np.stack(
        [corners[:, 2] - corners[:, 1], corners[:, 0] - corners[:, 2], corners[:, 1] - corners[:, 0]], axis=1
    )
    grads = np.cross(normals[:, None, :], opposite) / two_area[:, None, None]
    curls = np.cross(normals[:, None, :], grads)
    return {
        "corners": corners,
        "normals": normals,
        "areas": 0.5 * two_area,
        "curls": np.ascontiguousarray(curls),
        "elements": elements,
        "diameters": np.max(np.linalg.norm(opposite, axis=2), axis=1),
    }


def element_adjacency(triangles: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Edge- and vertex-adjacent element pairs in bempp-cl's layout (both orders of each pair).

    Parameters
    ----------
    triangles : numpy.ndarray
        Shape (m, 3), vertex indices.

    Returns
    -------
    edge : numpy.ndarray
        Shape (6, n_edge_pairs): elements e0, e1, the local indices in e0 of the two shared
        vertices, then their local indices in e1 (ordered so that the latter ascend).
    vertex : numpy.ndarray
        Shape (4, n_vertex_pairs): elements e0, e1, the local index of the shared vertex in each.
    """
    tri = np.asarray(triangles, dtype=np.int64)
    m = len(tri)
    incidence = scipy.sparse.csr_matrix((np.ones(3 * m), (np.repeat(np.arange(m), 3), tri.ravel())))
    shared = (incidence @ incidence.T).tocoo()
    out = []
    for count in (2, 1):
        keep = shared.data == count
        e0, e1 = shared.row[keep], shared.col[keep]
        order = np.lexsort((e1, e0))
        e0, e1 = e0[order], e1[order]
        equal = tri[e0][:, :, None] == tri[e1][:, None, :]
        _, i, j = np.nonzero(equal)  # row-major: ascending local index in e0 per pair
        i, j = i.reshape(-1, count), j.reshape(-1, count)
        if count == 2:
            swap = j[:, 1] < j[:, 0]
            i[swap], j[swap] = i[swap][:, ::-1], j[swap][:, ::-1]
        out.append(np.vstack([e0, e1, i.T, j.T]).astype(np.int32))
    return out[0], out[1]


def element_colours(triangles: np.ndarray) -> list[np.ndarray]:
    """Greedy colouring of the elements: no two elements of one colour share a vertex.

    Parameters
    ----------
    triangles : numpy.ndarray
        Shape (m, 3), vertex indices.

    Returns
    -------
    list of numpy.ndarray
        Element indices of each colour (int64).
    """
    tri = np.asarray(triangles, dtype=np.int64)
    vertex_colours = [set() for _ in range(int(tri.max()) + 1)]
    colour = np.empty(len(tri), dtype=np.int64)
    for e, (a, b, c) in enumerate(tri):
        used = vertex_colours[a] | vertex_colours[b] | vertex_colours[c]
        k = 0
        while k in used:
            k += 1
        colour[e] = k
        for v in (a, b, c):
            vertex_colours[v].add(k)
    return [np.flatnonzero(colour == k) for k in range(int(colour.max()) + 1)]


def p1_mass(geometry: dict, n_dofs: int) -> scipy.sparse.csr_matrix:
    """Exact P1 mass matrix, M_e = A_e / 12 (1 + delta_ab) per element.

    Parameters
    ----------
    geometry : dict
        From `p1_geometry`.
    n_dofs : int
        Number of global P1 DOFs.

    Returns
    -------
    scipy.sparse.csr_matrix
        M [m^2], shape (n_dofs, n_dofs).
    """
    local = (np.ones((3, 3)) + np.eye(3)) / 12.0
    tri = geometry["elements"]
    vals = geometry["areas"][:, None, None] * local[None]
    rows = np.broadcast_to(tri[:, :, None], vals.shape)
    cols = np.broadcast_to(tri[:, None, :], vals.shape)
    return scipy.sparse.csr_matrix((vals.ravel(), (rows.ravel(), cols.ravel())), shape=(n_dofs, n_dofs))


def _rule(order: int) -> tuple[np.ndarray, np.ndarray]:
    """bempp-cl's Gauss rule on the reference triangle: P1 basis values (nq, 3), weights (nq,)."""
    from bempp_cl.api.integration import triangle_gauss

    (s, t), w = triangle_gauss.rule(order)
    return np.ascontiguousarray(np.stack([1.0 - s - t, s, t], axis=1)), np.ascontiguousarray(w, dtype=float)


@numba.njit(parallel=True, cache=True, fastmath=True, error_model="numpy")
def _regular_kernel(
    test_elements, near_x, near_jw, far_x, far_jw, near_phi, far_phi, normals, curls, centroids,
    near_dist2, elements, k, swap_rows, single, double, double_swapped, hyper,
):  # pragma: no cover - compiled
    """Add the regular part of V, K, W of each unordered pair {i, j} once, i from one colour.

    Element i pairs with j = i + 1 ... i + m/2 (mod m; the pairs at exactly m/2 only from the
    lower i), so every unordered pair is visited once and every i does the same work. Only
    element i's rows are written (no two elements of a colour share one): the pair's blocks of
    V and W go to (rows of i, columns of j), to be completed by V = A + A^T; K's block with the
    normal of j to ``double``, and the swapped pair's K block (normal of i, d = x - y) to
    ``double_swapped[swap_rows[row of i], column of j]``, to be added to K transposed.
    """
    n_elem = normals.shape[0]
    half = n_elem // 2
    inv4pi = 1.0 / (4.0 * np.pi)
    k2 = k * k
    for it in numba.prange(test_elements.shape[0]):
        i = test_elements[it]
        sl = np.zeros((3, 3), dtype=np.complex128)
        dl = np.zeros((3, 3), dtype=np.complex128)
        ds = np.zeros((3, 3), dtype=np.complex128)
        ub = np.zeros(3, dtype=np.complex128)
        vb = np.zeros(3, dtype=np.complex128)
        wb = np.zeros(3, dtype=np.complex128)
        ni0, ni1, ni2 = normals[i, 0], normals[i, 1], normals[i, 2]
        for offset in range(1, half + 1):
            if 2 * offset == n_elem and i >= half:
                continue
            j = i + offset
            if j >= n_elem:
                j -= n_elem
            if (elements[i, 0] == elements[j, 0] or elements[i, 0] == elements[j, 1] or elements[i, 0] == elements[j, 2]
                    or elements[i, 1] == elements[j, 0] or elements[i, 1] == elements[j, 1]
                    or elements[i, 1] == elements[j, 2]
                    or elements[i, 2] == elements[j, 0] or elements[i, 2] == elements[j, 1]
                    or elements[i, 2] == elements[j, 2]):
                continue
            dc = 0.0
            for c in range(3):
                dc += (centroids[i, c] - centroids[j, c]) ** 2
            if dc < near_dist2[i] + near_dist2[j]:
                xs, jws, phis = near_x, near_jw, near_phi
            else:
                xs, jws, phis = far_x, far_jw, far_phi
            nq = phis.shape[0]
            nj0, nj1, nj2 = normals[j, 0], normals[j, 1], normals[j, 2]
            gsum = 0.0 + 0.0j
            for a in range(3):
                for b in range(3):
                    sl[a, b] = 0.0
                    dl[a, b] = 0.0
                    ds[a, b] = 0.0
            for p in range(nq):
                for b in range(3):
                    ub[b] = 0.0
                    vb[b] = 0.0
                    wb[b] = 0.0
                x0, x1, x2 = xs[i, p, 0], xs[i, p, 1], xs[i, p, 2]
                wp = jws[i, p]
                for q in range(nq):
                    d0 = xs[j, q, 0] - x0
                    d1 = xs[j, q, 1] - x1
                    d2 = xs[j, q, 2] - x2
                    r2 = d0 * d0 + d1 * d1 + d2 * d2
                    r = np.sqrt(r2)
                    kr = k * r
                    g = (np.cos(kr) + 1j * np.sin(kr)) * (wp * jws[j, q] * inv4pi / r)
                    e = g * (1j * kr - 1.0) / r2
                    d = e * (d0 * nj0 + d1 * nj1 + d2 * nj2)
                    dsw = -e * (d0 * ni0 + d1 * ni1 + d2 * ni2)
                    gsum += g
                    for b in range(3):
                        ub[b] += phis[q, b] * g
                        vb[b] += phis[q, b] * d
                        wb[b] += phis[q, b] * dsw
                for a in range(3):
                    for b in range(3):
                        sl[a, b] += phis[p, a] * ub[b]
                        dl[a, b] += phis[p, a] * vb[b]
                        ds[a, b] += phis[p, a] * wb[b]
            nn = ni0 * nj0 + ni1 * nj1 + ni2 * nj2
            for a in range(3):
                row = elements[i, a]
                srow = swap_rows[row]
                for b in range(3):
                    cc = (curls[i, a, 0] * curls[j, b, 0] + curls[i, a, 1] * curls[j, b, 1]
                          + curls[i, a, 2] * curls[j, b, 2])
                    col = elements[j, b]
                    single[row, col] += sl[a, b]
                    double[row, col] += dl[a, b]
                    double_swapped[srow, col] += ds[a, b]
                    hyper[row, col] += cc * gsum - k2 * nn * sl[a, b]


@numba.njit(cache=True)
def _add_own_transpose(matrix, block=64):  # pragma: no cover - compiled
    """matrix <- matrix + matrix^T in place, block by block (no n x n temporary)."""
    n = matrix.shape[0]
    for r0 in range(0, n, block):
        for c0 in range(r0, n, block):
            for r in range(r0, min(r0 + block, n)):
                for c in range(max(c0, r), min(c0 + block, n)):
                    s = matrix[r, c] + matrix[c, r]
                    matrix[r, c] = s
                    matrix[c, r] = s


@numba.njit(cache=True)
def _add_transposed_rows(matrix, rows, columns):  # pragma: no cover - compiled
    """matrix[:, columns[l]] += rows[l, :] for each l (the rows added as columns)."""
    for r in range(matrix.shape[0]):
        for row in range(columns.shape[0]):
            matrix[r, columns[row]] += rows[row, r]


def element_chunks(triangles: np.ndarray, max_vertices: int) -> list[np.ndarray]:
    """Consecutive runs of elements, each touching at most ``max_vertices`` distinct vertices.

    Parameters
    ----------
    triangles : numpy.ndarray
        Shape (m, 3), vertex indices.
    max_vertices : int
        Cap on the distinct vertices of a run (>= 3).

    Returns
    -------
    list of numpy.ndarray
        Element indices of each run (int64), covering every element once, in order.
    """
    tri = np.asarray(triangles, dtype=np.int64)
    chunks, start, seen = [], 0, set()
    for e, corners in enumerate(tri.tolist()):
        if len(seen) + sum(v not in seen for v in corners) > max_vertices:
            chunks.append(np.arange(start, e))
            start, seen = e, set()
        seen.update(corners)
    chunks.append(np.arange(start, len(tri)))
    return chunks


def _quadrature_points(corners: np.ndarray, areas: np.ndarray, phi: np.ndarray, weights: np.ndarray):
    """Global quadrature points (m, nq, 3) and weights times integration element (m, nq)."""
    x = np.einsum("qa,mac->mqc", phi, corners)
    return np.ascontiguousarray(x), np.ascontiguousarray(2.0 * areas[:, None] * weights[None, :])


def regular_part(
    geometry: dict, wavenumber: float, near_order: int = NEAR_ORDER, far_order: int = FAR_ORDER,
    near_factor: float = NEAR_FACTOR,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Regular part (element pairs sharing no vertex) of V, K and W on a P1 space.

    Parameters
    ----------
    geometry : dict
        From `p1_geometry`.
    wavenumber : float
        k in rad/m (> 0).
    near_order, far_order : int
        bempp-cl Gauss rule orders for near and far element pairs.
    near_factor : float
        Pairs whose centroids are closer than near_factor x (r.m.s. of their two diameters) are near.

    Returns
    -------
    single, double, hypersingular : numpy.ndarray
        Dense complex (n, n) matrices, bempp-cl conventions.

    Notes
    -----
    Each unordered pair is integrated once (`_regular_kernel`). The swapped pairs' K blocks of a
    run of elements (`element_chunks`, at most ``SWAP_ROWS_FRACTION`` n vertices) are held in a
    buffer of that many rows and added to K transposed after the run, so the peak is the three
    matrices plus that fraction of one.
    """
    geo = geometry
    near_phi, near_w = _rule(near_order)
    far_phi, far_w = _rule(far_order)
    near_x, near_jw = _quadrature_points(geo["corners"], geo["areas"], near_phi, near_w)
    far_x, far_jw = _quadrature_points(geo["corners"], geo["areas"], far_phi, far_w)
    centroids = geo["corners"].mean(axis=1)
    # near if |c_i - c_j|^2 < f^2 (d_i^2 + d_j^2) / 2: a symmetric criterion on both diameters
    near_dist2 = np.ascontiguousarray(0.5 * near_factor**2 * geo["diameters"] ** 2)
    elements = geo["elements"]
    n = int(elements.max()) + 1
    single, double, hyper = (np.zeros((n, n), dtype=np.complex128) for _ in range(3))
    colour_of = np.empty(len(elements), dtype=np.int64)
    for c, members in enumerate(element_colours(elements)):
        colour_of[members] = c
    # the swapped pairs' K blocks of one run of elements at a time: at most SWAP_ROWS_FRACTION of
    # a matrix beside the three, added to K transposed after each run
    cap = max(3, int(np.ceil(SWAP_ROWS_FRACTION * n)))
    swapped = np.empty((cap, n), dtype=np.complex128)
    swap_rows = np.full(n, -1, dtype=np.int64)
    for chunk in element_chunks(elements, cap):
        vertices = np.unique(elements[chunk])
        swap_rows[vertices] = np.arange(len(vertices))
        block = swapped[: len(vertices)]
        block[:] = 0.0
        for c in np.unique(colour_of[chunk]):
            _regular_kernel(
                chunk[colour_of[chunk] == c], near_x, near_jw, far_x, far_jw, near_phi, far_phi, geo["normals"],
                geo["curls"], centroids, near_dist2, elements, float(wavenumber), swap_rows, single, double, block,
                hyper,
            )
        _add_transposed_rows(double, block, vertices)
        swap_rows[vertices] = -1
    del swapped
    _add_own_transpose(single)
    _add_own_transpose(hyper)
    return single, double, hyper


@numba.njit(cache=True, inline="always")
def _point(corners, element, c, s, t):  # pragma: no cover - compiled
    """Coordinate c [m] of the point (s, t) of the element's reference triangle (no allocation
    per quadrature point)."""
    return (corners[element, 0, c] + s * (corners[element, 1, c] - corners[element, 0, c])
            + t * (corners[element, 2, c] - corners[element, 0, c]))


@numba.njit(parallel=True, cache=True, fastmath=True, error_model="numpy")
def _singular_kernel(
    test_points, trial_points, weights, test_elements, trial_elements, test_offsets, trial_offsets,
    weights_offsets, n_points, corners, normals, curls, areas, k, mirror, single, double, double_swapped, hyper,
):  # pragma: no cover - compiled
    """V, K, W of each singular element pair (Duffy points given), one (3, 3) block per pair.

    With ``mirror`` each pair (i, j) also stands for (j, i), whose rule is (i, j)'s with test and
    trial swapped: ``double_swapped`` gets that pair's K block (normal of i, d = x - y) indexed
    like (i, j)'s; its V and W blocks are the transposes of (i, j)'s.
    """
    inv4pi = 1.0 / (4.0 * np.pi)
    k2 = k * k
    for index in numba.prange(test_elements.shape[0]):
        i, j = test_elements[index], trial_elements[index]
        jac = 4.0 * areas[i] * areas[j]
        ni0, ni1, ni2 = normals[i, 0], normals[i, 1], normals[i, 2]
        nj0, nj1, nj2 = normals[j, 0], normals[j, 1], normals[j, 2]
        gsum = 0.0 + 0.0j
        for p in range(n_points[index]):
            s_x, t_x = test_points[0, test_offsets[index] + p], test_points[1, test_offsets[index] + p]
            s_y, t_y = trial_points[0, trial_offsets[index] + p], trial_points[1, trial_offsets[index] + p]
            phi_x = (1.0 - s_x - t_x, s_x, t_x)
            phi_y = (1.0 - s_y - t_y, s_y, t_y)
            d0 = _point(corners, j, 0, s_y, t_y) - _point(corners, i, 0, s_x, t_x)
            d1 = _point(corners, j, 1, s_y, t_y) - _point(corners, i, 1, s_x, t_x)
            d2 = _point(corners, j, 2, s_y, t_y) - _point(corners, i, 2, s_x, t_x)
            r2 = d0 * d0 + d1 * d1 + d2 * d2
            r = np.sqrt(r2)
            kr = k * r
            g = (np.cos(kr) + 1j * np.sin(kr)) * (weights[weights_offsets[index] + p] * jac * inv4pi / r)
            e = g * (1j * kr - 1.0) / r2
            dg = e * (d0 * nj0 + d1 * nj1 + d2 * nj2)
            gsum += g
            for a in range(3):
                for b in range(3):
                    pp = phi_x[a] * phi_y[b]
                    single[index, a, b] += g * pp
                    double[index, a, b] += dg * pp
            if mirror:
                ds = -e * (d0 * ni0 + d1 * ni1 + d2 * ni2)
                for a in range(3):
                    for b in range(3):
                        double_swapped[index, a, b] += ds * (phi_x[a] * phi_y[b])
        nn = ni0 * nj0 + ni1 * nj1 + ni2 * nj2
        for a in range(3):
            for b in range(3):
                cc = (curls[i, a, 0] * curls[j, b, 0] + curls[i, a, 1] * curls[j, b, 1]
                      + curls[i, a, 2] * curls[j, b, 2])
                hyper[index, a, b] = cc * gsum - k2 * nn * single[index, a, b]


def _singular_blocks(rule_arrays, entries, geometry, wavenumber, mirror):
    """`_singular_kernel` on the given entries of bempp-cl's rule arrays: V, K, W (and K swapped)."""
    test_pts, trial_pts, weights, test_el, trial_el, test_off, trial_off, w_off, n_pts = rule_arrays
    blocks = [np.zeros((len(entries) if b < 3 or mirror else 0, 3, 3), dtype=np.complex128) for b in range(4)]
    _singular_kernel(
        np.ascontiguousarray(test_pts, dtype=float), np.ascontiguousarray(trial_pts, dtype=float),
        np.ascontiguousarray(weights, dtype=float),
        *(np.ascontiguousarray(a[entries], dtype=np.int64) for a in (test_el, trial_el, test_off, trial_off, w_off,
                                                                    n_pts)),
        geometry["corners"], geometry["normals"], geometry["curls"], geometry["areas"], float(wavenumber), mirror,
        blocks[0], blocks[1], blocks[3], blocks[2],
    )
    return blocks


def singular_part(geometry: dict, wavenumber: float, order: int = NEAR_ORDER) -> tuple[scipy.sparse.csr_matrix, ...]:
    """Singular part (pairs sharing a vertex) of V, K, W with bempp-cl's Duffy quadrature rules.

    The rules (coincident, edge- and vertex-adjacent pairs, remapped to each pair's shared
    vertices) come from bempp-cl's singular assembler; the kernels are evaluated here.
    bempp-cl's vertex-adjacent rule of (j, i) is its rule of (i, j) with test and trial swapped
    (both remapped to the shared vertex alike; tested), so of those pairs only i < j are
    integrated, for both orders. Its edge-adjacent rules are not (the trial element's shared
    vertices are remapped in ascending order, the test element's not): both orders are integrated.

    Parameters
    ----------
    geometry : dict
        From `p1_geometry`.
    wavenumber : float
        k in rad/m.
    order : int
        bempp-cl's singular quadrature order (its default, 4).

    Returns
    -------
    single, double, hypersingular : scipy.sparse.csr_matrix
        Sparse complex (n, n) matrices.
    """
    geo = geometry
    tri = geo["elements"]
    rule = singular_rule(tri, order)
    arrays = rule.get_arrays()
    test_el, trial_el = (np.asarray(a, dtype=np.int64) for a in arrays[3:5])
    first_vertex = rule.index_count["coincident"] + rule.index_count["edge_adjacent"]
    entries = np.arange(len(test_el))
    own = entries[:first_vertex]
    mirrored = entries[first_vertex:][test_el[first_vertex:] < trial_el[first_vertex:]]
    v, k, w, _ = _singular_blocks(arrays, own, geo, wavenumber, False)
    mv, mk, mw, mks = _singular_blocks(arrays, mirrored, geo, wavenumber, True)
    rows_of, cols_of = tri[test_el], tri[trial_el]

    def coo(own_blocks, mirrored_blocks, swapped_blocks):
        """(values, rows, cols) of the own pairs, the mirrored pairs and their swapped order."""
        parts = [(own_blocks, rows_of[own], cols_of[own]), (mirrored_blocks, rows_of[mirrored], cols_of[mirrored]),
                 (swapped_blocks.transpose(0, 2, 1), cols_of[mirrored], rows_of[mirrored])]
        values = np.concatenate([b.ravel() for b, _, _ in parts])
        rows = np.concatenate([np.broadcast_to(r[:, :, None], b.shape).ravel() for b, r, _ in parts])
        cols = np.concatenate([np.broadcast_to(c[:, None, :], b.shape).ravel() for b, _, c in parts])
        return values, (rows, cols)

    n = int(tri.max()) + 1
    return tuple(
        scipy.sparse.csr_matrix(coo(*blocks), shape=(n, n)) for blocks in ((v, mv, mv), (k, mk, mks), (w, mw, mw))
    )


def singular_rule(triangles: np.ndarray, order: int = NEAR_ORDER):
    """bempp-cl's singular Galerkin quadrature rule object of a mesh (all pairs sharing a vertex)."""
    from types import SimpleNamespace

    from bempp_cl.core.singular_assembler import _SingularQuadratureRuleInterfaceGalerkin

    edge, vertex = element_adjacency(triangles)
    support = np.ones(len(triangles), dtype=bool)
    grid = SimpleNamespace(edge_adjacency=edge, vertex_adjacency=vertex, number_of_elements=len(triangles))
    return _SingularQuadratureRuleInterfaceGalerkin(grid, order, support, support)


def helmholtz_matrices(
    vertices: np.ndarray, triangles: np.ndarray, wavenumber: float, **quadrature
) -> HelmholtzMatrices:
    """V, K, W and the mass matrix of the P1 space of a mesh at one wavenumber.

    Parameters
    ----------
    vertices : numpy.ndarray
        Shape (n, 3), in m; every vertex used by a triangle.
    triangles : numpy.ndarray
        Shape (m, 3), outward oriented.
    wavenumber : float
        k in rad/m (> 0).
    **quadrature
        ``near_order``, ``far_order``, ``near_factor`` of `regular_part`.

    Returns
    -------
    HelmholtzMatrices
        The assembled matrices (regular plus singular part).
    """
    if not wavenumber > 0.0:
        raise ValueError(f"wavenumber: expected > 0 rad/m, got {wavenumber}")
    geo = p1_geometry(vertices, triangles)
    single, double, hyper = regular_part(geo, wavenumber, **quadrature)
    for dense, sparse in zip((single, double, hyper), singular_part(geo, wavenumber)):
        coo = sparse.tocoo()
        np.add.at(dense, (coo.row, coo.col), coo.data)
    return HelmholtzMatrices(single, double, hyper, p1_mass(geo, len(vertices)))
