"""The networks of the seed paper: TransFuser (teacher), LightFuser (student), Late Fusion (baseline)."""
