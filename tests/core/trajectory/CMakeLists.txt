# Filled by the trajectory work.
