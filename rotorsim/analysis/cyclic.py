"""Cyclic symmetry of a rotor of N identical, evenly spaced blades on an isotropic hub.

Turning the whole rotor by theta = 2 pi / N about the spin axis and naming
blade k ``k + 1`` gives the same rotor: the map P that moves blade k's DOFs
to blade k + 1's and turns every in-plane pair of hub or support DOFs
(``x`` with ``y``, ``rx`` with ``ry``, ``roll`` with ``pitch``) by theta
commutes with the linearised dynamics, A P = P A. Two savings follow
(docs/linearisation.md, "Cyclic symmetry"):

- **linearisation**: the columns of da/dq belonging to blade k are P^k times
  blade 0's, so only blade 0's DOFs and the hub's and support's need finite
  differences (:func:`rotorsim.analysis.linearise.linearise`);
- **eigen-solution**: in the basis of nodal diameters K = 0 ... N/2
  (:meth:`Cyclic.blocks`: real for K = 0 and N/2, complex travelling waves
  in between) A is block-diagonal, so one large eigenproblem becomes
  N/2 + 1 small ones. The hub's and support's in-plane pairs enter K = 1,
  their other DOFs (``z``, ``rz``, ``yaw``) K = 0.

Whether a rotor has the symmetry is decided by the model (equal bodies and
joints blade by blade, equal pair members) and by the matrices themselves
(:meth:`Cyclic.commutator`); every caller falls back to the full path
otherwise and says why.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import mujoco
import numpy as np
import scipy.sparse

from rotorsim.build.names import parse_dof

__all__ = ["COMMUTATOR_RTOL", "Block", "Cyclic", "cyclic_layout", "model_asymmetry", "split_blocks"]

#: Relative Frobenius norm of P X P^T - X below which a matrix counts as
#: cyclic-symmetric. The fully differenced Jacobians of the built-in 4-blade
#: rotors measure 1e-11 ... 1.4e-10; a genuine asymmetry of this relative
#: size is symmetrised away and moves eigenvalues by about as much.
COMMUTATOR_RTOL = 1e-6
#: In-plane pairs (first turned towards second by a positive rotation about the spin axis).
_PAIRS = (("hub/x", "hub/y"), ("hub/rx", "hub/ry"), ("support/x", "support/y"),
          ("support/roll", "support/pitch"))


@dataclass(frozen=True, eq=False)
class Cyclic:
    """The symmetry map P on a DOF vector, and the nodal-diameter basis.

    Attributes
    ----------
    index : numpy.ndarray
        (N, n_blade_dofs) position of blade k's j-th DOF in the vector.
    pairs : tuple of (int, int)
        In-plane pairs of non-blade DOFs turned by P.
    size : int
        Length of the DOF vector.
    sign : float
        +1 or -1: P turns the pairs by sign x 2 pi / N.
    """

    index: np.ndarray
    pairs: tuple[tuple[int, int], ...]
    size: int
    sign: float = 1.0

    @property
    def n_blades(self) -> int:
        """Blade count N."""
        return int(self.index.shape[0])

    def __post_init__(self) -> None:
        object.__setattr__(self, "_ops", {})

    def with_sign(self, sign: float) -> Cyclic:
        """The same layout with the pairs turned the other way (``sign`` +1 or -1)."""
        return Cyclic(self.index, self.pairs, self.size, float(sign))

    def _src(self, power: int) -> np.ndarray:
        """Indices with (P^power v) = v[src] on the blades' DOFs (identity elsewhere)."""
        src = np.arange(self.size)
        src[np.roll(self.index, -power, axis=0).ravel()] = self.index.ravel()
        return src

    def operator(self, power: int = 1) -> scipy.sparse.csr_matrix:
        """P^power as a sparse (size x size) matrix."""
        n_b = self.n_blades
        power %= n_b
        ops: dict[int, scipy.sparse.csr_matrix] = self._ops  # type: ignore[attr-defined]
        if power in ops:
            return ops[power]
        rows = [np.roll(self.index, -power, axis=0).ravel()]
        cols = [self.index.ravel()]
        vals = [np.ones(self.index.size)]
        angle = self.sign * 2.0 * math.pi * power / n_b
        c, s = math.cos(angle), math.sin(angle)
        for x, y in self.pairs:
            rows.append(np.array([x, x, y, y]))
            cols.append(np.array([x, y, x, y]))
            vals.append(np.array([c, -s, s, c]))
        moved = np.zeros(self.size, dtype=bool)
        for r in rows:
            moved[r] = True
        fixed = np.nonzero(~moved)[0]
        rows.append(fixed)
        cols.append(fixed)
        vals.append(np.ones(fixed.size))
        op = scipy.sparse.csr_matrix((np.concatenate(vals), (np.concatenate(rows),
                                                             np.concatenate(cols))),
                                     shape=(self.size, self.size))
        ops[power] = op
        return op

    def _moved(self, matrix: np.ndarray) -> np.ndarray:
        """P X P^T by indexing: P permutes the blades' DOFs and turns the pairs."""
        n_b = self.n_blades
        src = self._src(1)  # (P v)[index[b + 1]] = v[index[b]]
        out = matrix[np.ix_(src, src)]
        if self.pairs:
            angle = self.sign * 2.0 * math.pi / n_b
            c, s = math.cos(angle), math.sin(angle)
            rot = np.array([[c, -s], [s, c]])
            for x, y in self.pairs:
                xy = [x, y]
                out[xy, :] = rot @ out[xy, :]
                out[:, xy] = out[:, xy] @ rot.T
        return out

    def commutator(self, matrix: np.ndarray, columns: np.ndarray | None = None) -> float:
        """||P X P^T - X||_F / ||X||_F for a square ``matrix`` X on this vector (0 for X = 0).

        ``columns``: only those columns of the difference (the others known
        to commute, e.g. blade columns made from blade 0's by P).
        """
        norm = float(np.linalg.norm(matrix))
        if norm == 0.0:
            return 0.0
        if columns is None:
            return float(np.linalg.norm(self._moved(matrix) - matrix)) / norm
        # (P X P^T)[:, c] = P X[:, src(c)] turned: gather, then P on the rows.
        src = self._src(1)
        cols = np.asarray(columns, dtype=int)
        part = np.asarray(self.operator() @ matrix[:, src[cols]])
        # The turned pairs among the columns: P^T on the right mixes x and y.
        angle = self.sign * 2.0 * math.pi / self.n_blades
        c, s = math.cos(angle), math.sin(angle)
        where = {int(v): i for i, v in enumerate(cols)}
        for x, y in self.pairs:
            if x in where and y in where:
                px, py = part[:, where[x]].copy(), part[:, where[y]].copy()
                part[:, where[x]], part[:, where[y]] = c * px - s * py, s * px + c * py
        return float(np.linalg.norm(part - matrix[:, cols])) / norm

    def blocks(self) -> list[tuple[int, scipy.sparse.csc_matrix]]:
        """Orthonormal bases (size x m_K) of the nodal-diameter subspaces, K = 0 ... N/2.

        Built once per layout (a fan asks at every speed); the layout's bases
        are shared, so do not modify them. See :meth:`_blocks_uncached`.
        """
        return _blocks(np.asarray(self.index, dtype=np.int64).tobytes(), self.index.shape,
                       self.pairs, self.size, self.sign)

    def _blocks_uncached(self) -> list[tuple[int, scipy.sparse.csc_matrix]]:
        """Orthonormal bases (size x m_K) of the nodal-diameter subspaces, K = 0 ... N/2.

        K = 0 (real): the collective blade motion and the non-paired hub and
        support DOFs. K = N/2 (N even, real): the alternating combination
        (with the pairs when N = 2, which turns them by pi). 0 < K < N/2
        (complex): the travelling wave exp(i K k theta) / sqrt(N) of each
        blade DOF over the blades k, and for K = 1 each pair as the complex
        combination that P multiplies by the same factor exp(-i K theta);
        its conjugate is the subspace of N - K.
        """
        n_b, n_j = self.index.shape
        theta = 2.0 * math.pi / n_b
        paired = {i for pair in self.pairs for i in pair}
        blade = set(int(i) for i in self.index.ravel())
        singles = [i for i in range(self.size) if i not in blade and i not in paired]
        b = np.arange(n_b)
        out = []
        for k in range(n_b // 2 + 1):
            real = k == 0 or 2 * k == n_b
            wave = np.cos(k * b * theta) / math.sqrt(n_b) if real else (
                np.exp(1j * k * b * theta) / math.sqrt(n_b))
            rows = [self.index.T.ravel()]  # blade DOF j's column holds index[:, j]
            cols = [np.repeat(np.arange(n_j), n_b)]
            vals = [np.tile(wave, n_j)]
            m = n_j
            if k == 0:
                rows.append(np.array(singles, dtype=int))
                cols.append(m + np.arange(len(singles)))
                vals.append(np.ones(len(singles)))
                m += len(singles)
            elif k == 1 and real:  # N = 2: P turns each pair by pi, -1 on both
                flat = np.array(sorted(paired), dtype=int)
                rows.append(flat)
                cols.append(m + np.arange(flat.size))
                vals.append(np.ones(flat.size))
                m += flat.size
            elif k == 1:
                # P turns (x, y) by alpha = sign theta: (1, i sign) / sqrt(2)
                # has the factor exp(-i alpha sign) = exp(-i theta), as the waves.
                for x, y in self.pairs:
                    rows.append(np.array([x, y]))
                    cols.append(np.array([m, m]))
                    vals.append(np.array([1.0, 1j * self.sign]) / math.sqrt(2.0))
                    m += 1
            data = np.concatenate(vals)
            basis = scipy.sparse.csc_matrix(
                (data if not real else data.real, (np.concatenate(rows), np.concatenate(cols))),
                shape=(self.size, m))
            basis.eliminate_zeros()
            out.append((k, basis))
        return out

    def shift_rows(self, rows: np.ndarray, power: int) -> np.ndarray:
        """P^power applied to each row (a DOF vector) of ``rows`` (m x size).

        By indexing: (P^p v)[index[b + p]] = v[index[b]], then the pairs turned.
        """
        rows = np.asarray(rows)
        out = rows[:, self._src(power)]
        angle = self.sign * 2.0 * math.pi * power / self.n_blades
        c, s = math.cos(angle), math.sin(angle)
        for x, y in self.pairs:
            vx, vy = out[:, x].copy(), out[:, y].copy()
            out[:, x], out[:, y] = c * vx - s * vy, s * vx + c * vy
        return out


@functools.lru_cache(maxsize=16)
def _blocks(index: bytes, shape: tuple[int, int], pairs: tuple[tuple[int, int], ...],
            size: int, sign: float) -> list[tuple[int, scipy.sparse.csc_matrix]]:
    """:meth:`Cyclic.blocks` of one layout (the bases are shared: do not modify them)."""
    layout = np.frombuffer(index, dtype=np.int64).reshape(shape)
    return Cyclic(layout, pairs, size, sign)._blocks_uncached()


def cyclic_layout(dof_names: tuple[str, ...] | list[str]) -> tuple[Cyclic | None, str]:
    """The symmetry map of a DOF vector named ``dof_names``, or None and the reason.

    Needs at least two blades with the same joints, and each in-plane hub or
    support DOF together with its partner. Says nothing about the values
    (see :func:`model_asymmetry` and :meth:`Cyclic.commutator`).
    """
    return _layout(tuple(dof_names))


@functools.lru_cache(maxsize=32)
def _layout(dof_names: tuple[str, ...]) -> tuple[Cyclic | None, str]:
    """:func:`cyclic_layout`, once per name tuple."""
    names = list(dof_names)
    per_blade: dict[int, list[tuple[int, int]]] = {}
    for col, name in enumerate(names):
        p = parse_dof(name)  # every DOF in the scheme, or ValueError
        if p.blade >= 0:
            per_blade.setdefault(p.blade, []).append((p.segment, col))
    if len(per_blade) < 2:
        return None, "fewer than two blades"
    # The order of rotorsim.analysis.modal.blade_columns: hinges, then by segment.
    rows = [[c for _, c in sorted(per_blade[b])] for b in sorted(per_blade)]
    local = [[names[c].split("/", 1)[1] for c in r] for r in rows]
    for b, r in zip(sorted(per_blade), local, strict=True):
        if r != local[0]:
            return None, f"blade {b} has other joints than blade {min(per_blade)}"
    index = np.array(rows, dtype=int)
    pos = {n: i for i, n in enumerate(names)}
    pairs = []
    for x, y in _PAIRS:
        if (x in pos) != (y in pos):
            have, lack = (x, y) if x in pos else (y, x)
            return None, f"{have} has no partner {lack}: the hub or support is not isotropic"
        if x in pos:
            pairs.append((pos[x], pos[y]))
    return Cyclic(index, tuple(pairs), len(names)), ""


def _differs(a: np.ndarray, ref: np.ndarray, scale_of: np.ndarray | None = None
             ) -> np.ndarray:
    """Rows of ``a`` (m, ...) unequal to the matching rows of ``ref`` beyond round-off.

    Round-off is 1e-12 of each entry and of the largest |entry| of
    ``scale_of`` (default ``ref``).
    """
    a = a.reshape(a.shape[0], -1)
    ref = ref.reshape(ref.shape[0], -1)
    top = ref if scale_of is None else scale_of
    scale = 1e-12 * (1.0 + np.max(np.abs(top))) if top.size else 0.0
    return np.any(np.abs(a - ref) > 1e-12 * np.abs(ref) + scale, axis=1)


def object_names(model: mujoco.MjModel, obj: mujoco.mjtObj) -> tuple[str, ...]:
    """Names of ``model``'s bodies or joints (``obj``), "" for unnamed ones.

    Decoded once per name table: mj_id2name per object costs 4 ms on the
    4 x 32 rotor, a tenth of its linearisation.
    """
    adr = {mujoco.mjtObj.mjOBJ_BODY: model.name_bodyadr,
           mujoco.mjtObj.mjOBJ_JOINT: model.name_jntadr}[obj]
    return _decode(bytes(model.names), np.ascontiguousarray(adr).tobytes())


@functools.lru_cache(maxsize=32)
def _decode(blob: bytes, adr: bytes) -> tuple[str, ...]:
    out = []
    for a in np.frombuffer(adr, dtype=np.int32):
        out.append(blob[a:blob.index(b"\0", a)].decode())
    return tuple(out)


@functools.lru_cache(maxsize=32)
def _per_blade(names: tuple[str, ...]) -> dict[int, dict[str, int]]:
    out: dict[int, dict[str, int]] = {}
    for i, name in enumerate(names):
        head, _, local = name.partition("/")
        if local and head.startswith("blade") and head[5:].isdigit():
            out.setdefault(int(head[5:]), {})[local] = i
    return out


@functools.lru_cache(maxsize=32)
def _blade_tables(body_names: tuple[str, ...], joint_names: tuple[str, ...]
                  ) -> str | tuple[list[int], list[str], np.ndarray, list[str], np.ndarray]:
    """Blades, local body names, body ids (blades x bodies), local joint names, joint ids.

    Or why the blades' bodies or joints do not match by name.
    """
    bodies, joints = _per_blade(body_names), _per_blade(joint_names)
    if len(bodies) < 2:
        return "fewer than two blades"
    blades = sorted(bodies)
    first = blades[0]
    ref_b, ref_j = bodies[first], joints.get(first, {})
    for k in blades:
        if set(bodies[k]) != set(ref_b) or set(joints.get(k, {})) != set(ref_j):
            return f"blade {k} has other bodies or joints than blade {first}"
    local_b, local_j = sorted(ref_b), sorted(ref_j)
    mine_b = np.array([[bodies[k][n] for n in local_b] for k in blades], dtype=int)
    mine_j = np.array([[joints[k][n] for n in local_j] for k in blades], dtype=int)
    mine_j = mine_j.reshape(len(blades), len(local_j))
    return blades, local_b, mine_b, local_j, mine_j


@functools.lru_cache(maxsize=32)
def _by_name(names: tuple[str, ...]) -> dict[str, int]:
    return {n: j for j, n in enumerate(names)}


def model_asymmetry(model: mujoco.MjModel) -> str:
    """Why the blades (or the in-plane pairs) of ``model`` are not alike, or "" when they are.

    Compares, blade by blade against blade 0 and by local name, each body's
    mass, inertia and centre of mass, and each joint's spring, spring
    reference, damping, armature, axis and position; for each in-plane hub
    or support pair, the two joints' spring, damping and armature. Body
    placements need no check: a blade's root is placed by its azimuth, and
    the placements inboard are local.
    """
    body_names = object_names(model, mujoco.mjtObj.mjOBJ_BODY)
    joint_names = object_names(model, mujoco.mjtObj.mjOBJ_JOINT)
    by_name = _by_name(joint_names)
    tables = _blade_tables(body_names, joint_names)
    if isinstance(tables, str):
        return tables
    blades, local_b, mine_b, local_j, mine_j = tables
    first = blades[0]
    dm, qm = model.jnt_dofadr[mine_j], model.jnt_qposadr[mine_j]
    checks = [("body", local_b, what, arr[mine_b]) for what, arr in (
        ("mass", model.body_mass), ("inertia", model.body_inertia),
        ("centre of mass", model.body_ipos), ("inertia frame", model.body_iquat))]
    if local_j:
        checks += [("joint", local_j, what, np.asarray(arr)) for what, arr in (
            ("spring", model.jnt_stiffness[mine_j]),
            ("spring reference", model.qpos_spring[qm]),
            ("damping", model.dof_damping[dm]), ("armature", model.dof_armature[dm]),
            ("axis", model.jnt_axis[mine_j]), ("position", model.jnt_pos[mine_j]))]
    for kind, local, what, arr in checks:
        # All blades at once against the first: (blades, objects, ...).
        n_b, n_o = arr.shape[:2]
        bad = _differs(arr.reshape(n_b * n_o, -1),
                       np.broadcast_to(arr[:1], arr.shape).reshape(n_b * n_o, -1),
                       scale_of=arr[0]).reshape(n_b, n_o)
        if bad.any():
            k, o = np.argwhere(bad)[0]
            return (f"blade {blades[k]} {kind} {local[o]}: {what} differs from "
                    f"blade {first}")
    for a in range(model.nu):
        # Actuators (a lag damper as a servo) on blade joints would need
        # their own comparison; rotorsim's blades have none.
        name = joint_names[int(model.actuator_trnid[a, 0])]
        if model.actuator_trntype[a] == mujoco.mjtTrn.mjTRN_JOINT and name.startswith("blade"):
            return f"actuator {a} acts on blade joint {name}"
    for x, y in _PAIRS:
        if x in by_name and y in by_name:
            jx, jy = by_name[x], by_name[y]
            dx, dy = model.jnt_dofadr[jx], model.jnt_dofadr[jy]
            for what, a, b in (("spring", model.jnt_stiffness[jx], model.jnt_stiffness[jy]),
                               ("damping", model.dof_damping[dx], model.dof_damping[dy]),
                               ("armature", model.dof_armature[dx], model.dof_armature[dy])):
                if _differs(np.atleast_1d(a), np.atleast_1d(b)).any():
                    return f"{x} and {y} differ in their {what}: the support is not isotropic"
    return ""


@dataclass(frozen=True)
class Block:
    """One nodal diameter's part of a linear system in the real basis of :meth:`Cyclic.blocks`.

    Attributes
    ----------
    k : int
        Nodal diameter K (0 ... N/2).
    basis : scipy.sparse.csc_matrix
        (n, m) orthonormal basis: q = basis z; complex for 0 < K < N/2, whose
        conjugate is the basis of N - K.
    mass : numpy.ndarray
        (m, m) mass matrix [kg, kg m^2] in z (Hermitian).
    state : numpy.ndarray
        (2m, 2m) state matrix [1/s] of (z, z').
    """

    k: int
    basis: scipy.sparse.csc_matrix
    mass: np.ndarray
    state: np.ndarray

    @property
    def complex(self) -> bool:
        """Whether the block is complex (0 < K < N/2: its conjugate is N - K's)."""
        return bool(np.iscomplexobj(self.state))


def _project(basis: scipy.sparse.csc_matrix, matrix: np.ndarray) -> np.ndarray:
    """B^H X B for a sparse basis B (n x m) and a dense X (n x n)."""
    if np.iscomplexobj(matrix) or not np.iscomplexobj(basis.data):
        left = np.asarray(basis.conj().T @ matrix)
        return np.asarray((basis.T @ left.T).T)
    # A complex basis on a real X: B = R + i I gives B^H X B = R'XR + I'XI
    # + i (R'XI - I'XR) in real products, without X's complex copy (4 MB
    # on the 4 x 32 rotor, which cost more than the products).
    re, im = _parts(basis)
    xr, xi = np.asarray(re.T @ matrix), np.asarray(im.T @ matrix)
    def right(left: np.ndarray, b: scipy.sparse.csc_matrix) -> np.ndarray:
        return np.asarray((b.T @ left.T).T)
    return (right(xr, re) + right(xi, im)) + 1j * (right(xr, im) - right(xi, re))


def _parts(basis: scipy.sparse.csc_matrix) -> tuple[scipy.sparse.csc_matrix,
                                                     scipy.sparse.csc_matrix]:
    """Real and imaginary parts of a complex sparse basis, as real sparse matrices."""
    re, im = basis.copy(), basis.copy()
    re.data, im.data = basis.data.real.copy(), basis.data.imag.copy()
    re.eliminate_zeros()
    im.eliminate_zeros()
    return re, im


def split_blocks(cyc: Cyclic, mass: np.ndarray, accel_q: np.ndarray, accel_v: np.ndarray,
                 *, blade_columns_symmetric: bool = False) -> tuple[list[Block] | None, str]:
    """The per-K systems of x' = [[0, I], [accel_q, accel_v]] x, or None and why not.

    Each of ``mass``, ``accel_q`` [1/s^2] and ``accel_v`` [1/s] (n x n) must
    commute with P to :data:`COMMUTATOR_RTOL` (for one sense of turning);
    the parts outside the blocks are then that small and are dropped.
    ``blade_columns_symmetric``: the blade columns of all three were made
    from blade 0's by P (the reduced linearisation), so only the other
    columns are checked.
    """
    others = None
    if blade_columns_symmetric:
        blade = np.zeros(cyc.size, dtype=bool)
        blade[cyc.index.ravel()] = True
        others = np.nonzero(~blade)[0]
    worst, chosen = np.inf, cyc
    for sign in (cyc.sign, -cyc.sign):
        c = cyc.with_sign(sign)
        err = max(c.commutator(m, others) for m in (accel_q, accel_v, mass))
        if err < worst:
            worst, chosen = err, c
        if err <= COMMUTATOR_RTOL or not cyc.pairs:
            break
    if worst > COMMUTATOR_RTOL:
        return None, (f"the linear system does not commute with the blade-to-blade rotation "
                      f"(relative {worst:.2g} > {COMMUTATOR_RTOL:g})")
    out = []
    ranges = _blade_ranges(chosen.index) if blade_columns_symmetric else None
    for k, basis in chosen.blocks():
        m = basis.shape[1]
        if ranges is None:
            d_k, e_k = _project(basis, accel_q), _project(basis, accel_v)
        else:
            d_k, e_k = (_project_circulant(chosen, k, ranges, basis, x)
                        for x in (accel_q, accel_v))
        state = np.block([[np.zeros((m, m)), np.eye(m)], [d_k, e_k]])
        out.append(Block(k, basis, _project(basis, mass), state))
    return out, ""


def _blade_ranges(index: np.ndarray) -> list[slice] | None:
    """Each blade's DOFs as a slice where each is a contiguous increasing run (MuJoCo's
    depth-first DOF order), else None."""
    runs = []
    for row in index:
        if not row.size or not np.array_equal(row, np.arange(row[0], row[0] + row.size)):
            return None
        runs.append(slice(int(row[0]), int(row[0]) + row.size))
    return runs


def _project_circulant(cyc: Cyclic, k: int, ranges: list[slice],
                       basis: scipy.sparse.csc_matrix, matrix: np.ndarray) -> np.ndarray:
    """B^H X B of block K for an X whose blade columns were made from blade 0's by P.

    Then X[blade a, blade b] = X[blade a - b, blade 0], and the blade part
    of B^H X B, the double sum of conj(w_a) w_b X[a, b] over the waves
    w_b = exp(i K b theta) / sqrt(N), is sum_d exp(-i K d theta) X[d, 0]:
    it reads blade 0's columns only, not the whole matrix. The rest (the few
    hub and support combinations E of the basis) is projected in full.
    """
    n_b, n_j = cyc.index.shape
    m = basis.shape[1]
    real = k == 0 or 2 * k == n_b
    d = np.arange(n_b)
    theta = 2.0 * math.pi / n_b
    wave = (np.cos(k * d * theta) if real else np.exp(1j * k * d * theta)) / math.sqrt(n_b)
    out = np.zeros((m, m), dtype=float if real else complex)
    column0 = ranges[0]
    for a in range(n_b):
        phase = n_b * np.conj(wave[a]) * wave[0]  # exp(-i K a theta)
        out[:n_j, :n_j] += (phase.real if real else phase) * matrix[ranges[a], column0]
    if m > n_j:
        # X E and E^H X from the few rows and columns of X that E touches.
        extra = basis[:, n_j:].tocoo()
        xe = np.zeros((matrix.shape[0], m - n_j), dtype=out.dtype)
        ex = np.zeros((m - n_j, matrix.shape[1]), dtype=out.dtype)
        for r, c, v in zip(extra.row, extra.col, extra.data, strict=True):
            xe[:, c] += v * matrix[:, r]
            ex[c, :] += np.conj(v) * matrix[r, :]
        out[:n_j, n_j:] = sum(np.conj(wave[a]) * xe[ranges[a]] for a in range(n_b))
        out[n_j:, :n_j] = sum(wave[b] * ex[:, ranges[b]] for b in range(n_b))
        out[n_j:, n_j:] = _small(ex, extra, m - n_j)
    return out


def _small(ex: np.ndarray, extra: scipy.sparse.coo_matrix, size: int) -> np.ndarray:
    """(E^H X) E for the few columns of E."""
    out = np.zeros((ex.shape[0], size), dtype=ex.dtype)
    for r, c, v in zip(extra.row, extra.col, extra.data, strict=True):
        out[:, c] += v * ex[:, r]
    return out
