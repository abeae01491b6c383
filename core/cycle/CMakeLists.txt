# Multi-segment plans and the feeding cycle. The planning math is plain C++ and Eigen;
# only posesfile.cpp (the JSON poses file) uses Qt Core.
add_library(spoonbot_cycle STATIC
    cartesianline.cpp cartesianline.h
    cartesianpiece.cpp cartesianpiece.h
    cycleinput.cpp cycleinput.h
    cyclephase.cpp cyclephase.h
    feedingcycle.cpp feedingcycle.h
    holdpiece.h
    iksolverspoonlocal.cpp iksolverspoonlocal.h
    jointplan.cpp jointplan.h
    minimumjerkspline.cpp minimumjerkspline.h
    motionpeaks.cpp motionpeaks.h
    planlimits.cpp planlimits.h
    planmetrics.cpp planmetrics.h
    posesfile.cpp posesfile.h
    quinticpiece.cpp quinticpiece.h
    viaplanner.cpp viaplanner.h
)
add_library(spoonbot::cycle ALIAS spoonbot_cycle)
target_link_libraries(spoonbot_cycle PUBLIC spoonbot_common spoonbot_trajectory spoonbot_kinematics)
target_link_libraries(spoonbot_cycle PUBLIC spoonbot_storage Qt6::Core) # posesfile.cpp only
spoonbot_set_warnings(spoonbot_cycle)
target_link_libraries(spoonbot_core INTERFACE spoonbot_cycle)
