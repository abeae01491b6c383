# Filled by the cycle work.
