"""Slot (key-frame) behaviours: the data, their execution profiles and their XML formats."""

from nao_lab.behaviours.slots import PROFILES, Slot, SlotBehaviour, SlotPlayer

__all__ = ["PROFILES", "Slot", "SlotBehaviour", "SlotPlayer"]
