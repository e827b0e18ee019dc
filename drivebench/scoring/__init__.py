"""Leaderboard-1.0 scoring: criteria per rule, penalties, route records, global statistics."""
