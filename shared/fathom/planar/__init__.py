"""The paper's planar examples (Sect. 4): 2-frame and 3-frame tasks."""
