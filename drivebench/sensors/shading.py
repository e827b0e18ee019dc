"""How a camera pixel gets its colour: materials, sun and sky light, and the weather.

`lighting(weather)` turns a route's weather and daylight into light levels and tables (pure, cached).
`shade` is the per-pixel pass (compiled with numba): given each ray's nearest box hit, it decides
ground / box / sky, writes planar depth and the semantic class, and colours the pixel:

- ground: the town's paint raster (asphalt, white and yellow markings, terrain) with a little
  per-texel grain, lit by sun and sky, plus street-lamp pools and the ego's headlights at night;
  wet roads are darker and mirror the sky towards the horizon;
- boxes: their paint lit by the face they show (Lambert against the sun, ambient from the sky), with
  per-material detail: car glass, head and tail lamps (lit at night), walkers' heads, building windows (some lit at night), the stop
  sign's red octagon with its white rim, paving joints and kerbs, street lamps, and signal heads
  whose one lit lamp (red on top, yellow, green at the bottom) shows on the face towards their lane;
- sky: a vertical gradient by daylight and cloud;
then daylight level and tint, distance haze and rain streaks. Depth and semantics never depend on
the weather; rain streaks depend only on the seed.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from numba import njit

from drivebench.routing.weather import DAYLIGHTS, WEATHERS, Weather
from drivebench.sensors.ground_paint import ASPHALT, WHITE, YELLOW
from drivebench.sensors.scene import (
    BUILDING,
    CAR_BODY,
    PAVEMENT,
    PERSON,
    ROAD,
    ROAD_LINE,
    SIGN_PLATE,
    SIGNAL_GREEN,
    SIGNAL_RED,
    STREET_LAMP,
    UNLABELED,
)

SKY_DEPTH = 1000.0   # [m]
VISOR_COS = float(np.cos(np.radians(35.0)))  # a signal lamp shows within 35 degrees of its axis
TABLE_STEP = 0.5     # [m] of the distance tables
HEADLIGHT_REACH = 18.0  # [m] e-folding distance of the ego's headlights
SHEEN_REACH = 40.0   # [m] of the wet-road mirror
# slots of Lighting.scalars
LEVEL, AMBIENT, DIRECT, WET, RAIN, NIGHT = range(6)


@dataclass(frozen=True)
class Lighting:
    scalars: np.ndarray      # (6,) level, ambient, direct sun, wetness, rain, night-lights strength
    tint: np.ndarray         # (3,) RGB gain of the daylight colour
    sun: np.ndarray          # (3,) unit vector to the sun, world frame (z up)
    sky_top: np.ndarray      # (3,) RGB
    sky_horizon: np.ndarray  # (3,) RGB
    fog: np.ndarray          # (3,) RGB of distant haze
    haze: np.ndarray         # (N,) haze fraction by planar depth, TABLE_STEP apart
    headlight: np.ndarray    # (N,) headlight falloff by distance
    sheen: np.ndarray        # (N,) wet-road mirror falloff by distance


@lru_cache(maxsize=64)
def lighting(weather: Weather | None) -> Lighting:
    """Light of a weather x daylight (None: Cloudy Noon). Pure: the same weather, the same light."""
    weather = weather or Weather("Cloudy", "Noon")
    cloud, rain, deposits, _ = WEATHERS[weather.weather]
    altitude = DAYLIGHTS[weather.daylight]
    level = np.interp(altitude, [-80, 0, 5, 15, 35, 75], [0.22, 0.45, 0.55, 0.7, 0.9, 1.0]) * (1 - 0.25 * cloud / 100)
    direct = (1 - 0.8 * cloud / 100) * np.clip(altitude / 15.0, 0.0, 1.0) * 0.6
    night = float(np.interp(altitude, [-80, 0, 5, 15], [1.0, 0.6, 0.3, 0.0]))
    warm = weather.daylight in ("Dawn", "Sunset", "Twilight")
    tint = np.array([1.12, 0.97, 0.85]) if warm else np.ones(3)
    az, alt = np.radians(weather.sun_azimuth_angle), np.radians(max(altitude, 2.0))
    sun = np.array([np.cos(alt) * np.cos(az), np.cos(alt) * np.sin(az), np.sin(alt)])
    grey = np.array([175.0, 178.0, 182.0])
    top = np.array([95.0, 140.0, 205.0]) * (1 - cloud / 120) + grey * cloud / 120
    horizon = np.array([235.0, 165.0, 115.0]) if warm else np.array([195.0, 208.0, 225.0])
    horizon = horizon * (1 - cloud / 200) + grey * cloud / 200
    if night > 0.9:
        top, horizon = np.array([8.0, 12.0, 28.0]), np.array([28.0, 32.0, 50.0])
    visibility = 600.0 / (1 + rain / 10 + cloud / 100)
    d = np.arange(int(SKY_DEPTH / TABLE_STEP) + 2) * TABLE_STEP
    return Lighting(np.array([level, 1.0 - direct, direct, deposits / 100, rain / 100, night]), tint, sun, top,
                    horizon, horizon * level, 1 - np.exp(-d / visibility), np.exp(-d / HEADLIGHT_REACH),
                    np.exp(-d / SHEEN_REACH))


@njit(cache=True, inline="always")
def _hash01(a, b, c):
    """A deterministic pseudo-random number in [0, 1) per integer triple (texture grain, rain)."""
    h = (a * 374761393 + b * 668265263 + c * 1442695041) & 0xFFFFFFFF
    h = ((h ^ (h >> 13)) * 1274126177) & 0xFFFFFFFF
    return (h ^ (h >> 16)) / 4294967296.0


@njit(cache=True)
def shade(dist, index, sorted_col, cos_az, sin_az, cos_w, sin_w, scale, rise, mount_z, cam_x, cam_y,
          bx, by, bcos, bsin, bhl, bhw, bz0, bz1, bcol, bmat, blabel,
          paint, px0, py1, pscale, light, lscale,
          scalars, tint, sun_cam, sky_top, sky_horizon, fog, haze, headlight, sheen, head_cols, seed,
          rgb, depth, sem):
    """Fill rgb (H, W, 3) uint8, depth (H, W) float32 and sem (H, W) uint8 of one panorama.

    dist/index (C, R): nearest box hit per ray in sorted-azimuth column order (sorted_col maps a
    panorama column to it); cos_az/sin_az: column azimuths in the camera frame, cos_w/sin_w in the
    world frame; boxes b* in the camera frame (z relative to the camera)."""
    H, W = depth.shape
    level, ambient, direct = scalars[LEVEL], scalars[AMBIENT], scalars[DIRECT]
    wet, rain, night = scalars[WET], scalars[RAIN], scalars[NIGHT]
    n_tab = len(haze)
    ph, pw = paint.shape
    lh, lw = light.shape
    for c in range(W):
        sc = sorted_col[c]
        since = 6                                         # rows since the last rain-streak start
        for r in range(H):
            sl = rise[r] / scale[c]                       # rise per horizontal metre of this ray
            t_box = dist[sc, r]
            t_ground = mount_z / -sl if sl < 0.0 else np.inf
            cr, cg, cb = 0.0, 0.0, 0.0                    # reflected colour (scaled by daylight)
            er, eg, eb = 0.0, 0.0, 0.0                    # emitted light (not scaled)
            label = UNLABELED
            if t_ground < t_box:                          # ---- the ground
                t = t_ground
                gx, gy = cam_x + t * cos_w[c], cam_y + t * sin_w[c]
                ix = min(max(int((gx - px0) * pscale), 0), pw - 1)
                iy = min(max(int((py1 - gy) * pscale), 0), ph - 1)
                p = paint[iy, ix]
                grain = _hash01(ix, iy, 7) - 0.5
                if p == ASPHALT:
                    cr, cg, cb, label = 74.0 + 10 * grain, 74.0 + 10 * grain, 77.0 + 10 * grain, ROAD
                elif p == WHITE:
                    cr, cg, cb, label = 222.0, 222.0, 215.0, ROAD_LINE
                elif p == YELLOW:
                    cr, cg, cb, label = 222.0, 182.0, 48.0, ROAD_LINE
                else:
                    cr, cg, cb = 78.0 + 24 * grain, 104.0 + 24 * grain, 58.0 + 14 * grain
                k = ambient + direct * max(sun_cam[2], 0.0)
                cr, cg, cb = cr * k, cg * k, cb * k
                if p != 0 and wet > 0.0:                  # wet road: darker, mirrors the sky far ahead
                    m = wet * 0.35 * (1.0 - sheen[min(int(t / TABLE_STEP), n_tab - 1)])
                    cr = cr * (1 - 0.3 * wet) + m * sky_horizon[0]
                    cg = cg * (1 - 0.3 * wet) + m * sky_horizon[1]
                    cb = cb * (1 - 0.3 * wet) + m * sky_horizon[2]
                if night > 0.0:                           # street lamps and headlights
                    lamp = light[min(max(int((py1 - gy) * lscale), 0), lh - 1),
                                 min(max(int((gx - px0) * lscale), 0), lw - 1)] * night * 1.6
                    beam = head_cols[c] * headlight[min(int(t / TABLE_STEP), n_tab - 1)] * night * 2.2
                    base_r, base_g, base_b = cr / k, cg / k, cb / k
                    er = base_r * (lamp * 1.0 + beam)
                    eg = base_g * (lamp * 0.9 + beam)
                    eb = base_b * (lamp * 0.7 + beam * 0.95)
            elif index[sc, r] >= 0:                       # ---- a box
                t = t_box
                b = index[sc, r]
                z = sl * t
                dx, dy = t * cos_az[c] - bx[b], t * sin_az[c] - by[b]
                lx, ly = dx * bcos[b] + dy * bsin[b], -dx * bsin[b] + dy * bcos[b]
                tol = 1e-6 * (1.0 + t)
                nx, ny, nz, u = 0.0, 0.0, 0.0, 0.0
                front = False
                if sl < 0.0 and abs(z - bz1[b]) < tol:    # roof
                    nz = 1.0
                elif sl > 0.0 and abs(z - bz0[b]) < tol:  # underside
                    nz = -1.0
                elif abs(lx) * bhw[b] > abs(ly) * bhl[b]:  # an end face (front or back)
                    sgn = 1.0 if lx > 0 else -1.0
                    nx, ny, u = sgn * bcos[b], sgn * bsin[b], ly
                else:                                      # a side face
                    sgn = 1.0 if ly > 0 else -1.0
                    nx, ny, u = -sgn * bsin[b], sgn * bcos[b], lx
                k = ambient + direct * max(nx * sun_cam[0] + ny * sun_cam[1] + nz * sun_cam[2], 0.0)
                if nz == 0.0:
                    k *= 0.9
                cr, cg, cb = bcol[b, 0] * 1.0, bcol[b, 1] * 1.0, bcol[b, 2] * 1.0
                height = z - bz0[b]                        # above the box's bottom
                tall = bz1[b] - bz0[b]
                mat = bmat[b]
                if mat == CAR_BODY and nz == 0.0 and 0.55 * tall < height < 0.9 * tall:
                    cr, cg, cb = 45.0 + 0.15 * sky_horizon[0], 52.0 + 0.15 * sky_horizon[1], 60.0 + 0.15 * sky_horizon[2]
                elif mat == CAR_BODY and nz == 0.0 and 0.3 * tall < height < 0.45 * tall \
                        and abs(lx) * bhw[b] > abs(ly) * bhl[b] and abs(ly) > 0.55 * bhw[b]:
                    if lx > 0:                             # headlamps (lit at night)
                        cr, cg, cb = 220.0, 220.0, 210.0
                        er, eg, eb = 255.0 * night, 250.0 * night, 225.0 * night
                    else:                                  # tail lamps
                        cr, cg, cb = 150.0, 20.0, 20.0
                        er, eg, eb = 230.0 * night, 20.0 * night, 20.0 * night
                elif mat == PERSON and height > tall - 0.25:
                    cr, cg, cb = 190.0, 150.0, 120.0
                elif mat == PERSON and height < 0.8:
                    cr, cg, cb = cr * 0.5, cg * 0.5, cb * 0.5
                elif mat == BUILDING and nz == 0.0:
                    wu, wz = u / 3.0 + 0.5, (height + 0.6) / 3.2
                    fu, fz = wu - np.floor(wu), wz - np.floor(wz)
                    if 0.2 < fu < 0.8 and 0.3 < fz < 0.8 and height > 2.0 and height < tall - 0.6:
                        cr, cg, cb = 62.0 + 0.2 * sky_horizon[0], 70.0 + 0.2 * sky_horizon[1], 84.0 + 0.2 * sky_horizon[2]
                        if night > 0.0 and _hash01(b, int(np.floor(wu)) + 1000, int(np.floor(wz))) < 0.35:
                            er, eg, eb = 235.0 * night, 205.0 * night, 140.0 * night
                elif mat == SIGN_PLATE:
                    front = nz == 0.0 and abs(lx) * bhw[b] > abs(ly) * bhl[b] and lx > 0
                    pu = abs(ly) / bhw[b]
                    pz = abs(height - 0.5 * tall) / (0.5 * tall)
                    if not front:
                        cr, cg, cb = 150.0, 150.0, 150.0
                    else:                                  # retro-reflective: bright from any side
                        k = max(k, 0.95)
                        if max(pu, pz, (pu + pz) / 1.414) > 0.78:
                            cr, cg, cb = 235.0, 235.0, 235.0
                elif mat == PAVEMENT and nz > 0.0:
                    ju, jv = lx / 1.5, ly / 1.5
                    if ju - np.floor(ju) < 0.05 or jv - np.floor(jv) < 0.05:
                        cr, cg, cb = cr * 0.8, cg * 0.8, cb * 0.8
                elif mat == PAVEMENT:                      # the kerb
                    cr, cg, cb = 195.0, 195.0, 190.0
                elif SIGNAL_RED <= mat <= SIGNAL_GREEN:   # housing; lamps on the face towards its lane
                    front = nz == 0.0 and abs(lx) * bhw[b] > abs(ly) * bhl[b] and lx > 0 \
                        and cos_az[c] * nx + sin_az[c] * ny < -VISOR_COS   # its visors hide it beyond
                    slot = min(int(3.0 * (tall - height) / tall), 2)  # 0 top .. 2 bottom
                    if front and slot == mat - SIGNAL_RED:
                        er, eg, eb = cr * 0.9, cg * 0.9, cb * 0.9
                        cr, cg, cb = 0.1 * cr, 0.1 * cg, 0.1 * cb
                    else:                                  # unlit lamp or housing
                        cr, cg, cb = 40.0, 42.0, 40.0
                elif mat == STREET_LAMP and night > 0.0:
                    er, eg, eb = 255.0 * night, 240.0 * night, 200.0 * night
                cr, cg, cb = cr * k, cg * k, cb * k
                label = blabel[b]
                if SIGNAL_RED <= mat <= SIGNAL_GREEN and not front:
                    label = UNLABELED                      # a head's state is labelled only where it shows
            else:                                          # ---- the sky
                t = np.inf
                f = min(max(rise[r] / rise[0], 0.0), 1.0)
                cr = sky_horizon[0] * (1 - f) + sky_top[0] * f
                cg = sky_horizon[1] * (1 - f) + sky_top[1] * f
                cb = sky_horizon[2] * (1 - f) + sky_top[2] * f
            d = min(t / scale[c], SKY_DEPTH)
            depth[r, c] = d
            sem[r, c] = label
            # daylight, then haze (the sky is its own colour), then rain
            g = level
            vr, vg, vb = cr * g * tint[0] + er, cg * g * tint[1] + eg, cb * g * tint[2] + eb
            if t < np.inf:
                h = haze[min(int(d / TABLE_STEP), n_tab - 1)]
                vr, vg, vb = vr * (1 - h) + fog[0] * h, vg * (1 - h) + fog[1] * h, vb * (1 - h) + fog[2] * h
            if rain > 0.0:                             # a streak starts here, or up to 5 rows above
                since = since + 1 if _hash01(c, r, seed) >= rain * 0.012 else 0
                if since < 6:
                    vr, vg, vb = vr * 0.7 + 60.0 * g, vg * 0.7 + 60.0 * g, vb * 0.7 + 62.0 * g
            rgb[r, c, 0] = min(max(vr, 0.0), 255.0)
            rgb[r, c, 1] = min(max(vg, 0.0), 255.0)
            rgb[r, c, 2] = min(max(vb, 0.0), 255.0)
