# Filled by the common work.
