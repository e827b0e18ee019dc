# The seed paper's scale: 160x704 RGB panorama, 256x256 LiDAR BEV; RegNetY-3.2GF teacher, 1.6GF student.
inputs:
  image_size: [160, 704]
  bev_size: 256
  bev_channels: 2
models:
  transfuser:
    image_backbone: {arch: regnet_y_3_2gf}
    lidar_backbone: {arch: regnet_y_3_2gf}
    fusion: {stages: [0, 1, 2, 3], attention: [exact, exact, exact, exact], layers: [4, 4, 4, 4], heads: 4,
             expansion: 4, dropout: 0.1, image_anchors: [5, 22], lidar_anchors: [8, 8]}
  lightfuser:
    image_backbone: {arch: regnet_y_1_6gf}
    lidar_backbone: {arch: regnet_y_1_6gf}
    fusion: {stages: [1, 2, 3], attention: [favor, exact, exact], width: [120, 256, 512], layers: [2, 2, 2],
             heads: 4, expansion: 4, dropout: 0.1, favor_features: 128, favor_redraw: 1000}
    # the paper's Table 6 has the student's head lighter than the teacher's (0.80x latency): its BEV
    # FPN and detection head are 48 channels wide (teacher: 64; 56 ran slower than 64 on the CPU,
    # whose convolutions block channels by 16): 0.56x the head's MACs, about 0.7x its CPU latency
    bev_fpn_channels: 48
  latefusion:
    image_backbone: {arch: regnet_y_3_2gf}
    lidar_backbone: {arch: regnet_y_3_2gf}
    fusion: null
  geometricfusion:
    # Table 4's Geometric Fusion: the teacher's backbones, rig-geometry gathers + MLP after every stage
    image_backbone: {arch: regnet_y_3_2gf}
    lidar_backbone: {arch: regnet_y_3_2gf}
    fusion: {stages: [0, 1, 2, 3]}
