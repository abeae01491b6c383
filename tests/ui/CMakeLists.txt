# Widget tests (offscreen). UI-2 and UI-3 add their suites in their marked blocks.

# engineering screen (UI-2)

# 3D view (UI-3)
