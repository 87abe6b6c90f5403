"""The array kernels against the scalar command, across threads, and their refusals."""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

import handsynth

RNG = np.random.default_rng(20261218)


def random_designs(n):
    return (
        RNG.uniform(0.5, 2.0, n),  # base side
        RNG.uniform(0.1, 1.0, n),  # l1
        RNG.uniform(0.1, 1.0, n),  # l2
        RNG.uniform(0.05, 0.5, n),  # l3
        RNG.uniform(-180.0, 180.0, n),  # φ, degrees
    )


def close(a, b):
    return abs(a - b) <= 1e-12 * max(abs(a), abs(b), 1e-300)


def test_symmetric_areas_equal_the_workspace_command():
    designs = random_designs(40)
    got = handsynth.symmetric_areas(*designs)
    nonzero = 0
    for side, l1, l2, l3, phi, area in zip(*designs, got):
        answer = handsynth.workspace(base_side=side, links=(l1, l2), grasp_radius=l3, phi=phi)
        assert close(area, answer.area), (side, l1, l2, l3, phi, area, answer.area)
        nonzero += area > 0
    assert nonzero >= 10


def test_areas_equal_the_workspace_command_on_random_hands():
    checked = 0
    for _ in range(30):
        k = int(RNG.integers(2, 6))
        fingers = [
            dict(
                base=tuple(RNG.uniform(-1, 1, 2)),
                links=tuple(RNG.uniform(0.2, 1.0, 2)),
                contact=tuple(RNG.uniform(-0.3, 0.3, 2)),
            )
            for _ in range(k)
        ]
        answer = handsynth.workspace(hand=handsynth.Hand(fingers=fingers), phi=float(RNG.uniform(-180, 180)))
        annuli = np.array([[[*a.center, a.inner, a.outer] for a in answer.annuli]])
        (area,) = handsynth.areas(annuli)
        assert close(area, answer.area), (fingers, area, answer.area)
        checked += answer.area > 0
    assert checked >= 5


def test_areas_of_the_symmetric_hand_equal_symmetric_areas():
    designs = random_designs(200)
    side, l1, l2, l3, phi = designs
    # The annuli of the report's hand, as `workspace` gives them, for a few designs.
    rows = []
    for i in range(20):
        answer = handsynth.workspace(base_side=side[i], links=(l1[i], l2[i]), grasp_radius=l3[i], phi=phi[i])
        rows.append([[*a.center, a.inner, a.outer] for a in answer.annuli])
    got = handsynth.areas(np.array(rows))
    want = handsynth.symmetric_areas(*(d[:20] for d in designs))
    # (The two build the annuli's centres with different roundings, a few ulps apart: the areas
    # agree to 1e-12 of the hand's size squared, not relatively where they are tiny.)
    assert np.abs(got - want).max() < 1e-12


def test_the_kernels_do_not_depend_on_the_thread_count():
    code = (
        "import json, numpy as np, handsynth;"
        "rng = np.random.default_rng(5);"
        "d = [rng.uniform(0.5, 2, 5000), rng.uniform(0.1, 1, 5000), rng.uniform(0.1, 1, 5000),"
        " rng.uniform(0.05, 0.5, 5000), rng.uniform(-180, 180, 5000)];"
        "a = np.stack([rng.uniform(-1, 1, (5000, 3)), rng.uniform(-1, 1, (5000, 3)),"
        " rng.uniform(0, 0.3, (5000, 3)), rng.uniform(0.3, 2, (5000, 3))], axis=-1);"
        "print(json.dumps([handsynth.symmetric_areas(*d).tolist(), handsynth.areas(a).tolist()]))"
    )
    runs = []
    for threads in ("1", "2"):
        env = dict(os.environ, RAYON_NUM_THREADS=threads)
        done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, check=True)
        runs.append(json.loads(done.stdout))
    assert runs[0] == runs[1]


def test_symmetric_areas_reduce_phi_exactly_as_workspace_does():
    # Beyond a turn, φ is reduced modulo 360° exactly (1e15 + 20 is 300° modulo 360).
    for phi in [380.0, 3600020.0, 1e15 + 20, -1e300]:
        area = handsynth.symmetric_areas(1.0, 0.6, 0.4, 0.3, phi)
        exact = handsynth.workspace(base_side=1.0, links=(0.6, 0.4), grasp_radius=0.3, phi=phi).area
        assert area == pytest.approx(exact, rel=1e-12, abs=1e-15), phi


def test_symmetric_areas_broadcast():
    l1 = np.linspace(0.2, 0.8, 7)[:, None]
    l2 = np.linspace(0.2, 0.8, 5)[None, :]
    grid = handsynth.symmetric_areas(1.0, l1, l2, 0.3, 0.0)
    assert grid.shape == (7, 5)
    assert grid[3, 2] == handsynth.symmetric_areas(1.0, l1[3, 0], l2[0, 2], 0.3, 0.0)


def test_bad_arrays_are_refused():
    with pytest.raises(handsynth.InputError, match=r"shape \(2, 3, 3\)"):
        handsynth.areas(np.zeros((2, 3, 3)))
    with pytest.raises(handsynth.InputError, match="3 dimension|2 dimension"):
        handsynth.areas(np.zeros((2, 4)))
    bad = np.array([[[0, 0, 0.5, 0.2], [1, 0, 0, 1]]], dtype=float)
    with pytest.raises(handsynth.InputError, match=r"annuli\[0, 0\]"):
        handsynth.areas(bad)
    with pytest.raises(handsynth.InputError, match="design 1: "):
        handsynth.symmetric_areas([1, 1], [0.6, -0.6], 0.4, 0.3, 0)
    # Beyond a hand's range (1e100) the area would overflow to an answer of 0: refused.
    huge = np.array([[[0, 0, 0, 1]], [[0, 0, 0, 1e200]]], dtype=float)
    with pytest.raises(handsynth.InputError, match=r"annuli\[1, 0\]': \(0.0, 0.0, 0.0, 1e200\): expected 0 or magnitudes"):
        handsynth.areas(huge)
    assert handsynth.areas(huge[:1] * 1e100)[0] == pytest.approx(np.pi * 1e200)
    with pytest.raises(handsynth.InputError, match="do not broadcast together"):
        handsynth.symmetric_areas([1, 1, 1], [0.6, 0.6], 0.4, 0.3, 0)
