"""Geometry and images from Python: homography and Tsai against closed forms, the renderer
against the CLI's PNG frames, the tracker against a known shift."""
import numpy as np
import pytest

import seahold


def rotation(roll, pitch, yaw):
    cr, sr, cp, sp, cy, sy = np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch), np.cos(yaw), np.sin(yaw)
    Rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    Ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    Rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return Rz @ Ry @ Rx


def test_homography_and_tsai_recover_a_known_motion():
    rng = np.random.default_rng(3)
    R = rotation(0.05, -0.03, 0.2)
    n = np.array([0.1, -0.05, 1.0])
    n /= np.linalg.norm(n)
    d = 3.0
    t = np.array([0.3, -0.2, 0.1])
    # points on the plane n.X = d in D, seen in C: X_c = R X_d + t
    xy = rng.uniform(-1, 1, (12, 2))
    X_d = np.column_stack([xy, np.ones(12)])
    X_d *= (d / (X_d @ n))[:, None]
    X_c = X_d @ R.T + t
    m_d, m_c = X_d[:, :2] / X_d[:, 2:], X_c[:, :2] / X_c[:, 2:]
    H_true = R + np.outer(t / d, n)  # (4.36)
    H_true /= np.linalg.svd(H_true, compute_uv=False)[1]
    H = seahold.homography(m_d, m_c)
    np.testing.assert_allclose(H, H_true, atol=1e-9)
    # in pixels with intrinsics K, the same normalised homography
    K = np.array([[800.0, 0, 320], [0, 780, 240], [0, 0, 1]])
    to_px = lambda m: m @ K[:2, :2].T + K[:2, 2]  # noqa: E731
    np.testing.assert_allclose(seahold.homography(to_px(m_d), to_px(m_c), K=K), H_true, atol=1e-9)

    dec = seahold.tsai(H)
    assert dec["multiplicity"] == 1 and len(dec["candidates"]) == 4
    best = min(dec["candidates"], key=lambda c: np.linalg.norm(c["n"] - n))
    np.testing.assert_allclose(best["R"], R, atol=1e-9)
    np.testing.assert_allclose(best["n"], n, atol=1e-9)
    np.testing.assert_allclose(best["t_over_d"], t / d, atol=1e-9)
    # a pixel homography with K decomposes to the same motion
    dec_px = seahold.tsai(K @ H @ np.linalg.inv(K), K=K)
    assert any(np.allclose(c["R"], R, atol=1e-9) for c in dec_px["candidates"])


def test_render_gives_the_clis_frames_byte_for_byte(tmp_path, cli):
    mpimg = pytest.importorskip("matplotlib.image")
    scenario = tmp_path / "render.yaml"
    scenario.write_text("seabed: {type: gravel}\ntrajectory: {frames: 3}\n")
    cli("render", scenario, "--out", tmp_path / "cli")
    frames = seahold.render(str(scenario))
    assert frames.dtype == np.uint8 and frames.shape[0] == 3
    for k in range(3):
        png = mpimg.imread(tmp_path / "cli" / f"frame_{k:04d}.png")  # floats k / 255
        np.testing.assert_array_equal(frames[k], np.round(png * 255).astype(np.uint8))
    assert frames[0].std() > 5  # a textured seabed, not a blank frame


def test_track_follows_a_known_shift():
    rng = np.random.default_rng(7)
    base = (rng.random((260, 340)) * 255).astype(np.float32)
    kernel = np.ones(5) / 5  # smooth so the image is trackable
    base = np.apply_along_axis(lambda r: np.convolve(r, kernel, "same"), 1, base)
    base = np.apply_along_axis(lambda c: np.convolve(c, kernel, "same"), 0, base).astype(np.uint8)
    crop = lambda dx, dy: np.ascontiguousarray(base[30 + dy:230 + dy, 30 + dx:310 + dx])  # noqa: E731
    frames = (crop(-k, -2 * k) for k in range(4))  # content moves by (+1, +2) px per frame
    out = seahold.track(frames, max_features=10)
    pos, tracked = out["positions"], out["tracked"]
    assert pos.shape[0] == 4 and pos.shape[2] == 2 and pos.shape[1] > 0
    ok = tracked[-1]
    assert ok.sum() >= pos.shape[1] // 2
    np.testing.assert_allclose(pos[-1, ok] - pos[0, ok], np.tile([3.0, 6.0], (ok.sum(), 1)), atol=0.1)
    with pytest.raises(seahold.InputError, match="frames"):
        seahold.track([np.zeros((10, 10), np.uint8), np.zeros((12, 10), np.uint8)])
