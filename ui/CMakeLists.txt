# Filled by the ui work.
