"""The simulator: a physics backend (pybullet) plus the league server's rules around it."""
