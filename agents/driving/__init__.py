"""The learned drivers behind the agent interface: TransFuser (teacher), LightFuser (student), Late
Fusion and Geometric Fusion, each running its full fused network every step, with TransFuser's
controller on the predicted waypoints."""
