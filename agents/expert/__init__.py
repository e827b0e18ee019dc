"""The privileged rule-based expert that drives the dense route and generates training data."""
from agents.expert.agent import ExpertAgent

__all__ = ["ExpertAgent"]
