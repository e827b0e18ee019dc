"""Routes: CARLA leaderboard route XML, weathers, dense lane planning, suites."""
