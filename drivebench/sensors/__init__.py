"""Sensors: they read the world and write arrays (LiDAR points, BEV histogram, ...)."""
