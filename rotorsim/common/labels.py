"""Mode labels: family, order within the family, nodal diameter.

Shared by every method (MBS, FE, analytic) so that labels mean the same
whichever produced the mode:

- **family** from the modal strain-energy shares per DOF kind (axial ->
  ``elongation``, ``torsion``, ``flap``, ``lag``, ``hub``, and ``support``
  for the fixed-frame support joints ``support/x`` ...): the largest blade
  kind wins. A mode is ``hub`` only when the hub springs hold the largest
  strain-energy share *and* the rigid-hub kinetic energy (the blades carried
  rigidly by the hub motion, the hub block of phi^H M phi over the total) is
  at least :data:`HUB_KINETIC_MIN`: a blade mode that merely loads a stiff hub
  (the 2nd 1K lag mode of the paper's Table 10, hub strain share 0.57 but
  kinetic share 0.35) stays a blade mode, while the paper's "3p hub-lag"
  modes (kinetic shares 0.9 - 1.4) are hub modes. A mode is ``support`` by
  the same rule on the support springs and the support block of the
  kinetic energy (:data:`SUPPORT_KIND`); it also names the support axis
  that holds most of its strain energy (:attr:`ModeLabel.axis`, e.g.
  ``"x"``). Rotors without a support have no ``support`` share at all, so
  their labels are what they always were.
- **nodal diameter** K from the blade-to-blade phase: each blade's part of
  the mode is projected on the largest blade's part, and the discrete Fourier
  transform of these N numbers over the blade azimuths has its largest
  power at K (folded, K and N - K are the same class). 0 = collective,
  1 = cyclic, 2 .. N/2 reactionless (N/2 = differential for even N).
- **order** counts modes of one (family, K) class upward in frequency; a
  class with 0 < K < N/2 holds two modes per order (the cosine and sine, or
  progressive and regressive, pair).
- **whirl** only for 0 < K < N/2 (:func:`has_whirl`) and a turning rotor:
  at n = 0 the cyclic pairs are degenerate and any combination of the
  progressive and the regressive wave is a mode as well, so no direction is
  distinguished.
- **differing blades**: K, whirl and the cyclic re-basing
  (:func:`symmetry_adapt`) hold only when every blade is the same (cyclic
  symmetry). Told ``identical_blades=False`` (a rotor with ``[blades.K]``
  overrides, or one whose linearisation shows blades that differ),
  :func:`label_modes` gives no nodal diameter and no whirl: a mistuned
  rotor's modes are not pure blade-to-blade waves, and naming the largest
  DFT component would claim a symmetry that is not there. Orders then count
  the modes of each family.

Root hinges count as the blade kind they move like (``flap``, ``lag``; a
pitch hinge as ``torsion``): :func:`rotorsim.build.names.parse_dof` gives
their kind.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np
import scipy.linalg

__all__ = ["FAMILY_OF_KIND", "HUB_KINETIC_MIN", "KINDS", "KIND_OF_FAMILY", "SUPPORT_KIND",
           "ModeLabel", "has_whirl", "label_modes", "nodal_diameter", "pair_multiplicity",
           "symmetry_adapt", "whirl"]

HUB_KINETIC_MIN = 0.5
KINDS: tuple[str, ...] = ("axial", "torsion", "flap", "lag", "hub")
FAMILY_OF_KIND = {"axial": "elongation", "torsion": "torsion", "flap": "flap", "lag": "lag",
                  "hub": "hub"}
#: The kind (and family) of the fixed-frame support joints. Not in :data:`KINDS`:
#: a rotor without a support gets no ``support`` share, so its labels and
#: their JSON stay as they were; label_modes takes it where it is given.
SUPPORT_KIND = "support"
FAMILY_OF_KIND[SUPPORT_KIND] = SUPPORT_KIND
#: The DOF kind each family is named after (the inverse of FAMILY_OF_KIND).
KIND_OF_FAMILY = {family: kind for kind, family in FAMILY_OF_KIND.items()}


@dataclass(frozen=True)
class ModeLabel:
    """Label of one mode.

    Attributes
    ----------
    family : str
        ``flap``, ``lag``, ``torsion``, ``elongation`` or ``hub``.
    order : int
        1 for the lowest mode of its (family, nodal diameter) class.
    nodal_diameter : int or None
        K, None for a single blade.
    shares : dict
        Strain-energy share [-] per DOF kind (sums to 1).
    whirl : str or None
        For 0 < K < N/2: ``"progressive"`` when the blade-to-blade wave
        travels with the rotation (in the rotating frame), ``"regressive"``
        when against it; None for standing waves, K = 0, K = N/2, one blade,
        and at rotor speed 0 (see :func:`label_modes`).
    axis : str or None
        For a ``support`` mode, the support axis (``"x"``, ``"y"``, ...,
        ``"yaw"``) with the largest strain-energy share; None otherwise.
    """

    family: str
    order: int
    nodal_diameter: int | None
    shares: dict[str, float]
    whirl: str | None = None
    axis: str | None = None


def nodal_diameter(blade_vectors: np.ndarray, weights: np.ndarray) -> int:
    """Nodal diameter K of one mode from its per-blade parts.

    Parameters
    ----------
    blade_vectors : numpy.ndarray
        Complex (n_blades, n_blade_dofs): each blade's part of the mode.
    weights : numpy.ndarray
        Positive (n_blade_dofs,) weights of an energy-like norm.
    """
    n = blade_vectors.shape[0]
    norms = np.einsum("kd,d,kd->k", blade_vectors.conj(), weights, blade_vectors).real
    ref = blade_vectors[int(np.argmax(norms))]
    q = blade_vectors @ (weights * ref.conj())
    power = np.abs(np.fft.fft(q)) ** 2
    folded = np.zeros(n // 2 + 1)
    for k in range(n):
        folded[min(k, n - k)] += power[k]
    return int(np.argmax(folded))


def has_whirl(k: int | None, n_blades: int) -> bool:
    """Whether a nodal-diameter-``k`` class can have a whirl: 0 < k < N/2.

    K = 0 moves all blades in phase and K = N/2 alternates them: both are
    standing waves, the same wave travelling either way.
    """
    return k is not None and 0 < 2 * k < n_blades


def whirl(blade_vectors: np.ndarray, weights: np.ndarray, k: int,
          min_ratio: float = 2.0) -> str | None:
    """Travel direction of a nodal-diameter-``k`` mode with time factor exp(+i w t).

    The blade participations q_j (see :func:`nodal_diameter`) of a wave
    exp(i (w t - k psi_j)) travelling with the rotation (+psi) carry DFT power
    at index N - k; one travelling against it at index k. The mode is a
    standing wave (None) unless one side has ``min_ratio`` times the other's
    power.

    Parameters
    ----------
    blade_vectors : numpy.ndarray
        Complex (n_blades, n_blade_dofs): each blade's part of the mode.
    weights : numpy.ndarray
        Positive (n_blade_dofs,) weights of an energy-like norm.
    k : int
        The mode's nodal diameter (folded, 0 .. N/2).
    min_ratio : float
        Power ratio [-] one direction needs over the other.

    Returns
    -------
    str or None
        ``"progressive"``, ``"regressive"``, or None (standing wave, or a
        class without whirl: see :func:`has_whirl`).
    """
    n = blade_vectors.shape[0]
    if not has_whirl(k, n):
        return None
    norms = np.einsum("kd,d,kd->k", blade_vectors.conj(), weights, blade_vectors).real
    ref = blade_vectors[int(np.argmax(norms))]
    # Phase-free participations: project on the reference blade, then the
    # reference's own phase is removed by the same factor for every blade.
    q = blade_vectors @ (weights * ref.conj())
    power = np.abs(np.fft.fft(q)) ** 2
    back, fwd = power[k], power[n - k]
    if fwd > min_ratio * back:
        return "progressive"
    if back > min_ratio * fwd:
        return "regressive"
    return None


def pair_multiplicity(k: int | None, n_blades: int) -> int:
    """Modes per order in a class of nodal diameter ``k`` (1 or 2)."""
    return 2 if has_whirl(k, n_blades) else 1


def label_modes(
    frequencies_hz: np.ndarray,
    shares: dict[str, np.ndarray],
    blade_vectors: np.ndarray | None,
    weights: np.ndarray | None,
    hub_kinetic: np.ndarray | None = None,
    *,
    speed_hz: float | None = None,
    identical_blades: bool = True,
    support_kinetic: np.ndarray | None = None,
    support_axes: list[str | None] | None = None,
) -> list[ModeLabel]:
    """Label modes given in ascending frequency.

    Parameters
    ----------
    frequencies_hz : numpy.ndarray
        (m,) frequencies [Hz], ascending.
    shares : dict
        Per kind in :data:`KINDS`, (m,) strain-energy shares; and per
        :data:`SUPPORT_KIND` for a rotor with a support (only then do labels
        carry a ``support`` share).
    blade_vectors : numpy.ndarray or None
        Complex (m, n_blades, n_blade_dofs), or None for a single blade.
    weights : numpy.ndarray or None
        (n_blade_dofs,) weights for :func:`nodal_diameter`.
    hub_kinetic : numpy.ndarray or None
        (m,) rigid-hub kinetic-energy share; None treats it as 1 (strain
        energy alone decides).
    speed_hz : float or None
        Rotor speed [Hz] the modes belong to. At 0 no mode gets a whirl: the
        degenerate cyclic pairs of a rotor at rest are as well standing as
        travelling waves, and the travelling basis :func:`symmetry_adapt`
        picks is arbitrary. None (unknown) labels whirl from the shapes alone.
    identical_blades : bool
        Whether the blades are all the same (cyclic symmetry). False: no
        mode gets a nodal diameter or a whirl (see the module docstring),
        whatever ``blade_vectors`` hold.
    support_kinetic : numpy.ndarray or None
        (m,) support-block kinetic-energy share, as ``hub_kinetic`` for the
        support; None treats it as 1.
    support_axes : list of (str or None), optional
        (m,) the support axis with the largest strain-energy share of each
        mode, given to the labels of ``support`` modes.

    Returns
    -------
    list of ModeLabel
        One label per mode, in the order given.
    """
    m = len(frequencies_hz)
    n_blades = 1 if blade_vectors is None else blade_vectors.shape[1]
    labels = []
    counts: dict[tuple[str, int | None], int] = {}
    for i in range(m):
        sh = {k: float(shares[k][i]) if k in shares else 0.0 for k in KINDS}
        if SUPPORT_KIND in shares:
            sh[SUPPORT_KIND] = float(shares[SUPPORT_KIND][i])
        blade_kind = max(KINDS[:-1], key=lambda k: sh[k])
        # The non-blade kinds (hub, support) must beat every blade kind and
        # move the rotor rigidly: a blade mode that merely loads them stays
        # a blade mode (module docstring).
        family = FAMILY_OF_KIND[blade_kind]
        best = sh[blade_kind]
        for kind, kinetic in (("hub", hub_kinetic), (SUPPORT_KIND, support_kinetic)):
            if sh.get(kind, 0.0) > best and (kinetic is None or kinetic[i] >= HUB_KINETIC_MIN):
                family, best = kind, sh[kind]
        axis = (support_axes[i] if family == SUPPORT_KIND and support_axes is not None
                else None)
        kd = None
        if (identical_blades and n_blades > 1 and blade_vectors is not None
                and weights is not None):
            kd = nodal_diameter(blade_vectors[i], weights)
        wh = None
        if (kd is not None and blade_vectors is not None and weights is not None
                and speed_hz != 0.0):
            wh = whirl(blade_vectors[i], weights, kd)
        rank = counts.get((family, kd), 0)
        counts[(family, kd)] = rank + 1
        order = rank // pair_multiplicity(kd, n_blades) + 1
        labels.append(ModeLabel(family=family, order=order, nodal_diameter=kd, shares=sh,
                                whirl=wh, axis=axis))
    return labels


def symmetry_adapt(eigenvalues: np.ndarray, shapes: np.ndarray, blade_index: np.ndarray,
                   weights: np.ndarray, rtol: float = 1e-6) -> np.ndarray:
    """Rotate the basis of each degenerate cluster onto pure nodal diameters.

    Exactly degenerate modes of different nodal diameter (e.g. the 0K and 2K
    torsion of a 4-blade rotor, both equal to the clamped blade's because
    neither loads the hub) come out of the eigensolver as arbitrary mixtures,
    which :func:`nodal_diameter` cannot label. Inside each cluster (complex
    eigenvalues equal to ``rtol``) the combinations that are pure in K are
    found from the generalised eigenproblem of the K-projector's Rayleigh
    quotient and used as the cluster's basis (one travel direction at a
    time, so degenerate 1K pairs become a progressive and a regressive wave).

    Parameters
    ----------
    eigenvalues : numpy.ndarray
        (m,) complex eigenvalues, clusters adjacent.
    shapes : numpy.ndarray
        (m, n) complex mode shapes.
    blade_index : numpy.ndarray
        (n_blades, n_blade_dofs) columns of each blade's DOFs in ``shapes``.
    weights : numpy.ndarray
        (n,) positive weights of the energy norm.

    Returns
    -------
    numpy.ndarray
        The shapes with every degenerate cluster re-based (others unchanged).
    """
    n_blades = blade_index.shape[0]
    out = shapes.copy()
    if n_blades < 2:
        return out
    m = len(eigenvalues)
    i = 0
    while i < m:
        j = i + 1
        while j < m and abs(eigenvalues[j] - eigenvalues[i]) <= rtol * max(abs(eigenvalues[i]),
                                                                          1e-12):
            j += 1
        if j - i > 1:
            out[i:j] = _adapt_cluster(shapes[i:j], blade_index, weights)
        i = j
    return out


def _adapt_cluster(basis: np.ndarray, blade_index: np.ndarray, weights: np.ndarray
                   ) -> np.ndarray:
    n_blades = blade_index.shape[0]
    c = basis.shape[0]
    bw = weights[blade_index[0]]
    blades = basis[:, blade_index]  # (c, N, d)
    gram = np.einsum("akd,d,bkd->ab", blades.conj(), bw, blades)
    phase = np.exp(-2j * np.pi * np.outer(np.arange(n_blades), np.arange(n_blades)) / n_blades)
    spectrum = np.einsum("fk,akd->afd", phase, blades)  # DFT over blades
    picked: list[np.ndarray] = []
    scores: list[float] = []
    # One DFT index at a time: pure in K *and* in travel direction, so a
    # degenerate 1K pair comes out as one progressive and one regressive wave.
    for k in range(n_blades):
        part = spectrum[:, [k]]
        proj = np.einsum("afd,d,bfd->ab", part.conj(), bw, part) / n_blades
        try:
            vals, vecs = scipy.linalg.eigh(proj, gram)
        except np.linalg.LinAlgError:
            return basis
        for val, vec in zip(vals, vecs.T, strict=True):
            if val > 0.5:
                picked.append(vec)
                scores.append(float(val))
    if len(picked) < c:
        return basis
    order = np.argsort(scores)[::-1][:c]
    coef = np.array([picked[o] for o in order])  # (c, c)
    if abs(np.linalg.det(coef)) < 1e-8:
        return basis
    return _keep_pairing(basis, coef @ basis, blades, blade_index, bw)


def _keep_pairing(basis: np.ndarray, new: np.ndarray, blades: np.ndarray,
                  blade_index: np.ndarray, bw: np.ndarray) -> np.ndarray:
    """``new`` reordered so that each row replaces the row of ``basis`` it overlaps most.

    A cluster is degenerate only to ``rtol``: its eigenvalues still differ,
    and each must keep the shape it came with (two modes of different K
    3e-7 Hz apart, each already pure, came back swapped, so that one K's
    label landed on the other's frequency).
    """
    c = basis.shape[0]
    fresh = new[:, blade_index]
    overlap = np.abs(np.einsum("akd,d,bkd->ab", blades.conj(), bw, fresh))
    norm_a = np.sqrt(np.einsum("akd,d,akd->a", blades.conj(), bw, blades).real)
    norm_b = np.sqrt(np.einsum("akd,d,akd->a", fresh.conj(), bw, fresh).real)
    overlap = overlap / (np.outer(norm_a, norm_b) + 1e-300)
    if c <= 6:
        perm = max(itertools.permutations(range(c)),
                   key=lambda p: sum(overlap[i, p[i]] for i in range(c)))
    else:
        perm, free = [], set(range(c))
        for i in range(c):
            j = max(sorted(free), key=lambda j: overlap[i, j])
            perm.append(j)
            free.discard(j)
    return new[list(perm)]
