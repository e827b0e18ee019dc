# A scale that trains on the project's 2-core CPU machine: the paper's topology (fusion after
# every stage on anchors for the teacher; hybrid FAVOR+/exact fusion at stages 2-4 on native tokens
# for the student; the same heads) with 48x192 images, a 64x64 BEV and narrow RegNetY backbones
# whose teacher:student MACs are about 2.4:1 (the paper preset's: 3.3:1). Figures: docs/performance.md.
inputs:
  image_size: [48, 192]
  bev_size: 64
  bev_channels: 2
models:
  transfuser:
    image_backbone: {arch: custom, depth: 8, w_0: 24, w_a: 16.0, w_m: 2.0, group_width: 8, stem_width: 16}
    lidar_backbone: {arch: custom, depth: 8, w_0: 24, w_a: 16.0, w_m: 2.0, group_width: 8, stem_width: 16}
    fusion: {stages: [0, 1, 2, 3], attention: [exact, exact, exact, exact], layers: [4, 4, 4, 4], heads: 4,
             expansion: 4, dropout: 0.1, image_anchors: [2, 6], lidar_anchors: [2, 2]}
    feature_dim: 128
    bev_fpn_channels: 16
    decoder_width: 16
  lightfuser:
    image_backbone: {arch: custom, depth: 8, w_0: 16, w_a: 12.0, w_m: 2.0, group_width: 8, stem_width: 16}
    lidar_backbone: {arch: custom, depth: 8, w_0: 16, w_a: 12.0, w_m: 2.0, group_width: 8, stem_width: 16}
    # one transformer layer per fused stage (the paper leaves the depth open; the paper preset has 2):
    # in onnxruntime, the agents' runtime, latency at these sizes follows the operator count more than
    # the MACs, and 2 layers per stage gave 0.66-0.72x the teacher's latency against issue 14's 0.55x
    # (1 layer: 0.51-0.52x; MACs 0.577x -> 0.419x; docs/performance.md). Networks trained before
    # (the shipped student among them) carry their own config and still load.
    fusion: {stages: [1, 2, 3], attention: [favor, exact, exact], width: [32, 64, 128], layers: [1, 1, 1],
             heads: 4, expansion: 4, dropout: 0.1, favor_features: 32, favor_redraw: 1000}
    feature_dim: 128
    bev_fpn_channels: 16
    decoder_width: 16
  latefusion:
    image_backbone: {arch: custom, depth: 8, w_0: 24, w_a: 16.0, w_m: 2.0, group_width: 8, stem_width: 16}
    lidar_backbone: {arch: custom, depth: 8, w_0: 24, w_a: 16.0, w_m: 2.0, group_width: 8, stem_width: 16}
    fusion: null
    feature_dim: 128
    bev_fpn_channels: 16
    decoder_width: 16
  geometricfusion:
    # Table 4's Geometric Fusion: the teacher's backbones, rig-geometry gathers + MLP after every stage
    image_backbone: {arch: custom, depth: 8, w_0: 24, w_a: 16.0, w_m: 2.0, group_width: 8, stem_width: 16}
    lidar_backbone: {arch: custom, depth: 8, w_0: 24, w_a: 16.0, w_m: 2.0, group_width: 8, stem_width: 16}
    fusion: {stages: [0, 1, 2, 3]}
    feature_dim: 128
    bev_fpn_channels: 16
    decoder_width: 16
