# Filled by the kinematics work.
