"""The shared ray caster against a brute-force reference: every ray, every box, nearest hit."""
import numpy as np

from drivebench.sensors.prism_cast import first_hits


def brute_force(center, yaw, hl, hw, z0, z1, az, rise, scale):
    """March each ray finely and return the first distance inside any box (slow, obviously right)."""
    t = np.linspace(0.0, 60.0, 60001)
    C, R = len(az), len(rise)
    dist, index = np.full((C, R), np.inf), np.full((C, R), -1)
    for c in range(C):
        x, y = t * np.cos(az[c]), t * np.sin(az[c])
        for b in range(len(center)):
            dx, dy = x - center[b, 0], y - center[b, 1]
            lx = dx * np.cos(yaw[b]) + dy * np.sin(yaw[b])
            ly = -dx * np.sin(yaw[b]) + dy * np.cos(yaw[b])
            foot = (np.abs(lx) <= hl[b]) & (np.abs(ly) <= hw[b])
            for r in range(R):
                z = t * rise[r] / scale[c]
                inside = np.flatnonzero(foot & (z >= z0[b]) & (z <= z1[b]))
                if len(inside) and t[inside[0]] < dist[c, r]:
                    dist[c, r], index[c, r] = t[inside[0]], b
    return dist, index


def test_first_hits_match_a_brute_force_march():
    rng = np.random.default_rng(3)
    n = 12
    center = rng.uniform([-30, -30], [30, 30], (n, 2))
    yaw, hl, hw = rng.uniform(-np.pi, np.pi, n), rng.uniform(0.3, 4.0, n), rng.uniform(0.3, 3.0, n)
    z0 = rng.uniform(-2.5, 1.0, n)
    z1 = z0 + rng.uniform(0.2, 3.0, n)
    az = -np.pi + (np.arange(90) + 0.5) * (2 * np.pi / 90)
    rise = np.linspace(0.3, -0.6, 12)
    scale = np.ones(len(az))
    dist, index = first_hits(center, yaw, hl, hw, z0, z1, az, rise, scale)
    ref, ref_index = brute_force(center, yaw, hl, hw, z0, z1, az, rise, scale)
    hit = np.isfinite(ref)
    assert hit.sum() > 50
    assert np.array_equal(np.isfinite(dist), hit)
    assert np.allclose(dist[hit], ref[hit], atol=2e-3)      # the march's step is 1 mm
    assert np.array_equal(index[hit], ref_index[hit])


def test_octagon_plates_let_rays_pass_at_their_corners():
    # a 1 m square plate facing the sensor 10 m ahead, centred at the sensor's height
    center, yaw = np.array([[10.0, 0.0]]), np.array([0.0])
    hl, hw, z0, z1 = np.array([0.025]), np.array([0.5]), np.array([-0.5]), np.array([0.5])
    az = np.arctan2(np.array([0.0, 0.45]), 10.0)            # the centre column and one near the edge
    rise = np.array([0.045, 0.0])                            # a row near the top and the centre row
    square, _ = first_hits(center, yaw, hl, hw, z0, z1, az, rise, full_circle=False)
    octagon, _ = first_hits(center, yaw, hl, hw, z0, z1, az, rise, full_circle=False, octagon=np.array([True]))
    assert np.isfinite(square).all()
    assert np.isinf(octagon[1, 0])                           # the top corner is cut away
    assert np.isfinite(octagon[0]).all() and np.isfinite(octagon[1, 1])
