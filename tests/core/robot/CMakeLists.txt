# Filled by the robot work.
