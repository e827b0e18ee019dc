"""Geometric Fusion: the rig's index maps on hand-checked points, and the network end to end."""
import numpy as np
import torch

from agents.models.builders import build_model
from agents.models.geometric_fusion import (GeometricFusion, bev_for_grid, bev_to_image_index, camera_for_image,
                                            image_to_bev_index)
from agents.profiling import example_inputs

CAM, BEV = camera_for_image(160, 704), bev_for_grid(256)


def test_a_ground_cell_ahead_projects_below_the_centre_column_and_back():
    to_image = bev_to_image_index(CAM, BEV, (160, 704), (256, 256), heights=(0.0,))[0].numpy()
    to_bev = image_to_bev_index(CAM, BEV, (160, 704), (256, 256)).numpy()
    cell = (256 - 80 - 1) * 256 + 128                      # 10 m ahead of the ego, on its centre line
    row, col = divmod(int(to_image[cell]), 704)
    # the camera sits 2.3 m high, 1.3 m ahead: the ground 8.7 m from it is 0.26 (= 2.3 / 8.7) below
    # the horizon, f = 160 / tan(30 deg) = 277 px: row 80 + 0.26 * 277 = 153
    assert abs(col - 352) <= 1 and abs(row - 153) <= 1
    assert int(to_bev[row * 704 + col]) == cell
    seen = to_image >= 0
    back = to_bev[to_image[seen]]
    d = np.hypot(*(np.array(divmod(back, 256)) - np.array(divmod(np.flatnonzero(seen), 256))))
    assert np.median(d) <= 1.0                             # a round trip lands on (or next to) its cell


def test_what_the_cameras_cannot_see_gathers_nothing():
    to_image = bev_to_image_index(CAM, BEV, (160, 704), (256, 256), heights=(0.0,))[0].numpy().reshape(256, 256)
    assert (to_image[-1, :20] == -1).all()                  # beside the ego, outside the 132-degree panorama
    to_bev = image_to_bev_index(CAM, BEV, (160, 704), (256, 256)).numpy().reshape(160, 704)
    assert (to_bev[:80] == -1).all()                        # sky: above the horizon


def test_gathered_features_reach_the_other_stream():
    fusion = GeometricFusion(4, 8, (5, 22), (8, 8), CAM, BEV).eval()
    image, lidar = torch.zeros(1, 4, 5, 22), torch.zeros(1, 4, 8, 8)
    base_i, base_l = fusion(image, lidar, None)
    lidar[:, :, 5, 4] = 10.0                                 # one BEV cell about 10 m ahead, centred
    out_i, out_l = fusion(image, lidar, None)
    changed = (out_i - base_i).abs().sum(1)[0]
    rows, cols = torch.nonzero(changed, as_tuple=True)
    assert len(rows) > 0 and rows.min() >= 3 and (cols - 11).abs().max() <= 2   # low in the image, centred


def test_geometricfusion_builds_runs_and_trains():
    torch.manual_seed(0)
    model = build_model("geometricfusion", "tiny")
    inputs = example_inputs(model.cfg, batch=2)
    out = model(*inputs, heads="all")
    out["waypoints"].sum().backward()
    grads = [p.grad for n, p in model.named_parameters() if n.startswith("fusion.")]
    assert out["semantics"].shape[0] == 2 and any(g is not None and g.abs().sum() > 0 for g in grads)
