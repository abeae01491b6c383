# Filled by the firmware work.
