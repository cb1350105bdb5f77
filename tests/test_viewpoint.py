import numpy as np
import pytest

from legible_il.task.viewpoint import ENCODING_SIZE, Viewpoint, ViewpointError


def test_top_drops_height():
    top = Viewpoint.top()
    a, b = np.array([0.4, 0.1, 0.05]), np.array([0.4, 0.1, 0.55])
    np.testing.assert_allclose(top.project(a), [0.4, 0.1], atol=1e-12)
    np.testing.assert_allclose(top.project(a), top.project(b), atol=1e-12)


def test_side_drops_depth():
    side = Viewpoint.side()
    a, b = np.array([0.4, -0.3, 0.2]), np.array([0.4, 0.3, 0.2])
    np.testing.assert_allclose(side.project(a), [0.4, 0.2], atol=1e-12)
    np.testing.assert_allclose(side.project(a), side.project(b), atol=1e-12)


def test_conventions_of_named_views():
    np.testing.assert_allclose(Viewpoint.top().direction, [0, 0, 1], atol=1e-12)
    np.testing.assert_allclose(Viewpoint.side().direction, [0, -1, 0], atol=1e-12)
    for vp in (Viewpoint.top(), Viewpoint.side(), Viewpoint(30, 45)):
        # right x up points at the observer: a right-handed image.
        np.testing.assert_allclose(np.cross(vp.right, vp.up), vp.direction, atol=1e-12)
        assert vp.projection_matrix.shape == (2, 3)
        np.testing.assert_allclose(vp.projection_matrix @ vp.direction, 0, atol=1e-12)


def test_continuous_views_between_side_and_top_move_continuously():
    p = np.array([0.5, 0.2, 0.3])
    els = np.linspace(0, 90, 91)
    uv = np.array([Viewpoint(-90, el).project(p) for el in els])
    np.testing.assert_allclose(uv[0], Viewpoint.side().project(p), atol=1e-12)
    np.testing.assert_allclose(uv[-1], Viewpoint.top().project(p), atol=1e-12)
    steps = np.linalg.norm(np.diff(uv, axis=0), axis=1)
    # One degree moves the projection by at most |p| * 1 degree.
    assert steps.max() <= np.linalg.norm(p) * np.radians(1) + 1e-9
    mid = Viewpoint(-90, 45).project(p)
    assert not np.allclose(mid, uv[0]) and not np.allclose(mid, uv[-1])


def test_projection_is_batched():
    pts = np.random.default_rng(0).normal(size=(4, 7, 3))
    out = Viewpoint(10, 20).project(pts)
    assert out.shape == (4, 7, 2)
    np.testing.assert_allclose(out[2, 3], Viewpoint(10, 20).project(pts[2, 3]))


@pytest.mark.parametrize(
    ("text", "az", "el"),
    [
        ("top", -90, 90),
        ("SIDE", -90, 0),
        ("-45,30", -45, 30),
        ("0, 90", 0, 90),
        # An azimuth is brought into [-180, 180) where it is parsed: one observer, one task.
        ("400,45", 40, 45),
        ("-400,45", -40, 45),
        ("180,0", -180, 0),
        ("270,0", -90, 0),
        ("-360,10", 0, 10),
    ],
)
def test_parse(text, az, el):
    vp = Viewpoint.parse(text)
    assert (vp.azimuth, vp.elevation) == pytest.approx((az, el), abs=1e-9)
    assert vp == Viewpoint.parse(str(vp))  # the label names the same view
    if text == "270,0":
        assert vp.name == "side" and str(vp) == str(Viewpoint.side())


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("front", "unknown viewpoint 'front'"),
        ("10,100", "elevation 100"),
        ("1,2,3", "AZ,EL"),
        ("a,b", "two numbers"),
        ("nan,10", "finite"),
        ("10,-5", "[0, 90]"),
    ],
)
def test_parse_rejects_bad_views(text, message):
    with pytest.raises(ViewpointError, match=message.replace("[", r"\[").replace("]", r"\]")):
        Viewpoint.parse(text)


def test_encoding_is_the_unit_direction_for_any_view():
    for vp in (Viewpoint.top(), Viewpoint.side(), Viewpoint(-60, 20)):
        enc = vp.encoding()
        assert enc.shape == (ENCODING_SIZE,) and enc.dtype == np.float32
        assert abs(np.linalg.norm(enc) - 1) < 1e-6
    assert not np.allclose(Viewpoint.top().encoding(), Viewpoint.side().encoding())


def test_from_direction_round_trips_and_rejects_zero():
    vp = Viewpoint(-60, 20)
    back = Viewpoint.from_direction(vp.direction * 3)
    assert back.azimuth == pytest.approx(-60) and back.elevation == pytest.approx(20)
    assert Viewpoint.from_direction([0, 0, 2]).elevation == pytest.approx(90)
    with pytest.raises(ViewpointError, match="non-zero"):
        Viewpoint.from_direction([0, 0, 0])


def test_camera_pose_looks_at_target():
    vp = Viewpoint(-30, 40)
    pos, xyaxes = vp.camera_pose([0.4, 0, 0.1], 2.0)
    np.testing.assert_allclose(np.linalg.norm(pos - [0.4, 0, 0.1]), 2.0)
    np.testing.assert_allclose(xyaxes, np.concatenate([vp.right, vp.up]))


def test_named_views_are_recognised_by_direction():
    assert Viewpoint.parse("-90,90") == Viewpoint.top()
    assert Viewpoint.parse("-90,0").name == "side"
    assert Viewpoint(-45, 30).label == "az-45_el30"


def _lipschitz(a: Viewpoint, b: Viewpoint) -> tuple[float, float]:
    """(encoding distance, great-circle angle in radians) of two views."""
    gap = float(np.linalg.norm(a.encoding() - b.encoding()))
    cos = float(np.clip(np.dot(a.direction, b.direction), -1, 1))
    return gap, float(np.arccos(cos))


def test_encoding_is_continuous_across_the_azimuth_seam_and_at_the_top():
    # Azimuth +-180 is one observer: the same encoding, and a step across the seam is a
    # small step of the encoding, not a jump of 360 degrees.
    for el in (0.0, 30.0, 75.0):
        np.testing.assert_allclose(
            Viewpoint(180, el).encoding(), Viewpoint(-180, el).encoding(), atol=1e-6
        )
        gap, angle = _lipschitz(Viewpoint(179.5, el), Viewpoint(-179.5, el))
        assert gap <= angle + 1e-6 and angle < np.radians(1.01)
    # At elevation 90 the azimuth stops mattering: every azimuth encodes the same, and just
    # below it views of any azimuth are as close as their directions.
    tops = np.stack([Viewpoint(az, 90).encoding() for az in np.linspace(-180, 180, 13)])
    np.testing.assert_allclose(tops, np.broadcast_to(tops[0], tops.shape), atol=1e-6)
    for az in (-180, -90, 0, 45, 170):
        gap, angle = _lipschitz(Viewpoint(az, 89.5), Viewpoint(az + 180, 89.5))
        assert gap <= angle + 1e-6 and angle <= np.radians(1.0) + 1e-9
    # Everywhere: nearby views are close (the encoding is 1-Lipschitz in the view's angle).
    rng = np.random.default_rng(0)
    for _ in range(200):
        az, el = rng.uniform(-180, 180), rng.uniform(0, 90)
        near = Viewpoint(
            (az + rng.normal(0, 2) + 180) % 360 - 180, min(90, abs(el + rng.normal(0, 2)))
        )
        gap, angle = _lipschitz(Viewpoint(az, el), near)
        assert gap <= angle + 1e-6
