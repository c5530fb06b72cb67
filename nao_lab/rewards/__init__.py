"""Rewards: one small pure function per dissertation equation, of an episode trace."""
