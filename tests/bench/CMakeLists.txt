# Filled by the bench work.
