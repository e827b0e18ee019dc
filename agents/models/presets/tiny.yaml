# For tests: the same topology as the paper at toy scale (seconds on a CPU).
inputs:
  image_size: [32, 128]
  bev_size: 32
  bev_channels: 2
models:
  transfuser:
    image_backbone: {arch: custom, depth: 6, w_0: 16, w_a: 16.0, w_m: 2.0, group_width: 8, stem_width: 8}
    lidar_backbone: {arch: custom, depth: 6, w_0: 16, w_a: 16.0, w_m: 2.0, group_width: 8, stem_width: 8}
    fusion: {stages: [0, 1, 2, 3], attention: [exact, exact, exact, exact], layers: [1, 1, 1, 1], heads: 2,
             expansion: 2, dropout: 0.1, image_anchors: [1, 4], lidar_anchors: [1, 1]}
    feature_dim: 32
    bev_fpn_channels: 16
    decoder_width: 16
  lightfuser:
    image_backbone: {arch: custom, depth: 6, w_0: 8, w_a: 8.0, w_m: 2.0, group_width: 8, stem_width: 8}
    lidar_backbone: {arch: custom, depth: 6, w_0: 8, w_a: 8.0, w_m: 2.0, group_width: 8, stem_width: 8}
    fusion: {stages: [1, 2, 3], attention: [favor, exact, exact], width: [16, 16, 32], layers: [1, 1, 1],
             heads: 2, expansion: 2, dropout: 0.1, favor_features: 16, favor_redraw: 10}
    feature_dim: 32
    bev_fpn_channels: 16
    decoder_width: 16
  latefusion:
    image_backbone: {arch: custom, depth: 6, w_0: 16, w_a: 16.0, w_m: 2.0, group_width: 8, stem_width: 8}
    lidar_backbone: {arch: custom, depth: 6, w_0: 16, w_a: 16.0, w_m: 2.0, group_width: 8, stem_width: 8}
    fusion: null
    feature_dim: 32
    bev_fpn_channels: 16
    decoder_width: 16
  geometricfusion:
    # Table 4's Geometric Fusion: the teacher's backbones, rig-geometry gathers + MLP after every stage
    image_backbone: {arch: custom, depth: 6, w_0: 16, w_a: 16.0, w_m: 2.0, group_width: 8, stem_width: 8}
    lidar_backbone: {arch: custom, depth: 6, w_0: 16, w_a: 16.0, w_m: 2.0, group_width: 8, stem_width: 8}
    fusion: {stages: [0, 1, 2, 3]}
    feature_dim: 32
    bev_fpn_channels: 16
    decoder_width: 16
