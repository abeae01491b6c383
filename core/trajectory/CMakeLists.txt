# Single-segment joint trajectories: polynomials of any order, LSPB, cycloidal, S-curve,
# and the time-optimal jerk-limited planner from any state (otg*).
# Pure C++ and Eigen, no Qt.
add_library(spoonbot_trajectory STATIC
    boundaryconditions.h
    bracketedroot.h
    durationset.cpp durationset.h
    extremalpath.cpp extremalpath.h
    jerkprofile.cpp jerkprofile.h
    durationsearch.cpp durationsearch.h
    inputvalidation.cpp inputvalidation.h
    jerkshape.cpp jerkshape.h
    metrics.cpp metrics.h
    otgcasefile.cpp otgcasefile.h
    otginput.h
    otgplanner.cpp otgplanner.h
    otgtrajectory.cpp otgtrajectory.h
    otgvalidation.cpp otgvalidation.h
    peaksearch.h
    planner.cpp planner.h
    polynomialbasis.cpp polynomialbasis.h
    profilespec.cpp profilespec.h
    trajectory.cpp trajectory.h
    trajectoryinput.h
)
add_library(spoonbot::trajectory ALIAS spoonbot_trajectory)
target_link_libraries(spoonbot_trajectory PUBLIC spoonbot_common)
set_target_properties(spoonbot_trajectory PROPERTIES POSITION_INDEPENDENT_CODE ON)
spoonbot_set_warnings(spoonbot_trajectory)
target_link_libraries(spoonbot_core INTERFACE spoonbot_trajectory)
