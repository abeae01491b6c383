# Filled by the link work.
