# Filled by the firmware work.
# --- Portable controller logic (firmware/logic): a host library, always built ---
add_subdirectory(logic)
