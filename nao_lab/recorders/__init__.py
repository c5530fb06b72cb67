"""Recorders: whatever watches episodes (traces for rewards, later Rerun streams) plugs in here."""
