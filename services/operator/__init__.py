"""The onshore operator stand-in: a scripted human in the local (VR) scene (Sect. 5.4)."""
